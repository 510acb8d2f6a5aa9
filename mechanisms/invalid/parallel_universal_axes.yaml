ocmb: 1
payload: {origin: [0, 0, 1]}
chains:
  - name: arm
    joints:
      - {name: u, type: universal, point: [0, 0, 0], axes: [[1, 0, 0], [-1, 0, 0]]}
