<!-- expect: 7: <child> has no 'link' attribute -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child/>
  </joint>
</robot>
