<!-- expect: 5: joint 'j' is planar: singc reads revolute, continuous, prismatic and fixed joints (write a floating base in a .sym file, as a free joint with ranges for its position) -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="planar">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
</robot>
