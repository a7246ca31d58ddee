<!-- expect: 8: joint 'j' has an axis of length 0 -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
    <axis xyz="0 0 0"/>
  </joint>
</robot>
