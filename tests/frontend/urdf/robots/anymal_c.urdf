<?xml version="1.0" encoding="utf-8"?>
<!-- =================================================================================== -->
<!--   Copyright 2020 ANYbotics, https://www.anybotics.com                               -->
<!-- =================================================================================== -->
<!-- This file contains the description of the ANYmal C robot. -->
<!-- singc test fixture (tests/frontend/urdf/robots): an ANYmal C-like quadruped modelled on
     anymal_c_simple_description (urdf/anymal.urdf). The leg numbers are that file's: each
     drive sits on a fixed joint turned by +-2.61799387799 (150 deg) or pi/2 about an axis, the
     drive's output joint has a zero <origin>, HAA limits -0.72 .. 0.49, HFE and KFE limits
     +-9.42477796077 (3 pi, wider than 2 pi), axes "1 0 0" or "-1 0 0". The text is written for
     these tests. Kept: the 4-space indentation, rpy "0 0 -0.0" and "0 0 0.0", the
     non-URDF <self_filter> inside the base link, a Gazebo <plugin> block, an IMU on a fixed
     joint. Changed on purpose, to test readers, and not in the ANYbotics file: a floating
     joint "floating_base" from a "world" link to base (as floating-base tools add it), and
     each foot's fixed joint named like its child link (LF_FOOT), where the ANYbotics file
     writes "LF_shank_fixed_LF_FOOT". Cameras, lidar, shells and the other legs' visuals are
     left out. -->
