ocmb: 1
name: first
name: second
payload: {origin: [0, 0, 1]}
chains: []
