<!-- expect: 8: <axis xyz="0 1"> needs three numbers -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
    <axis xyz="0 1"/>
  </joint>
</robot>
