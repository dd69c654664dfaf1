# 3D dam break: the Martin & Moyce column (width a, height 2a) across a tank a wide.
name: dam_break_3d
dimension: 3
particles:
  spacing: 0.0028575        # a / 20
fluid:
  max_velocity: 2.1
time:
  end: 0.2
  output_interval: 0.01
geometry:
  fluid_boxes:
    - min: [0, 0, 0]
      max: [0.05715, 0.05715, 0.1143]
  wall_boxes:
    - min: [0, 0, 0]
      max: [0.3429, 0.05715, 0.2286]
      open: ["+z"]
validation:
  type: dam_break
  column_width: 0.05715
  column_height: 0.1143
  data: data/martin_moyce_n2_front.csv
  height_data: data/martin_moyce_n2_height.csv
