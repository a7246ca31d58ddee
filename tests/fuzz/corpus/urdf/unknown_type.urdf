<!-- expect: 5: joint 'j' has type 'ball'; URDF's types are revolute, continuous, prismatic, fixed, floating and planar -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="ball">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
</robot>
