# Hydrostatic water column 0.05 m deep in an open tank 0.05 x 0.05 m.
name: hydrostatic_3d
dimension: 3
particles:
  spacing: 0.0025           # H / 20
fluid:
  max_velocity: 1.0         # sqrt(2 g H)
time:
  end: 0.3                  # the column starts hydrostatic; 15 periods of its acoustic mode
  output_interval: 0.015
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
