<!-- expect: -: the chain from 'base' to 'tip' has no joint that moves -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <joint name="weld" type="fixed">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
</robot>
