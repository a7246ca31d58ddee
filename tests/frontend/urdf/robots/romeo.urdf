<?xml version="1.0" ?>
<!-- singc test fixture (tests/frontend/urdf/robots): a Romeo-like humanoid modelled on
     Aldebaran's romeo.urdf (ros-aldebaran romeo_robot, romeoV1_generated_urdf, as
     example-robot-data's romeo_small.urdf ships it: "waist" from base_link to body, TrunkYaw
     from body to torso). That file is written by Aldebaran's own generator, not by xacro, so
     it has no xacro banner. The numbers of the head, legs and arms are that file's (hips at
     +-0.096 -0.20004, thigh 0.32, shank 0.29, shoulders at 0.005 +-0.19 0 with their
     three-angle rpy, forearm 0.205 + 0.1823); the text is written for these tests. Kept: axes
     written "0 0 1.0" and "1.0 0 0", quarter turns "1.5708" (inexact), "-1.57079633" in the
     gripper frames, CamelCase joint names with links named "...Link", joints given before the
     links that parent them, <inertial> with <origin> last. Added in the style of Aldebaran's
     NAO files: foot sensor frames named with slashes ("LFoot/FSR/FrontLeft_sensor_fixedjoint"),
     and a left hand whose fingers (LFinger11 .. LThumb2) follow the joint "LHand" through
     <mimic multiplier="0.999899" offset="0">; the finger frames are illustrative, not Romeo's.
     Most inertials and meshes are left out. -->
