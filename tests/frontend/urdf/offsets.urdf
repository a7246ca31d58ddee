<?xml version="1.0"?>
<!-- Fixed joints and rpy offsets that are no multiples of pi/2, an axis not of unit length, a
     prismatic joint, a limit written with spaces, and links off the chain (a camera, a second
     finger): a 4-joint chain from base to flange whose transforms are all general. Everything
     but links and joints (visual, inertial, gazebo, transmission) is there to be ignored. -->
<robot name="offsets">
  <link name="world"/>
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
    <inertial><mass value="1"/></inertial>
  </link>
  <link name="column"/>
  <link name="carriage"/>
  <link name="arm"/>
  <link name="wrist"/>
  <link name="flange"/>
  <link name="camera"/>
  <link name="finger"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.1 -0.2 0.05" rpy="0.1 -0.2 0.3"/>
  </joint>
  <joint name="turn" type="continuous">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 2"/>
  </joint>
  <joint name="lift" type="prismatic">
    <parent link="column"/>
    <child link="carriage"/>
    <origin xyz="0.05 0 0.1" rpy="0 0.25 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.8" effort="10" velocity="0.5"/>
  </joint>
  <joint name="swing" type="revolute">
    <parent link="carriage"/>
    <child link="arm"/>
    <origin xyz="0.3 0 0" rpy="0.4 0 0.5"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower=" -2 " upper="2 " effort="10" velocity="1"/>
  </joint>
  <joint name="arm_to_wrist" type="fixed">
    <parent link="arm"/>
    <child link="wrist"/>
    <origin xyz="0.25 0.05 0" rpy="-0.3 0.1 0.7"/>
  </joint>
  <joint name="roll" type="revolute">
    <parent link="wrist"/>
    <child link="flange"/>
    <origin xyz="0.1 0 0.02" rpy="0 1.5707963267948966 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="column"/>
    <child link="camera"/>
    <origin xyz="0 0.1 0.3"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="flange"/>
    <child link="finger"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <transmission name="t1"><type>transmission_interface/SimpleTransmission</type></transmission>
  <gazebo reference="arm"><material>Gazebo/Orange</material></gazebo>
</robot>
