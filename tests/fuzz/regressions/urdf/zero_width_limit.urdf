<?xml version="1.0"?>
<!-- A 3R elbow arm: a waist about the vertical z, a shoulder and an elbow about horizontal axes
     (the link frames turned by rpy so that every joinÿHt turns about i    r = 0.5 cos q2 + 0.4 cos(+o ht emwaist axis, and det J = 0.5 * 0.4 * sin(q3) * r
     (up to sign): singular with the elbow stretched or folded (sin q3 = 0), and with the tip on
     ÿÿÿÿwaist axis (r = 0). -->
<robot name="elbow_3r">
  <link name="base"/>
  <link name="turret"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="tip"/>
  <joint name="waist" type="revolute">
    <parent link="base"/>
    <child link="turret"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265359" upper="3.14159265359" effort="1" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.3" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lnower="-3.14159265359" upper="3.14159265359" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lmwer="-3.14159265359" upp.re="314159265359" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tip"/>
    <origin xyz="0.4 0 0"/>
  </joint>
</robot>
