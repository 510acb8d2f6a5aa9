# An 8-strut redundant Gough-Stewart platform: two struts more than needed, so
# one torque failure or one lost strut leaves it stable with all 6 DOF.
# Base points on a 0.5 m circle, payload points on a 0.3 m circle, paired.
ocmb: 1
name: 8-strut redundant platform
units: {length: m, angle: deg}
hexapod:
  joints: {base: universal, top: spherical}
  stroke: [-0.05, 0.08]
  struts:
    - {name: s1, base: [0.5, 0.0, 0], top: [0.259808, 0.15, 0]}
    - {name: s2, base: [0.353553, 0.353553, 0], top: [0.0, 0.3, 0]}
    - {name: s3, base: [0.0, 0.5, 0], top: [-0.15, 0.259808, 0]}
    - {name: s4, base: [-0.353553, 0.353553, 0], top: [-0.3, 0.0, 0]}
    - {name: s5, base: [-0.5, 0.0, 0], top: [-0.259808, -0.15, 0]}
    - {name: s6, base: [-0.353553, -0.353553, 0], top: [0.0, -0.3, 0]}
    - {name: s7, base: [0.0, -0.5, 0], top: [0.15, -0.259808, 0]}
    - {name: s8, base: [0.353553, -0.353553, 0], top: [0.3, 0.0, 0]}
pose: {position: [0, 0, 0.45], rpy: [0, 0, 0]}
scenarios:
  s3-torque: ["s3-actuator:torque"]
  s3-lost: ["s3:lost"]
  s3-s7-lost: ["s3:lost", "s7:lost"]
  three-lost: ["s1:lost", "s4:lost", "s6:lost"]
  s2-stuck-s5-torque: [s2-actuator, "s5-actuator:torque"]
