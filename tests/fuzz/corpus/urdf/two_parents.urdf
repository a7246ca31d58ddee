<!-- expect: 14: link 'tip' is the child of joints 'j1' and 'j2': the joints of a URDF form a tree (close loops in a .sym file that reads it with 'robot') -->
<robot name="bad">
  <link name="base"/>
  <link name="middle"/>
  <link name="tip"/>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
  <joint name="j0" type="continuous">
    <parent link="base"/>
    <child link="middle"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="middle"/>
    <child link="tip"/>
  </joint>
</robot>
