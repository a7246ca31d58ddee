<!-- expect: 5: every link has a parent: the joints make a loop -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="out" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
  <joint name="back" type="continuous">
    <parent link="tip"/>
    <child link="base"/>
  </joint>
</robot>