<robot name="anymal">
    <link name="world"/>
    <joint name="floating_base" type="floating">
        <parent link="world"/>
        <child link="base"/>
        <origin rpy="0 0 0" xyz="0 0 0.62"/>
    </joint>
    <!-- Base link -->
    <link name="base">
        <visual>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/base.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
        <collision>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <geometry>
                <box size="0.58 0.14 0.18"/>
            </geometry>
        </collision>
        <collision>
            <origin rpy="0 1.57079632679 0" xyz="0.2175 0.07 0"/>
            <geometry>
                <cylinder length="0.145" radius="0.09"/>
            </geometry>
        </collision>
        <!-- Shell self filtering -->
        <self_filter>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <geometry>
                <box size="1.05 0.5 0.5"/>
            </geometry>
        </self_filter>
    </link>
    <!-- Fixed joint to add dummy inertia link -->
    <joint name="base_to_base_inertia" type="fixed">
        <parent link="base"/>
        <child link="base_inertia"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
    </joint>
    <!-- Dummy inertia link, because KDL cannot have inertia on the base link -->
    <link name="base_inertia">
        <inertial>
            <origin rpy="0 0 0" xyz="-0.018 -0.002 0.024"/>
            <mass value="6.222"/>
            <inertia ixx="0.017938806" ixy="0.00387963" ixz="0.001500772" iyy="0.370887745" iyz="6.8963e-05" izz="0.372497653"/>
        </inertial>
    </link>
    <!-- Fixed joint base topshell -->
    <joint name="base_bottom_shell" type="fixed">
        <parent link="base"/>
        <child link="bottom_shell"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
    </joint>
    <!-- Bottom shell link -->
    <link name="bottom_shell">
        <inertial>
            <origin rpy="0 0 0" xyz="-0.00333 1e-05 -0.07705"/>
            <mass value="1.15"/>
            <inertia ixx="0.00927353677" ixy="5.41222e-06" ixz="9.039821e-05" iyy="0.06134388239" iyz="2.3042e-07" izz="0.06853531465"/>
        </inertial>
    </link>
    <!-- Fixed joint base face -->
    <joint name="base_face_front" type="fixed">
        <parent link="base"/>
        <child link="face_front"/>
        <origin rpy="0 0 -0.0" xyz="0.4145 0 0"/>
    </joint>
    <link name="face_front"/>
    <joint name="base_face_rear" type="fixed">
        <parent link="base"/>
        <child link="face_rear"/>
        <origin rpy="0 0 3.14159265359" xyz="-0.4145 0 0"/>
    </joint>
    <link name="face_rear"/>
    <!-- IMU Gazebo Plug-in -->
    <gazebo>
      <plugin filename="libhector_gazebo_ros_imu.so" name="imu_controller">
        <updateRate>400.0</updateRate>
        <bodyName>imu_link</bodyName>
        <topicName>imu/data</topicName>
        <accelDrift>1e-15 1e-15 1e-15</accelDrift>
        <headingDrift>1e-15</headingDrift>
      </plugin>
    </gazebo>
    <!-- IMU link -->
    <link name="imu_link">
        <inertial>
            <mass value="0.01"/>
            <origin xyz="0 0 0"/>
            <inertia ixx="5.63333333333e-07" ixy="0.0" ixz="0.0" iyy="9.6e-07" iyz="0.0" izz="5.63333333333e-07"/>
        </inertial>
    </link>
    <!-- IMU joint -->
    <joint name="imu_joint" type="fixed">
        <parent link="base"/>
        <child link="imu_link"/>
        <origin rpy="0.0 0.0 0.0" xyz="0.2488 0.00835 0.04628"/>
    </joint>
    <!-- joint base HAA -->
    <joint name="base_LF_HAA" type="fixed">
        <parent link="base"/>
        <child link="LF_HAA_link"/>
        <origin rpy="2.61799387799 0 0.0" xyz="0.2999 0.104 0.0"/>
    </joint>
    <!-- Drive link -->
    <link name="LF_HAA_link">
        <visual>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
        <inertial>
            <origin rpy="0 0 0" xyz="-0.063 7e-05 0.00046"/>
            <mass value="2.04"/>
            <inertia ixx="0.001053013" ixy="4.527e-05" ixz="8.855e-05" iyy="0.001805509" iyz="9.909e-05" izz="0.001765827"/>
        </inertial>
    </link>
    <!-- joint Drive output -->
    <joint name="LF_HAA" type="revolute">
        <parent link="LF_HAA_link"/>
        <child link="LF_HIP"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="1 0 0"/>
        <limit effort="80.0" lower="-0.72" upper="0.49" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <!-- Drive output link -->
    <link name="LF_HIP">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <mass value="0.001"/>
            <inertia ixx="0.000001" ixy="0.0" ixz="0.0" iyy="0.000001" iyz="0.0" izz="0.000001"/>
        </inertial>
    </link>
    <!-- joint HAA hip -->
    <joint name="LF_HIP_LF_hip_fixed" type="fixed">
        <parent link="LF_HIP"/>
        <child link="LF_hip_fixed"/>
        <origin rpy="-2.61799387799 0 0.0" xyz="0 0 0"/>
    </joint>
    <!-- Hip link -->
    <link name="LF_hip_fixed">
        <visual>
            <origin rpy="0 0 0.0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/hip_l.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
    </link>
    <!-- joint hip HFE -->
    <joint name="LF_hip_fixed_LF_HFE" type="fixed">
        <parent link="LF_hip_fixed"/>
        <child link="LF_HFE_link"/>
        <origin rpy="0 0 1.57079632679" xyz="0.0599 0.08381 0.0"/>
    </joint>
    <!-- Drive link -->
    <link name="LF_HFE_link">
        <visual>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
    </link>
    <!-- joint Drive output -->
    <joint name="LF_HFE" type="revolute">
        <parent link="LF_HFE_link"/>
        <child link="LF_THIGH"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <!-- Drive output link -->
    <link name="LF_THIGH">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <mass value="0.001"/>
            <inertia ixx="0.000001" ixy="0.0" ixz="0.0" iyy="0.000001" iyz="0.0" izz="0.000001"/>
        </inertial>
    </link>
    <!-- joint HFE thigh -->
    <joint name="LF_THIGH_LF_thigh_fixed" type="fixed">
        <parent link="LF_THIGH"/>
        <child link="LF_thigh_fixed"/>
        <origin rpy="0 0 -1.57079632679" xyz="0 0 0"/>
    </joint>
    <!-- Thigh link -->
    <link name="LF_thigh_fixed">
        <visual>
            <origin rpy="0 0 0.0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
    </link>
    <!-- joint thigh KFE -->
    <joint name="LF_thigh_fixed_LF_KFE" type="fixed">
        <parent link="LF_thigh_fixed"/>
        <child link="LF_KFE_link"/>
        <origin rpy="0 0 1.57079632679" xyz="0.0 0.1003 -0.285"/>
    </joint>
    <!-- Drive link -->
    <link name="LF_KFE_link">
        <visual>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
    </link>
    <!-- joint Drive output -->
    <joint name="LF_KFE" type="revolute">
        <parent link="LF_KFE_link"/>
        <child link="LF_SHANK"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <!-- Drive output link -->
    <link name="LF_SHANK">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <mass value="0.001"/>
            <inertia ixx="0.000001" ixy="0.0" ixz="0.0" iyy="0.000001" iyz="0.0" izz="0.000001"/>
        </inertial>
    </link>
    <!-- joint KFE shank -->
    <joint name="LF_shank_LF_shank_fixed" type="fixed">
        <parent link="LF_SHANK"/>
        <child link="LF_shank_fixed"/>
        <origin rpy="0 0 -1.57079632679" xyz="0 0 0"/>
    </joint>
    <!-- Shank link -->
    <link name="LF_shank_fixed">
        <visual>
            <origin rpy="0 0 0.0" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://anymal_c_simple_description/meshes/shank_l.dae" scale="1.0 1.0 1.0"/>
            </geometry>
        </visual>
    </link>
    <!-- Leg configurations: xx (knees bent inwards), xo (knees bent backwards) -->
    <!-- joint shank foot (named like its child link: "LF_shank_fixed_LF_FOOT" in the ANYbotics file) -->
    <joint name="LF_FOOT" type="fixed">
        <parent link="LF_shank_fixed"/>
        <child link="LF_FOOT"/>
        <origin rpy="0 0 0" xyz="0.08795 0.01305 -0.33797"/>
    </joint>
    <!-- Foot link -->
    <link name="LF_FOOT">
        <collision>
            <origin xyz="0 0 0.0225"/>
            <geometry>
                <sphere radius="0.03"/>
            </geometry>
        </collision>
    </link>
    <!-- RF leg: visuals and inertials left out -->
    <joint name="base_RF_HAA" type="fixed">
        <parent link="base"/>
        <child link="RF_HAA_link"/>
        <origin rpy="-2.61799387799 0 0.0" xyz="0.2999 -0.104 0.0"/>
    </joint>
    <link name="RF_HAA_link"/>
    <joint name="RF_HAA" type="revolute">
        <parent link="RF_HAA_link"/>
        <child link="RF_HIP"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="1 0 0"/>
        <limit effort="80.0" lower="-0.49" upper="0.72" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="RF_HIP"/>
    <joint name="RF_HIP_RF_hip_fixed" type="fixed">
        <parent link="RF_HIP"/>
        <child link="RF_hip_fixed"/>
        <origin rpy="2.61799387799 0 0.0" xyz="0 0 0"/>
    </joint>
    <link name="RF_hip_fixed"/>
    <joint name="RF_hip_fixed_RF_HFE" type="fixed">
        <parent link="RF_hip_fixed"/>
        <child link="RF_HFE_link"/>
        <origin rpy="0 0 -1.57079632679" xyz="0.0599 -0.08381 0.0"/>
    </joint>
    <link name="RF_HFE_link"/>
    <joint name="RF_HFE" type="revolute">
        <parent link="RF_HFE_link"/>
        <child link="RF_THIGH"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="-1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="RF_THIGH"/>
    <joint name="RF_THIGH_RF_thigh_fixed" type="fixed">
        <parent link="RF_THIGH"/>
        <child link="RF_thigh_fixed"/>
        <origin rpy="0 0 1.57079632679" xyz="0 0 0"/>
    </joint>
    <link name="RF_thigh_fixed"/>
    <joint name="RF_thigh_fixed_RF_KFE" type="fixed">
        <parent link="RF_thigh_fixed"/>
        <child link="RF_KFE_link"/>
        <origin rpy="0 0 -1.57079632679" xyz="0.0 -0.1003 -0.285"/>
    </joint>
    <link name="RF_KFE_link"/>
    <joint name="RF_KFE" type="revolute">
        <parent link="RF_KFE_link"/>
        <child link="RF_SHANK"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="-1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="RF_SHANK"/>
    <joint name="RF_shank_RF_shank_fixed" type="fixed">
        <parent link="RF_SHANK"/>
        <child link="RF_shank_fixed"/>
        <origin rpy="0 0 1.57079632679" xyz="0 0 0"/>
    </joint>
    <link name="RF_shank_fixed"/>
    <!-- ("RF_shank_fixed_RF_FOOT" in the ANYbotics file) -->
    <joint name="RF_FOOT" type="fixed">
        <parent link="RF_shank_fixed"/>
        <child link="RF_FOOT"/>
        <origin rpy="0 0 0" xyz="0.08795 -0.01305 -0.33797"/>
    </joint>
    <link name="RF_FOOT"/>
    <!-- LH leg: visuals and inertials left out -->
    <joint name="base_LH_HAA" type="fixed">
        <parent link="base"/>
        <child link="LH_HAA_link"/>
        <origin rpy="-2.61799387799 0 -3.14159265359" xyz="-0.2999 0.104 0.0"/>
    </joint>
    <link name="LH_HAA_link"/>
    <joint name="LH_HAA" type="revolute">
        <parent link="LH_HAA_link"/>
        <child link="LH_HIP"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="-1 0 0"/>
        <limit effort="80.0" lower="-0.72" upper="0.49" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="LH_HIP"/>
    <joint name="LH_HIP_LH_hip_fixed" type="fixed">
        <parent link="LH_HIP"/>
        <child link="LH_hip_fixed"/>
        <origin rpy="-2.61799387799 0 -3.14159265359" xyz="0 0 0"/>
    </joint>
    <link name="LH_hip_fixed"/>
    <joint name="LH_hip_fixed_LH_HFE" type="fixed">
        <parent link="LH_hip_fixed"/>
        <child link="LH_HFE_link"/>
        <origin rpy="0 0 1.57079632679" xyz="-0.0599 0.08381 0.0"/>
    </joint>
    <link name="LH_HFE_link"/>
    <joint name="LH_HFE" type="revolute">
        <parent link="LH_HFE_link"/>
        <child link="LH_THIGH"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="LH_THIGH"/>
    <joint name="LH_THIGH_LH_thigh_fixed" type="fixed">
        <parent link="LH_THIGH"/>
        <child link="LH_thigh_fixed"/>
        <origin rpy="0 0 -1.57079632679" xyz="0 0 0"/>
    </joint>
    <link name="LH_thigh_fixed"/>
    <joint name="LH_thigh_fixed_LH_KFE" type="fixed">
        <parent link="LH_thigh_fixed"/>
        <child link="LH_KFE_link"/>
        <origin rpy="0 0 1.57079632679" xyz="0.0 0.1003 -0.285"/>
    </joint>
    <link name="LH_KFE_link"/>
    <joint name="LH_KFE" type="revolute">
        <parent link="LH_KFE_link"/>
        <child link="LH_SHANK"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="LH_SHANK"/>
    <joint name="LH_shank_LH_shank_fixed" type="fixed">
        <parent link="LH_SHANK"/>
        <child link="LH_shank_fixed"/>
        <origin rpy="0 0 -1.57079632679" xyz="0 0 0"/>
    </joint>
    <link name="LH_shank_fixed"/>
    <!-- ("LH_shank_fixed_LH_FOOT" in the ANYbotics file) -->
    <joint name="LH_FOOT" type="fixed">
        <parent link="LH_shank_fixed"/>
        <child link="LH_FOOT"/>
        <origin rpy="0 0 0" xyz="-0.08795 0.01305 -0.33797"/>
    </joint>
    <link name="LH_FOOT"/>
    <!-- RH leg: visuals and inertials left out -->
    <joint name="base_RH_HAA" type="fixed">
        <parent link="base"/>
        <child link="RH_HAA_link"/>
        <origin rpy="2.61799387799 0 -3.14159265359" xyz="-0.2999 -0.104 0.0"/>
    </joint>
    <link name="RH_HAA_link"/>
    <joint name="RH_HAA" type="revolute">
        <parent link="RH_HAA_link"/>
        <child link="RH_HIP"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="-1 0 0"/>
        <limit effort="80.0" lower="-0.49" upper="0.72" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="RH_HIP"/>
    <joint name="RH_HIP_RH_hip_fixed" type="fixed">
        <parent link="RH_HIP"/>
        <child link="RH_hip_fixed"/>
        <origin rpy="2.61799387799 0 -3.14159265359" xyz="0 0 0"/>
    </joint>
    <link name="RH_hip_fixed"/>
    <joint name="RH_hip_fixed_RH_HFE" type="fixed">
        <parent link="RH_hip_fixed"/>
        <child link="RH_HFE_link"/>
        <origin rpy="0 0 -1.57079632679" xyz="-0.0599 -0.08381 0.0"/>
    </joint>
    <link name="RH_HFE_link"/>
    <joint name="RH_HFE" type="revolute">
        <parent link="RH_HFE_link"/>
        <child link="RH_THIGH"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="-1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="RH_THIGH"/>
    <joint name="RH_THIGH_RH_thigh_fixed" type="fixed">
        <parent link="RH_THIGH"/>
        <child link="RH_thigh_fixed"/>
        <origin rpy="0 0 1.57079632679" xyz="0 0 0"/>
    </joint>
    <link name="RH_thigh_fixed"/>
    <joint name="RH_thigh_fixed_RH_KFE" type="fixed">
        <parent link="RH_thigh_fixed"/>
        <child link="RH_KFE_link"/>
        <origin rpy="0 0 -1.57079632679" xyz="0.0 -0.1003 -0.285"/>
    </joint>
    <link name="RH_KFE_link"/>
    <joint name="RH_KFE" type="revolute">
        <parent link="RH_KFE_link"/>
        <child link="RH_SHANK"/>
        <origin rpy="0 0 0" xyz="0 0 0"/>
        <axis xyz="-1 0 0"/>
        <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5"/>
        <dynamics damping="0.0" friction="0.0"/>
    </joint>
    <link name="RH_SHANK"/>
    <joint name="RH_shank_RH_shank_fixed" type="fixed">
        <parent link="RH_SHANK"/>
        <child link="RH_shank_fixed"/>
        <origin rpy="0 0 1.57079632679" xyz="0 0 0"/>
    </joint>
    <link name="RH_shank_fixed"/>
    <!-- ("RH_shank_fixed_RH_FOOT" in the ANYbotics file) -->
    <joint name="RH_FOOT" type="fixed">
        <parent link="RH_shank_fixed"/>
        <child link="RH_FOOT"/>
        <origin rpy="0 0 0" xyz="-0.08795 -0.01305 -0.33797"/>
    </joint>
    <link name="RH_FOOT"/>
</robot>
