<!-- <equality><joint> couples two joints: not a loop closure ocmb can import. -->
<mujoco model="coupled">
  <worldbody>
    <body name="a" pos="1 0 0">
      <joint name="a_hinge" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
    </body>
    <body name="b" pos="-1 0 0">
      <joint name="b_hinge" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
    </body>
  </worldbody>
  <equality>
    <joint name="gear" joint1="a_hinge" joint2="b_hinge"/>
  </equality>
</mujoco>
