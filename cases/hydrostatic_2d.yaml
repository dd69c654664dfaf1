# Hydrostatic water column 0.1 m deep at rest in an open tank 0.1 m wide:
# the bottom pressure must settle at rho0 g H.
name: hydrostatic_2d
dimension: 2
particles:
  spacing: 0.0025           # H / 40
fluid:
  max_velocity: 1.4         # sqrt(2 g H)
time:
  end: 1.0
  output_interval: 0.05
geometry:
  fluid_boxes:
    - min: [0, 0]
      max: [0.1, 0.1]
  wall_boxes:
    - min: [0, 0]
      max: [0.1, 0.15]
      open: ["+y"]
validation:
  type: hydrostatic
  column_height: 0.1
