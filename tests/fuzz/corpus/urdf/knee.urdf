<?xml version="1.0"?>
<!-- A leg's knee driven through a four-bar: the thigh is the root; the shank turns about the
     knee, 0.4 below the hip; a motor on the thigh turns a crank of 0.1, and a rod hangs from
     the crank's end. URDF cannot close the loop: knee.sym pins the rod's lower end to the
     shank. All axes are along y, so the loop moves in the xz plane. -->
<robot name="knee">
  <link name="thigh"/>
  <link name="shank"/>
  <link name="crank"/>
  <link name="rod"/>
  <joint name="knee" type="continuous">
    <parent link="thigh"/>
    <child link="shank"/>
    <origin xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="motor" type="continuous">
    <parent link="thigh"/>
    <child link="crank"/>
    <origin xyz="0.1 0 -0.1"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="rod_top" type="continuous">
    <parent link="crank"/>
    <child link="rod"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
