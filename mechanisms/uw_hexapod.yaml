# The University of Wyoming mutually orthogonal (cubic) hexapod of the paper's §4,
# used for precision pointing about x and y.
#
# Dimensions are REPRESENTATIVE, not the real machine's: the paper gives only the
# stroke (±0.025 in) and the cubic geometry. Here the struts lie on six edges of a
# 5 in cube (the edges joining the three vertices next to the bottom vertex to the
# three next to the top one), inset 10 % at both ends, with the cube's body
# diagonal vertical; the payload frame sits at the cube centre, where the
# Jacobian decouples rotation from translation. Flexure joints behave as
# spherical joints at both strut ends.
ocmb: 1
name: UW mutually orthogonal hexapod (representative dimensions)
units: {length: in, angle: deg}
hexapod:
  joints: {base: spherical, top: spherical}
  stroke: 0.025
  struts:
    - {name: strut1, base: [3.837713, -0.662287, 0.288675], top: [2.992414, 2.492414, 1.154701]}
    - {name: strut2, base: [3.654701, -1.345299, 0.288675], top: [1.345299, -3.654701, 1.154701]}
    - {name: strut3, base: [-1.345299, 3.654701, 0.288675], top: [-3.654701, 1.345299, 1.154701]}
    - {name: strut4, base: [-0.662287, 3.837713, 0.288675], top: [2.492414, 2.992414, 1.154701]}
    - {name: strut5, base: [-2.492414, -2.992414, 0.288675], top: [0.662287, -3.837713, 1.154701]}
    - {name: strut6, base: [-2.992414, -2.492414, 0.288675], top: [-3.837713, 0.662287, 1.154701]}
pose: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}
task: {required: [rx, ry]}
scenarios:
  top4-stuck: [strut4-top]            # the paper's Fig. 2 case
  actuator4-stuck: [strut4-actuator]
  two-actuators-stuck: [strut1-actuator, strut4-actuator]
  actuator4-torque: [strut4-actuator:torque]
  strut4-lost: ["strut4:lost"]
