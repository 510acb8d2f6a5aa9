ocmb: 1
hexapod:
  strust: []
pose: {position: [0, 0, 1]}
