# 2D dam break (Martin & Moyce 1952, n^2 = 2): a water column of width a = 2.25 in and
# height 2a collapses along +x in a tank long enough that the front never reaches its end.
name: dam_break_2d
dimension: 2
particles:
  spacing: 0.00142875       # a / 40
fluid:
  max_velocity: 2.1         # 2 sqrt(g 2a), the front speed of the shallow-water limit
time:
  end: 0.2                  # T = t sqrt(2 g / a) reaches 3.7
  output_interval: 0.01
geometry:
  fluid_boxes:
    - min: [0, 0]
      max: [0.05715, 0.1143]
  wall_boxes:
    - min: [0, 0]
      max: [0.3429, 0.2286]   # 6a x 4a
      open: ["+y"]
validation:
  type: dam_break
  column_width: 0.05715
  column_height: 0.1143
  data: data/martin_moyce_n2_front.csv
  height_data: data/martin_moyce_n2_height.csv
