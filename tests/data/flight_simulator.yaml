ocmb: 1
name: 6-6 flight simulator (2 t cabin, 10 kN actuators)
units: {length: m, angle: deg, force: N}
hexapod:
  joints: {base: universal, top: spherical}
  stroke: 0.35
  struts:
    - {name: leg1, base: [1.181769, 0.208378, 0], top: [0.514230, 0.612836, 0]}
    - {name: leg2, base: [-0.410424, 1.127631, 0], top: [0.273616, 0.751754, 0]}
    - {name: leg3, base: [-0.771345, 0.919253, 0], top: [-0.787846, 0.138919, 0]}
    - {name: leg4, base: [-0.771345, -0.919253, 0], top: [-0.787846, -0.138919, 0]}
    - {name: leg5, base: [-0.410424, -1.127631, 0], top: [0.273616, -0.751754, 0]}
    - {name: leg6, base: [1.181769, -0.208378, 0], top: [0.514230, -0.612836, 0]}
pose: {position: [0, 0, 1.5], rpy: [0, 0, 0]}
limits: {force: 10000, velocity: 0.5}
load:
  mass: 2000
  com: [0, 0, 0.5]
task: {required: [rx, ry, rz, x, y, z], rates: [10, 10, 10, 0.2, 0.2, 0.2]}
