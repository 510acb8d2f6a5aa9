# A three-finger grasp: each finger is an abduction joint and two flexion joints
# (all active), touching the object at one point. A frictional point contact
# transmits force but no moment, so it is modelled as a spherical joint. The
# three contacts give 9 contact-force components for 6 of payload wrench: 3
# redundant internal force directions (the squeeze between the fingertips).
ocmb: 1
name: three-finger point-contact grasp
units: {length: mm, angle: deg}
payload: {origin: [0, 0, 100]}
chains:
  - name: finger1
    joints:
      - {name: abduct, type: revolute, axis: [0, 0, 1], point: [80, 0, 0], active: true}
      - {name: flex1, type: revolute, axis: [0, 1, 0], point: [80, 0, 50], active: true}
      - {name: flex2, type: revolute, axis: [0, 1, 0], point: [55, 0, 95], active: true}
      - {name: contact, type: spherical, point: [30, 0, 100]}
  - name: finger2
    joints:
      - {name: abduct, type: revolute, axis: [0, 0, 1], point: [-40, 69.282032, 0], active: true}
      - {name: flex1, type: revolute, axis: [-0.866025404, -0.5, 0], point: [-40, 69.282032, 50], active: true}
      - {name: flex2, type: revolute, axis: [-0.866025404, -0.5, 0], point: [-27.5, 47.631397, 95], active: true}
      - {name: contact, type: spherical, point: [-15, 25.980762, 100]}
  - name: finger3
    joints:
      - {name: abduct, type: revolute, axis: [0, 0, 1], point: [-40, -69.282032, 0], active: true}
      - {name: flex1, type: revolute, axis: [0.866025404, -0.5, 0], point: [-40, -69.282032, 50], active: true}
      - {name: flex2, type: revolute, axis: [0.866025404, -0.5, 0], point: [-27.5, -47.631397, 95], active: true}
      - {name: contact, type: spherical, point: [-15, -25.980762, 105]}
task: {required: [rx, ry, rz, x, y, z]}
scenarios:
  finger2-flex1-stuck: [finger2-flex1]
  finger3-abduct-torque: ["finger3-abduct:torque"]
  finger1-lost: ["finger1:lost"]
