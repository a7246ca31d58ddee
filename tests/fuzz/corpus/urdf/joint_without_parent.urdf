<!-- expect: 5: <joint name="j"> has no <parent> element -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <child link="tip"/>
  </joint>
</robot>
