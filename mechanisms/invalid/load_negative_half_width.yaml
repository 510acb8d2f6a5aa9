ocmb: 1
units: {length: m, angle: rad}
payload: {origin: [0.5, 0.8, 0]}
chains:
  - name: left
    joints:
      - {name: a, type: revolute, axis: [0, 0, 1], point: [0, 0, 0], active: true}
      - {name: b, type: revolute, axis: [0, 0, 1], point: [0.1, 0.6, 0]}
  - name: right
    joints:
      - {name: c, type: revolute, axis: [0, 0, 1], point: [0.9, 0, 0], active: true}
      - {name: d, type: revolute, axis: [0, 0, 1], point: [1.0, 0.55, 0]}
      - {name: e, type: revolute, axis: [0, 0, 1], point: [0.5, 0.8, 0]}
limits: {force: 20}
load: {mass: 2, disturbance: [0, 0, 1, 5, -5, 0]}
