<!-- The 3-RRR planar parallel mechanism of tests/data/three_rrr_fifteen_decimals.yaml,
     written for ocmb's import tests. The platform is a child of leg1 (on its top
     hinge); legs 2 and 3 end in a tip body on their top hinge, welded to the
     platform, so every leg keeps its three revolute joints. Motors drive the
     base hinges. -->
<mujoco model="3-RRR planar (15 decimals)">
  <default>
    <geom type="sphere" size="0.01"/>
    <joint type="hinge" axis="0 0 1"/>
  </default>
  <worldbody>
    <body name="leg1" pos="0 1 0">
      <joint name="leg1_base"/>
      <geom/>
      <body name="leg1_distal" pos="-0.330718913883074 -0.375 0">
        <joint name="leg1_elbow"/>
        <geom/>
        <body name="platform" pos="0.330718913883074 -0.625 0">
          <joint name="leg1_top" pos="0 0.25 0"/>
          <geom/>
        </body>
      </body>
    </body>
    <body name="leg2" pos="-0.866025403784439 -0.5 0">
      <joint name="leg2_base"/>
      <geom/>
      <body name="leg2_distal" pos="0.490118983360702 -0.09891098093474 0">
        <joint name="leg2_elbow"/>
        <geom/>
        <body name="leg2_tip" pos="0.159400069477627 0.47391098093474 0">
          <joint name="leg2_top"/>
          <geom/>
        </body>
      </body>
    </body>
    <body name="leg3" pos="0.866025403784438 -0.5 0">
      <joint name="leg3_base"/>
      <geom/>
      <body name="leg3_distal" pos="-0.159400069477627 0.47391098093474 0">
        <joint name="leg3_elbow"/>
        <geom/>
        <body name="leg3_tip" pos="-0.490118983360701 -0.09891098093474 0">
          <joint name="leg3_top"/>
          <geom/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <weld name="leg2_closure" body1="leg2_tip" body2="platform"/>
    <weld name="leg3_closure" body1="leg3_tip" body2="platform"/>
  </equality>
  <actuator>
    <motor name="leg1_motor" joint="leg1_base"/>
    <motor name="leg2_motor" joint="leg2_base"/>
    <motor name="leg3_motor" joint="leg3_base"/>
  </actuator>
</mujoco>
