<?xml version="1.0"?>
<!-- A planar 2R arm in the xy plane: links of lengths 1 and 0.8, the tool welded at the end of
     the second. Its tip's (vx, vy) are the outputs (singc planar_2r.urdf -tip tool
     -outputs vx,vy); det J = 1 * 0.8 * sin(elbow): the arm is singular stretched and folded. -->
<robot name="planar 2r">
  <link name="base"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="tip"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="fore"/>
    <child link="tip"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
  </joint>
</robot>
