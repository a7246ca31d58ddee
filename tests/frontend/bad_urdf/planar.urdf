<!-- expect: 7: joint 'base_joint' is planar, on the chain from 'world' to 'tip': singc reads revolute, continuous, prismatic and fixed joints; start the chain below it with --root pelvis (or write a floating base in a .sym file, as a free joint with ranges for its position) -->
<robot name="bad">
  <!-- A planar base on the chain to the tip: the chain from the pelvis is an arm singc reads. -->
  <link name="world"/>
  <link name="pelvis"/>
  <link name="tip"/>
  <joint name="base_joint" type="planar">
    <parent link="world"/>
    <child link="pelvis"/>
  </joint>
  <joint name="hip" type="continuous">
    <parent link="pelvis"/>
    <child link="tip"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
