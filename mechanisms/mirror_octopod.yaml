# An 8-strut platform carrying a telescope's 50 kg secondary mirror: the
# designer's sign-off question of the manual's docs/capacity.md.
#
# Geometry: four crossing strut pairs, base points on a 0.55 m circle, payload
# points on a 0.30 m circle, 0.45 m apart; universal joints at the base,
# spherical at the top. Dimensions are representative, not a real telescope's.
# Actuators: 2 kN (strut 3 is an older, weaker one: -1.5 kN to +2.5 kN), 10 mm/s.
# Load: the mirror's weight at its centre of mass 0.12 m above the payload
# origin, plus a survival box: ±1 g sideways and ±0.5 g vertically on the
# mirror (±500 N, ±250 N) with the torques they bring (±60 N·m about x and y)
# and ±20 N·m about z. Task: point about x and y at 0.02 rad/s (1.146 deg/s).
ocmb: 1
name: 8-strut secondary-mirror platform (50 kg mirror, 2 kN actuators)
units: {length: m, angle: deg, force: N}
hexapod:
  joints: {base: universal, top: spherical}
  stroke: 0.01
  struts:
    - {name: strut1, base: [0.5168, -0.1881, 0], top: [0.2649, 0.1408, 0]}
    - {name: strut2, base: [0.5168, 0.1881, 0], top: [0.2649, -0.1408, 0]}
    - {name: strut3, base: [0.1881, 0.5168, 0], top: [-0.1408, 0.2649, 0], limits: {force: [-1500, 2500]}}
    - {name: strut4, base: [-0.1881, 0.5168, 0], top: [0.1408, 0.2649, 0]}
    - {name: strut5, base: [-0.5168, 0.1881, 0], top: [-0.2649, -0.1408, 0]}
    - {name: strut6, base: [-0.5168, -0.1881, 0], top: [-0.2649, 0.1408, 0]}
    - {name: strut7, base: [-0.1881, -0.5168, 0], top: [0.1408, -0.2649, 0]}
    - {name: strut8, base: [0.1881, -0.5168, 0], top: [-0.1408, -0.2649, 0]}
pose: {position: [0, 0, 0.45], rpy: [0, 0, 0]}
limits: {force: 2000, velocity: 0.01}   # N and m/s, for every actuator unless a strut says otherwise
load:
  mass: 50                               # kg; gravity -9.80665 m/s² along z
  com: [0, 0, 0.12]                      # payload frame, m
  disturbance: [60, 60, 20, 500, 500, 250]   # ± [N·m, N·m, N·m, N, N, N] around the weight
task: {required: [rx, ry], rates: [1.146, 1.146]}   # ± deg/s
# Failure rates per hour: illustrative orders of magnitude, not data sheets. An
# electromechanical actuator jams (stuck) about once in five million hours and
# loses its drive (torque: motor, amplifier or cable; it then runs free) twice
# as often; a flexure joint seizes far more rarely; a strut breaks or comes
# loose (lost) about once in fifty million hours. Strut 3's older actuator
# loses its drive ten times as often as the others. Mission: 10 years.
reliability:
  mission_time: 87600                    # hours
  rates:
    passive: {stuck: 1.0e-9}
    actuator: {stuck: 2.0e-7, torque: 4.0e-7}
    chain: {lost: 2.0e-8}
  per:
    strut3-actuator: {torque: 4.0e-6}
scenarios:
  strut3-lost: ["strut3:lost"]
  strut3-torque: ["strut3-actuator:torque"]
  strut3-strut7-lost: ["strut3:lost", "strut7:lost"]
  strut3-strut4-lost: ["strut3:lost", "strut4:lost"]
  strut2-stuck: [strut2-actuator]
