ocmb: 1
payload: {origin: [0, 0, 1]}
chains:
  - name: arm
    joints:
      - {name: hip, type: spherical, point: [0, 0, 0], active: true}
