# A general 6-6 Gough-Stewart platform (U-P-S: universal joints on the base,
# spherical on the payload), base and payload points in pairs on two circles,
# analysed at a tilted and turned pose away from home.
ocmb: 1
name: general 6-6 Gough-Stewart platform
units: {length: mm, angle: deg}
hexapod:
  joints: {base: universal, top: spherical}
  stroke: [-60, 60]
  home: {position: [0, 0, 400], rpy: [0, 0, 0]}
  struts:
    - {name: leg1, base: [296.4, 47.0, 0], top: [158.1, 128.5, 0]}
    - {name: leg2, base: [-107.5, 280.2, 0], top: [32.2, 201.2, 0]}
    - {name: leg3, base: [-188.9, 233.2, 0], top: [-190.3, 72.7, 0]}
    - {name: leg4, base: [-188.9, -233.2, 0], top: [-190.3, -72.7, 0]}
    - {name: leg5, base: [-107.5, -280.2, 0], top: [32.2, -201.2, 0]}
    - {name: leg6, base: [296.4, -47.0, 0], top: [158.1, -128.5, 0]}
pose: {position: [12, -8, 415], rpy: [3, -2, 10]}
task: {required: [rx, ry, rz, x, y, z]}
scenarios:
  leg2-top-stuck: [leg2-top]
  leg5-actuator-stuck: [leg5-actuator]
  leg3-lost: ["leg3:lost"]
