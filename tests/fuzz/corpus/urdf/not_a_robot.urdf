<!-- expect: 2: the top element is <model>, not <robot>: not a URDF file -->
<model name="bad">
  <link name="tip"/>
</model>
