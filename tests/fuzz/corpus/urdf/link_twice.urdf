<!-- expect: 5: link 'tip' is declared twice (first at line 4) -->
<robot name="bad">
  <link name="base"/>
  <link name="tip"/>
  <link name="tip"/>
</robot>