<robot name="romeo" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <joint name="NeckYaw" type="revolute">
    <parent link="torso"/>
    <child link="NeckYawLink"/>
    <origin rpy="0 0 0" xyz="0 0 0.0835"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="3.662" lower="-1.5708" upper="1.5708" velocity="4.0"/>
  </joint>
  <link name="NeckYawLink">
    <inertial>
      <mass value="0.51016"/>
      <inertia ixx="0.00122159" ixy="0" ixz="0" iyy="0.00124608" iyz="0" izz="0.000187965"/>
      <origin rpy="0 0 0" xyz="0 0 -0.03074"/>
    </inertial>
  </link>
  <joint name="NeckPitch" type="revolute">
    <parent link="NeckYawLink"/>
    <child link="NeckPitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="2.978" lower="-0.349066" upper="0.698132" velocity="2.2"/>
  </joint>
  <link name="NeckPitchLink">
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/NeckPitch.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="HeadPitch" type="revolute">
    <parent link="NeckPitchLink"/>
    <child link="HeadPitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 0.09511"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="2.57" lower="-0.349066" upper="0.279253" velocity="1.9"/>
  </joint>
  <link name="HeadPitchLink"/>
  <joint name="HeadRoll" type="revolute">
    <parent link="HeadPitchLink"/>
    <child link="HeadRollLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="0.9" lower="-0.349066" upper="0.349066" velocity="1.5"/>
  </joint>
  <link name="HeadRollLink">
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/HeadRoll.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="gaze_joint" type="fixed">
    <parent link="HeadRollLink"/>
    <child link="gaze"/>
    <origin rpy="0 0 0" xyz="0.11017 0 0.05426"/>
  </joint>
  <link name="gaze"/>
  <joint name="LHipYaw" type="revolute">
    <parent link="body"/>
    <child link="LHipYawLink"/>
    <origin rpy="0 0 0" xyz="0 0.096 -0.20004"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="9.2" lower="-0.261799" upper="0.261799" velocity="0.32"/>
  </joint>
  <link name="LHipYawLink"/>
  <joint name="LHipRoll" type="revolute">
    <parent link="LHipYawLink"/>
    <child link="LHipRollLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="46.6" lower="-0.261799" upper="0.523599" velocity="2.09"/>
  </joint>
  <link name="LHipRollLink"/>
  <joint name="LHipPitch" type="revolute">
    <parent link="LHipRollLink"/>
    <child link="LHipPitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="46.6" lower="-1.71042" upper="0.401426" velocity="2.09"/>
  </joint>
  <link name="LHipPitchLink">
    <inertial>
      <mass value="4.33935"/>
      <inertia ixx="0.132895" ixy="0" ixz="0" iyy="0.133977" iyz="0" izz="0.0121687"/>
      <origin rpy="0 0 0" xyz="-0.00971 0.00135 -0.15083"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/LHipPitch.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="LKneePitch" type="revolute">
    <parent link="LHipPitchLink"/>
    <child link="LKneePitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 -0.32"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="38.17" lower="0" upper="2.00713" velocity="6.0"/>
  </joint>
  <link name="LKneePitchLink"/>
  <joint name="LAnklePitch" type="revolute">
    <parent link="LKneePitchLink"/>
    <child link="LAnklePitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 -0.29"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="25.76" lower="-0.523599" upper="0.785398" velocity="2.1"/>
  </joint>
  <link name="LAnklePitchLink"/>
  <joint name="LAnkleRoll" type="revolute">
    <parent link="LAnklePitchLink"/>
    <child link="l_ankle"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="25.76" lower="-0.349066" upper="0.349066" velocity="2.1"/>
  </joint>
  <link name="l_ankle"/>
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_ankle"/>
    <child link="l_sole"/>
    <origin rpy="0 0 0" xyz="0 0 -0.0684"/>
  </joint>
  <link name="l_sole"/>
  <link name="LFoot/FSR/FrontLeft_frame"/>
  <joint name="LFoot/FSR/FrontLeft_sensor_fixedjoint" type="fixed">
    <parent link="l_ankle"/>
    <child link="LFoot/FSR/FrontLeft_frame"/>
    <origin rpy="0 0 0" xyz="0.13 0.0337 -0.0646"/>
  </joint>
  <link name="LFoot/FSR/FrontRight_frame"/>
  <joint name="LFoot/FSR/FrontRight_sensor_fixedjoint" type="fixed">
    <parent link="l_ankle"/>
    <child link="LFoot/FSR/FrontRight_frame"/>
    <origin rpy="0 0 0" xyz="0.13 -0.0337 -0.0646"/>
  </joint>
  <joint name="RHipYaw" type="revolute">
    <parent link="body"/>
    <child link="RHipYawLink"/>
    <origin rpy="0 0 0" xyz="0 -0.096 -0.20004"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="9.2" lower="-0.261799" upper="0.261799" velocity="0.32"/>
  </joint>
  <link name="RHipYawLink"/>
  <joint name="RHipRoll" type="revolute">
    <parent link="RHipYawLink"/>
    <child link="RHipRollLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="46.6" lower="-0.523599" upper="0.261799" velocity="2.09"/>
  </joint>
  <link name="RHipRollLink"/>
  <joint name="RHipPitch" type="revolute">
    <parent link="RHipRollLink"/>
    <child link="RHipPitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="46.6" lower="-1.71042" upper="0.401426" velocity="2.09"/>
  </joint>
  <link name="RHipPitchLink"/>
  <joint name="RKneePitch" type="revolute">
    <parent link="RHipPitchLink"/>
    <child link="RKneePitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 -0.32"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="38.17" lower="0" upper="2.00713" velocity="6.0"/>
  </joint>
  <link name="RKneePitchLink"/>
  <joint name="RAnklePitch" type="revolute">
    <parent link="RKneePitchLink"/>
    <child link="RAnklePitchLink"/>
    <origin rpy="0 0 0" xyz="0 0 -0.29"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="25.76" lower="-0.523599" upper="0.785398" velocity="2.1"/>
  </joint>
  <link name="RAnklePitchLink"/>
  <joint name="RAnkleRoll" type="revolute">
    <parent link="RAnklePitchLink"/>
    <child link="r_ankle"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="25.76" lower="-0.349066" upper="0.349066" velocity="2.1"/>
  </joint>
  <link name="r_ankle"/>
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_ankle"/>
    <child link="r_sole"/>
    <origin rpy="0 0 0" xyz="0 0 -0.0684"/>
  </joint>
  <link name="r_sole"/>
  <link name="RFoot/FSR/FrontLeft_frame"/>
  <joint name="RFoot/FSR/FrontLeft_sensor_fixedjoint" type="fixed">
    <parent link="r_ankle"/>
    <child link="RFoot/FSR/FrontLeft_frame"/>
    <origin rpy="0 0 0" xyz="0.13 0.0337 -0.0646"/>
  </joint>
  <link name="RFoot/FSR/FrontRight_frame"/>
  <joint name="RFoot/FSR/FrontRight_sensor_fixedjoint" type="fixed">
    <parent link="r_ankle"/>
    <child link="RFoot/FSR/FrontRight_frame"/>
    <origin rpy="0 0 0" xyz="0.13 -0.0337 -0.0646"/>
  </joint>
  <link name="base_link"/>
  <joint name="waist" type="fixed">
    <parent link="base_link"/>
    <child link="body"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <link name="torso">
    <inertial>
      <mass value="9.9216"/>
      <inertia ixx="0.129332" ixy="0" ixz="0" iyy="0.126831" iyz="0" izz="0.110627"/>
      <origin rpy="0 0 0" xyz="0.0023 0 -0.04854"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/Torso.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="TrunkYaw" type="revolute">
    <parent link="body"/>
    <child link="torso"/>
    <origin rpy="0 0 0" xyz="0 0 0.2"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="80.902" lower="-0.785398" upper="0.785398" velocity="1.5"/>
  </joint>
  <link name="body">
    <inertial>
      <mass value="4.16277"/>
      <inertia ixx="0.241879" ixy="0" ixz="0" iyy="0.238168" iyz="0" izz="0.0214739"/>
      <origin rpy="0 0 0" xyz="0.00932 0 -0.2119"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/TrunkYaw.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="LShoulderPitchLink"/>
    <origin rpy="-0.158879 -0.0725189 -0.424682" xyz="0.005 0.19 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="19.095" lower="-1.44478" upper="2.22041" velocity="2.2"/>
  </joint>
  <link name="LShoulderPitchLink"/>
  <joint name="LShoulderYaw" type="revolute">
    <parent link="LShoulderPitchLink"/>
    <child link="LShoulderYawLink"/>
    <origin rpy="0 0 0.430457" xyz="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="9.031" lower="-0.430472" upper="1.14032" velocity="4.0"/>
  </joint>
  <link name="LShoulderYawLink">
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/LShoulderYaw.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="LElbowRoll" type="revolute">
    <parent link="LShoulderYawLink"/>
    <child link="LElbowRollLink"/>
    <origin rpy="0.17452 0 0" xyz="0.205 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="7.404" lower="-2.0944" upper="2.0944" velocity="3.7"/>
  </joint>
  <link name="LElbowRollLink"/>
  <joint name="LElbowYaw" type="revolute">
    <parent link="LElbowRollLink"/>
    <child link="LElbowYawLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="6.02" lower="-1.5708" upper="0" velocity="4.0"/>
  </joint>
  <link name="LElbowYawLink"/>
  <joint name="LWristRoll" type="revolute">
    <parent link="LElbowYawLink"/>
    <child link="LWristRollLink"/>
    <origin rpy="0 0 0" xyz="0.1823 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="2.177" lower="-3.66519" upper="0.523599" velocity="1.1"/>
  </joint>
  <link name="LWristRollLink"/>
  <joint name="LWristYaw" type="revolute">
    <parent link="LWristRollLink"/>
    <child link="LWristYawLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.862" lower="-0.436332" upper="0.436332" velocity="2.26"/>
  </joint>
  <link name="LWristYawLink"/>
  <joint name="LWristPitch" type="revolute">
    <parent link="LWristYawLink"/>
    <child link="l_wrist"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="0.6" lower="-0.977384" upper="0.977384" velocity="3.75"/>
  </joint>
  <link name="l_wrist">
    <visual>
      <geometry>
        <mesh filename="package://romeo_description/meshes/V1/visual/LWristPitch.dae" scale="1 1 1"/>
      </geometry>
    </visual>
  </link>
  <joint name="l_gripper_joint" type="fixed">
    <parent link="l_wrist"/>
    <child link="l_gripper"/>
    <origin rpy="-1.57079633 0 0" xyz="0.09 0 -0.02"/>
  </joint>
  <link name="l_gripper"/>
  <!-- the hand: LHand drives the fingers through <mimic> (finger frames illustrative) -->
  <joint name="LHand" type="revolute">
    <parent link="l_wrist"/>
    <child link="LHandLink"/>
    <origin rpy="0 0 0" xyz="0.07 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
  </joint>
  <link name="LHandLink"/>
  <joint name="LFinger11" type="revolute">
    <parent link="l_wrist"/>
    <child link="LFinger11_link"/>
    <origin rpy="-1.5708 0 0.174533" xyz="0.1166 0.0191 -0.0049"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
    <mimic joint="LHand" multiplier="0.999899" offset="0"/>
  </joint>
  <link name="LFinger11_link"/>
  <joint name="LFinger12" type="revolute">
    <parent link="LFinger11_link"/>
    <child link="LFinger12_link"/>
    <origin rpy="0 0 0" xyz="0.0279 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
    <mimic joint="LHand" multiplier="0.999899" offset="0"/>
  </joint>
  <link name="LFinger12_link"/>
  <joint name="LFinger13" type="revolute">
    <parent link="LFinger12_link"/>
    <child link="LFinger13_link"/>
    <origin rpy="0 0 0" xyz="0.0202 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
    <mimic joint="LHand" multiplier="0.999899" offset="0"/>
  </joint>
  <link name="LFinger13_link"/>
  <joint name="LFinger21" type="revolute">
    <parent link="l_wrist"/>
    <child link="LFinger21_link"/>
    <origin rpy="-1.5708 0 -0.174533" xyz="0.1166 -0.0191 -0.0049"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
    <mimic joint="LHand" multiplier="0.999899" offset="0"/>
  </joint>
  <link name="LFinger21_link"/>
  <joint name="LThumb1" type="revolute">
    <parent link="l_wrist"/>
    <child link="LThumb1_link"/>
    <origin rpy="1.5708 0 0.872665" xyz="0.0772 0 -0.0317"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
    <mimic joint="LHand" multiplier="0.999899" offset="0"/>
  </joint>
  <link name="LThumb1_link"/>
  <joint name="LThumb2" type="revolute">
    <parent link="LThumb1_link"/>
    <child link="LThumb2_link"/>
    <origin rpy="0 0 0" xyz="0.0279 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.1" lower="0" upper="1" velocity="1.0"/>
    <mimic joint="LHand" multiplier="0.999899" offset="0"/>
  </joint>
  <link name="LThumb2_link"/>
  <joint name="RShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="RShoulderPitchLink"/>
    <origin rpy="0.158879 -0.0725189 0.424682" xyz="0.005 -0.19 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="19.095" lower="-1.44478" upper="2.22041" velocity="2.2"/>
  </joint>
  <link name="RShoulderPitchLink"/>
  <joint name="RShoulderYaw" type="revolute">
    <parent link="RShoulderPitchLink"/>
    <child link="RShoulderYawLink"/>
    <origin rpy="0 0 -0.430457" xyz="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="9.031" lower="-1.14032" upper="0.430472" velocity="4.0"/>
  </joint>
  <link name="RShoulderYawLink"/>
  <joint name="RElbowRoll" type="revolute">
    <parent link="RShoulderYawLink"/>
    <child link="RElbowRollLink"/>
    <origin rpy="-0.17452 0 0" xyz="0.205 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="7.404" lower="-2.0944" upper="2.0944" velocity="3.7"/>
  </joint>
  <link name="RElbowRollLink"/>
  <joint name="RElbowYaw" type="revolute">
    <parent link="RElbowRollLink"/>
    <child link="RElbowYawLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="6.02" lower="0" upper="1.5708" velocity="4.0"/>
  </joint>
  <link name="RElbowYawLink"/>
  <joint name="RWristRoll" type="revolute">
    <parent link="RElbowYawLink"/>
    <child link="RWristRollLink"/>
    <origin rpy="0 0 0" xyz="0.1823 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit effort="2.177" lower="-0.523599" upper="3.66519" velocity="1.1"/>
  </joint>
  <link name="RWristRollLink"/>
  <joint name="RWristYaw" type="revolute">
    <parent link="RWristRollLink"/>
    <child link="RWristYawLink"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit effort="0.862" lower="-0.436332" upper="0.436332" velocity="2.26"/>
  </joint>
  <link name="RWristYawLink"/>
  <joint name="RWristPitch" type="revolute">
    <parent link="RWristYawLink"/>
    <child link="r_wrist"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="0.6" lower="-0.977384" upper="0.977384" velocity="3.75"/>
  </joint>
  <link name="r_wrist"/>
  <joint name="r_gripper_joint" type="fixed">
    <parent link="r_wrist"/>
    <child link="r_gripper"/>
    <origin rpy="-1.57079633 0 0" xyz="0.09 0 -0.02"/>
  </joint>
  <link name="r_gripper"/>
</robot>
