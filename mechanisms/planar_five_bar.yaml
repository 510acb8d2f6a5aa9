# A planar five-bar linkage, analysed as a spatial mechanism. The payload is the
# left distal link; the right chain meets it at the payload origin. Both actuated
# joints sit on the ground. Being planar, its out-of-plane constraints are
# dependent (paper §2.1 case 1): the out-of-plane internal force cannot be
# resolved, which the report shows as dependent constraints.
ocmb: 1
name: planar five-bar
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
task: {required: [x, y]}
scenarios:
  c-stuck: [right-c]
  a-torque: ["left-a:torque"]
  elbow-stuck: [right-d]
