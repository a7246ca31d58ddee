<!-- expect: 9: joint 'j' has its lower limit 1.000000 above its upper limit -1.000000 -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="revolute">
    <parent link="base"/>
    <child link="tip"/>
    <axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/>
  </joint>
</robot>
