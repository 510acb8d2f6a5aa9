# An unclosed flow sequence.
ocmb: 1
pose: {position: [0, 0, 1}

