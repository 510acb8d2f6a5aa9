# The tutorial's first file (docs/tutorial.md): the paper's UW hexapod, written
# as a user writes a platform of their own (dimensions as mechanisms/uw_hexapod.yaml).
ocmb: 1
name: my first hexapod
units: {length: in, angle: deg}
hexapod:
  stroke: 0.025                        # ± about each strut's length at home
  struts:                              # base: base frame; top: payload frame
    - {name: strut1, base: [3.837713, -0.662287, 0.288675], top: [2.992414, 2.492414, 1.154701]}
    - {name: strut2, base: [3.654701, -1.345299, 0.288675], top: [1.345299, -3.654701, 1.154701]}
    - {name: strut3, base: [-1.345299, 3.654701, 0.288675], top: [-3.654701, 1.345299, 1.154701]}
    - {name: strut4, base: [-0.662287, 3.837713, 0.288675], top: [2.492414, 2.992414, 1.154701]}
    - {name: strut5, base: [-2.492414, -2.992414, 0.288675], top: [0.662287, -3.837713, 1.154701]}
    - {name: strut6, base: [-2.992414, -2.492414, 0.288675], top: [-3.837713, 0.662287, 1.154701]}
pose: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}   # the payload frame in the base frame
task: {required: [rx, ry]}             # the mission points about x and y
