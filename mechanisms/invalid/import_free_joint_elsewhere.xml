<!-- A second floating body ('loose') besides the payload the legs hold. -->
<mujoco model="loose body">
  <worldbody>
    <body name="platform" pos="0 0 1">
      <freejoint name="platform_free"/>
      <geom type="sphere" size="0.05"/>
    </body>
    <body name="leg1" pos="1 0 0">
      <joint name="leg1_base" type="ball"/>
      <geom type="sphere" size="0.05"/>
      <body name="leg1_rod">
        <joint name="leg1_actuator" type="slide" axis="-0.7071 0 0.7071"/>
        <geom type="sphere" size="0.05"/>
      </body>
    </body>
    <body name="leg2" pos="-1 0 0">
      <joint name="leg2_base" type="ball"/>
      <geom type="sphere" size="0.05"/>
      <body name="leg2_rod">
        <joint name="leg2_actuator" type="slide" axis="0.7071 0 0.7071"/>
        <geom type="sphere" size="0.05"/>
      </body>
    </body>
    <body name="loose" pos="0 3 0">
      <freejoint name="loose_free"/>
      <geom type="sphere" size="0.05"/>
    </body>
  </worldbody>
  <equality>
    <connect name="leg1_top" body1="leg1_rod" body2="platform" anchor="-1 0 1"/>
    <connect name="leg2_top" body1="leg2_rod" body2="platform" anchor="1 0 1"/>
  </equality>
  <actuator>
    <motor joint="leg1_actuator"/>
    <motor joint="leg2_actuator"/>
  </actuator>
</mujoco>
