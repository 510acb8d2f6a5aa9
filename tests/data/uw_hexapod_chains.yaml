# The UW hexapod of mechanisms/uw_hexapod.yaml written as general chains
# (generated once from its coordinates by a short Python script).
ocmb: 1
name: UW mutually orthogonal hexapod (representative dimensions)
units: {length: in, angle: deg}
payload:
  origin: [0, 0, 1.443376]
chains:
- name: strut1
  joints:
  - name: base
    type: spherical
    point: [3.837713, -0.662287, 0.288675]
  - name: actuator
    type: prismatic
    axis: [-0.211324707759, 0.788675092354, 0.577350384595]
    active: true
  - name: top
    type: spherical
    point: [2.992414, 2.492414, 2.598077]
- name: strut2
  joints:
  - name: base
    type: spherical
    point: [3.654701, -1.345299, 0.288675]
  - name: actuator
    type: prismatic
    axis: [-0.57735026919, -0.57735026919, 0.57735026919]
    active: true
  - name: top
    type: spherical
    point: [1.345299, -3.654701, 2.598077]
- name: strut3
  joints:
  - name: base
    type: spherical
    point: [-1.345299, 3.654701, 0.288675]
  - name: actuator
    type: prismatic
    axis: [-0.57735026919, -0.57735026919, 0.57735026919]
    active: true
  - name: top
    type: spherical
    point: [-3.654701, 1.345299, 2.598077]
- name: strut4
  joints:
  - name: base
    type: spherical
    point: [-0.662287, 3.837713, 0.288675]
  - name: actuator
    type: prismatic
    axis: [0.788675092354, -0.211324707759, 0.577350384595]
    active: true
  - name: top
    type: spherical
    point: [2.492414, 2.992414, 2.598077]
- name: strut5
  joints:
  - name: base
    type: spherical
    point: [-2.492414, -2.992414, 0.288675]
  - name: actuator
    type: prismatic
    axis: [0.788675092354, -0.211324707759, 0.577350384595]
    active: true
  - name: top
    type: spherical
    point: [0.662287, -3.837713, 2.598077]
- name: strut6
  joints:
  - name: base
    type: spherical
    point: [-2.992414, -2.492414, 0.288675]
  - name: actuator
    type: prismatic
    axis: [-0.211324707759, 0.788675092354, 0.577350384595]
    active: true
  - name: top
    type: spherical
    point: [-3.837713, 0.662287, 2.598077]
task:
  required: [rx, ry]
scenarios:
  top4-stuck: [strut4-top]
  actuator4-stuck: [strut4-actuator]
  two-actuators-stuck: [strut1-actuator, strut4-actuator]
  actuator4-torque: ['strut4-actuator:torque']
  strut4-lost: ['strut4:lost']
