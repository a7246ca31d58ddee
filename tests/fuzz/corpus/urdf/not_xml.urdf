<!-- expect: 3: not an XML file: a closing tag that does not match the element it closes -->
<robot name="bad">
  <link name="base">
  <link name="tip"/>
</robot>
