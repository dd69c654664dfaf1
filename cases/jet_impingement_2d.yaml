# A plane water jet 10 mm wide at the S-channel's gate velocity, 8.7 m/s, on a flat plate
# four widths downstream, without gravity: at the stagnation point the pressure is
# rho0 U^2 / 2 = 37.8 kPa once the jet is steady. The melt leaves through outlets at the
# plate's ends. A test of the impact pressure the schemes give (issue: accuracy at casting
# speeds).
name: jet_impingement_2d
dimension: 2
particles:
  spacing: 0.0005           # W / 20
fluid:
  max_velocity: 10.0
gravity: [0, 0]
time:
  end: 0.03                 # the jet reaches the plate at 4.6 ms; steady from about 12 ms
  output_interval: 0.002
geometry:
  wall_planes:
    - {axis: y, position: 0.04, fluid_side: -1, min: [-0.05, 0], max: [0.05, 0]}
  outlets:
    - {min: [-0.1, -0.01], max: [-0.04, 0.05]}
    - {min: [0.04, -0.01], max: [0.1, 0.05]}
inlet:
  shape: segment
  centre: [0, 0]
  normal: [0, 1]
  width: 0.01
  velocity: 8.7
output:
  vtu: false
  probes:
    - {name: stagnation, at: [0, 0.0395]}    # a spacing below the plate's surface
validation:
  type: stagnation
  steady_from: 0.015
