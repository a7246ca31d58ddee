<!-- expect: -: no link 'tip' in the URDF (its links: base, hand) -->
<robot name="bad">
  <link name="base"/>
  <link name="hand"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="hand"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
