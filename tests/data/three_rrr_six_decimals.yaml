# A 3-RRR planar parallel mechanism (tests of the report's words at the edges):
# actuated base joints on a 1 m circle, 0.5 m links, platform radius 0.25 m,
# every coordinate rounded to 6 decimals as a user would type them.
ocmb: 1
name: 3-RRR planar (6 decimals)
units: {length: m, angle: rad}
payload: {origin: [0, 0, 0]}
chains:
  - name: leg1
    joints:
      - {name: base, type: revolute, axis: [0, 0, 1], point: [0.000000, 1.000000, 0], active: true}
      - {name: elbow, type: revolute, axis: [0, 0, 1], point: [-0.330719, 0.625000, 0]}
      - {name: top, type: revolute, axis: [0, 0, 1], point: [0.000000, 0.250000, 0]}
  - name: leg2
    joints:
      - {name: base, type: revolute, axis: [0, 0, 1], point: [-0.866025, -0.500000, 0], active: true}
      - {name: elbow, type: revolute, axis: [0, 0, 1], point: [-0.375906, -0.598911, 0]}
      - {name: top, type: revolute, axis: [0, 0, 1], point: [-0.216506, -0.125000, 0]}
  - name: leg3
    joints:
      - {name: base, type: revolute, axis: [0, 0, 1], point: [0.866025, -0.500000, 0], active: true}
      - {name: elbow, type: revolute, axis: [0, 0, 1], point: [0.706625, -0.026089, 0]}
      - {name: top, type: revolute, axis: [0, 0, 1], point: [0.216506, -0.125000, 0]}
task: {required: [rz, x, y]}
