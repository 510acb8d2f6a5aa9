# A random 8-strut platform: scripts/random-platform 8 1
ocmb: 1
name: random 8-strut platform (seed 1)
units: {length: m, angle: deg}
hexapod:
  joints: {base: universal, top: spherical}
  stroke: [-0.05, 0.08]
  struts:
    - {name: s1, base: [0.3672, 0.4132, -0.0098], top: [0.2526, -0.1608, -0.002]}
    - {name: s2, base: [-0.2427, -0.3412, -0.0189], top: [0.2272, -0.2533, -0.0027]}
    - {name: s3, base: [0.0377, -0.4876, 0.0089], top: [-0.116, -0.241, 0.0178]}
    - {name: s4, base: [0.3298, -0.2352, 0.0017], top: [0.352, -0.0225, -0.0048]}
    - {name: s5, base: [0.0845, 0.3969, -0.0111], top: [0.27, 0.1127, -0.0002]}
    - {name: s6, base: [0.0471, 0.4413, -0.0016], top: [-0.1683, 0.2172, -0.0191]}
    - {name: s7, base: [0.2763, -0.4504, -0.0126], top: [-0.1895, -0.305, 0.0144]}
    - {name: s8, base: [0.3947, 0.3748, 0.0084], top: [-0.0214, 0.3517, -0.0031]}
pose: {position: [0, 0, 0.45], rpy: [0, 0, 0]}
