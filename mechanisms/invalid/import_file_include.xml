<!-- An <include> would read another file: ocmb imports one self-contained file. -->
<mujoco model="platform">
  <include file="legs.xml"/>
  <worldbody>
    <body name="platform" pos="0 0 1">
      <geom type="sphere" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
