<!-- expect: 5: joint 'j' (revolute) has no <limit>, which URDF requires (a joint that turns all the way round is 'continuous') -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="revolute">
    <parent link="base"/>
    <child link="tip"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
