<!-- expect: 4: links 'base' and 'stray' both have no parent: a URDF is one tree -->
<robot name="bad">
  <link name="base"/>
  <link name="stray"/>
  <link name="tip"/>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
</robot>
