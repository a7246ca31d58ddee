<?xml version="1.0" encoding="utf-8"?>
<!-- A planar 2R arm (links 1 and 0.8 long in the xy plane, det J = 0.8 sin(elbow)) whose names
     are what generators and people write: dots, dashes, spaces, quotes, a trailing backslash,
     a non-ASCII letter, a reserved word of .sym, a joint named like a link. singc makes each an
     identifier (names.hpp); the generated C++ and the CSV columns must stay valid whatever the
     file holds. -->
<robot name="odd-names 2r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base_link"/>
  <link name="upper-arm"/>
  <link name="fore arm"/>
  <link name="link"/>
  <link name="tool\"/>
  <joint name="base_link-upper-arm" type="fixed">
    <parent link="base_link"/>
    <child link="upper-arm"/>
    <axis xyz="0 0 0"/>
  </joint>
  <joint name="shoulder.pitch &quot;A&quot;" type="continuous">
    <parent link="upper-arm"/>
    <child link="fore arm"/>
    <axis xyz="0 0 1"/>
    <limit effort="150.0" velocity="3.15"/>
  </joint>
  <joint name="Ellbogen_ä\" type="revolute">
    <parent link="fore arm"/>
    <child link="link"/>
    <origin xyz="1 0 0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265359" upper="3.14159265359" effort="1" velocity="1"/>
  </joint>
  <joint name="link" type="fixed">
    <parent link="link"/>
    <child link="tool\"/>
    <origin xyz="0.8 0 0"/>
  </joint>
</robot>
