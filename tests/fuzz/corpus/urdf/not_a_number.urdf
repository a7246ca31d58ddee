<!-- expect: 8: '0.5x' in <origin xyz> is not a number -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
    <origin xyz="0 0.5x 0"/>
  </joint>
</robot>
