<!-- expect: 5: joint 'j' names link 'hand', which the file does not declare -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="hand"/>
  </joint>
</robot>
