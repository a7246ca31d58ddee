<!-- expect: 16: joint 'j2' mimics 'j1': singc cannot tie one joint's value to another's; remove <mimic> to analyse both as independent joints -->
<robot name="bad">
  <link name="base"/>
  <link name="middle"/>
  <link name="tip"/>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="middle"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="middle"/>
    <child link="tip"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/>
    <mimic joint="j1" multiplier="-1"/>
  </joint>
</robot>
