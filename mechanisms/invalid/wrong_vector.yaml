ocmb: 1
payload: {origin: [0, 1]}
chains:
  - name: arm
    joints:
      - {name: a, type: prismatic, axis: [0, 0, 1], active: true}
