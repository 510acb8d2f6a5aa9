ocmb: 1
payload: {origin: [0, 0, 1]}
chains:
  - name: arm
    joints:
      - {name: a, type: revolute, axis: [0, 0, 2], point: [0, 0, 0], active: true}
