# A 3-RRR planar parallel mechanism (tests of the report's words at the edges):
# actuated base joints on a 1 m circle, 0.5 m links, platform radius 0.25 m,
# every coordinate rounded to 15 decimals as a user would type them.
ocmb: 1
name: 3-RRR planar (15 decimals)
units: {length: m, angle: rad}
payload: {origin: [0, 0, 0]}
chains:
  - name: leg1
    joints:
      - {name: base, type: revolute, axis: [0, 0, 1], point: [0.000000000000000, 1.000000000000000, 0], active: true}
      - {name: elbow, type: revolute, axis: [0, 0, 1], point: [-0.330718913883074, 0.625000000000000, 0]}
      - {name: top, type: revolute, axis: [0, 0, 1], point: [0.000000000000000, 0.250000000000000, 0]}
  - name: leg2
    joints:
      - {name: base, type: revolute, axis: [0, 0, 1], point: [-0.866025403784439, -0.500000000000000, 0], active: true}
      - {name: elbow, type: revolute, axis: [0, 0, 1], point: [-0.375906420423737, -0.598910980934740, 0]}
      - {name: top, type: revolute, axis: [0, 0, 1], point: [-0.216506350946110, -0.125000000000000, 0]}
  - name: leg3
    joints:
      - {name: base, type: revolute, axis: [0, 0, 1], point: [0.866025403784438, -0.500000000000000, 0], active: true}
      - {name: elbow, type: revolute, axis: [0, 0, 1], point: [0.706625334306811, -0.026089019065260, 0]}
      - {name: top, type: revolute, axis: [0, 0, 1], point: [0.216506350946110, -0.125000000000000, 0]}
task: {required: [rz, x, y]}
