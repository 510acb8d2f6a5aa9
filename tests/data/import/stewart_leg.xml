<!-- A Gough-Stewart platform written for ocmb's import tests: the geometry of
     mechanisms/uw_hexapod.yaml in metres (its inches x 0.0254), S-P-S struts.
     The payload is a child of strut1's rod, on its top ball joint; the other
     struts close on it with a <connect> (a ball joint at the anchor). Each
     strut: body strutN at the base point (ball joint strutN_base), body
     strutN_rod sliding along the strut (strutN_actuator, driven by a motor).
     strutN_top becomes joint top of chain strutN, as the hexapod loader names it. -->
<mujoco model="UW mutually orthogonal hexapod (representative dimensions)">
  <worldbody>
    <body name="strut1" pos="0.0974779102 -0.0168220898 0.007332345">
      <joint name="strut1_base" type="ball"/>
      <geom type="capsule" fromto="0 0 0 -0.01073529729999999 0.0400647027 0.0293294054" size="0.002"/>
      <body name="strut1_rod">
        <joint name="strut1_actuator" type="slide" axis="-0.21132470775879697 0.7886750923535754 0.5773503845947783"/>
        <geom type="capsule" fromto="-0.01073529729999999 0.0400647027 0.0293294054 -0.02147059459999999 0.08012940539999999 0.0586588108" size="0.002"/>
        <body name="platform" pos="-0.0974779102 0.0168220898 0.0293294054">
          <joint name="strut1_top" type="ball" pos="0.0760073156 0.0633073156 0.0293294054"/>
          <geom type="cylinder" size="0.1 0.002"/>
        </body>
      </body>
    </body>
    <body name="strut2" pos="0.0928294054 -0.0341705946 0.007332345">
      <joint name="strut2_base" type="ball"/>
      <geom type="capsule" fromto="0 0 0 -0.0293294054 -0.0293294054 0.0293294054" size="0.002"/>
      <body name="strut2_rod">
        <joint name="strut2_actuator" type="slide" axis="-0.5773502691896257 -0.5773502691896257 0.5773502691896257"/>
        <geom type="capsule" fromto="-0.0293294054 -0.0293294054 0.0293294054 -0.0586588108 -0.0586588108 0.0586588108" size="0.002"/>
      </body>
    </body>
    <body name="strut3" pos="-0.0341705946 0.0928294054 0.007332345">
      <joint name="strut3_base" type="ball"/>
      <geom type="capsule" fromto="0 0 0 -0.0293294054 -0.0293294054 0.0293294054" size="0.002"/>
      <body name="strut3_rod">
        <joint name="strut3_actuator" type="slide" axis="-0.5773502691896257 -0.5773502691896257 0.5773502691896257"/>
        <geom type="capsule" fromto="-0.0293294054 -0.0293294054 0.0293294054 -0.0586588108 -0.0586588108 0.0586588108" size="0.002"/>
      </body>
    </body>
    <body name="strut4" pos="-0.0168220898 0.0974779102 0.007332345">
      <joint name="strut4_base" type="ball"/>
      <geom type="capsule" fromto="0 0 0 0.0400647027 -0.01073529729999999 0.0293294054" size="0.002"/>
      <body name="strut4_rod">
        <joint name="strut4_actuator" type="slide" axis="0.7886750923535754 -0.21132470775879697 0.5773503845947783"/>
        <geom type="capsule" fromto="0.0400647027 -0.01073529729999999 0.0293294054 0.08012940539999999 -0.02147059459999999 0.0586588108" size="0.002"/>
      </body>
    </body>
    <body name="strut5" pos="-0.0633073156 -0.0760073156 0.007332345">
      <joint name="strut5_base" type="ball"/>
      <geom type="capsule" fromto="0 0 0 0.0400647027 -0.01073529729999999 0.0293294054" size="0.002"/>
      <body name="strut5_rod">
        <joint name="strut5_actuator" type="slide" axis="0.7886750923535754 -0.21132470775879697 0.5773503845947783"/>
        <geom type="capsule" fromto="0.0400647027 -0.01073529729999999 0.0293294054 0.08012940539999999 -0.02147059459999999 0.0586588108" size="0.002"/>
      </body>
    </body>
    <body name="strut6" pos="-0.0760073156 -0.0633073156 0.007332345">
      <joint name="strut6_base" type="ball"/>
      <geom type="capsule" fromto="0 0 0 -0.01073529729999999 0.0400647027 0.0293294054" size="0.002"/>
      <body name="strut6_rod">
        <joint name="strut6_actuator" type="slide" axis="-0.21132470775879697 0.7886750923535754 0.5773503845947783"/>
        <geom type="capsule" fromto="-0.01073529729999999 0.0400647027 0.0293294054 -0.02147059459999999 0.08012940539999999 0.0586588108" size="0.002"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="strut2_top" body1="strut2_rod" body2="platform" anchor="-0.0586588108 -0.0586588108 0.0586588108"/>
    <connect name="strut3_top" body1="strut3_rod" body2="platform" anchor="-0.0586588108 -0.0586588108 0.0586588108"/>
    <connect name="strut4_top" body1="strut4_rod" body2="platform" anchor="0.08012940539999999 -0.02147059459999999 0.0586588108"/>
    <connect name="strut5_top" body1="strut5_rod" body2="platform" anchor="0.08012940539999999 -0.02147059459999999 0.0586588108"/>
    <connect name="strut6_top" body1="strut6_rod" body2="platform" anchor="-0.02147059459999999 0.08012940539999999 0.0586588108"/>
  </equality>
  <actuator>
    <motor name="strut1_motor" joint="strut1_actuator"/>
    <motor name="strut2_motor" joint="strut2_actuator"/>
    <motor name="strut3_motor" joint="strut3_actuator"/>
    <motor name="strut4_motor" joint="strut4_actuator"/>
    <motor name="strut5_motor" joint="strut5_actuator"/>
    <motor name="strut6_motor" joint="strut6_actuator"/>
  </actuator>
</mujoco>
