# Hydrostatic water column 0.05 m deep in an open tank 0.05 x 0.05 m.
name: hydrostatic_3d
dimension: 3
particles:
  spacing: 0.005            # H / 10
fluid:
  max_velocity: 1.0         # sqrt(2 g H)
time:
  end: 0.6
  output_interval: 0.03
numerics:
  artificial_viscosity:
    alpha: 0.3              # damps the acoustic ringing of the start
  mls:
    enabled: false          # MLS every 30 steps makes this tank's pressure creep up (see README)
geometry:
  fluid_boxes:
    - min: [0, 0, 0]
      max: [0.05, 0.05, 0.05]
  wall_boxes:
    - min: [0, 0, 0]
      max: [0.05, 0.05, 0.075]
      open: ["+z"]
validation:
  type: hydrostatic
  column_height: 0.05
