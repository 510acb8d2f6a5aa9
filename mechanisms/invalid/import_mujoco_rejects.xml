<!-- MuJoCo rejects the misspelt attribute 'axsi'. -->
<mujoco model="typo">
  <worldbody>
    <body name="arm" pos="0 0 1">
      <joint name="shoulder" type="hinge" axsi="0 0 1"/>
      <geom type="sphere" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
