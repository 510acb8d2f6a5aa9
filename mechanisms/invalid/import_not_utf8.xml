<!-- A model whose name holds a byte that is not UTF-8 (0xFF): the YAML ocmb writes must be UTF-8. -->
<mujoco model="badÿname">
  <worldbody>
    <body name="a" pos="1 0 0">
      <joint name="a_hinge" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.1"/>
    </body>
  </worldbody>
</mujoco>
