# The paper's first 3D die (He et al. 2011, Sec. 4.2, Fig. 7): a plate fed through a fan gate
# from a 10 x 10 mm runner, with an overflow; liquid aluminium shot at 9 m/s.
name: die_model1_3d
dimension: 3
particles:
  spacing: 0.0015            # 1.5 mm: about 9 500 fluid particles when full (see README)
fluid:
  density: 2380              # liquid aluminium
  viscosity: 1.3e-3
  max_velocity: 10.0
gravity: [0, 0, -9.81]
time:
  end: 0.08                  # an upper bound: the run stops when the die is full
  output_interval: 0.005
  output_times: [0.015, 0.03, 0.045, 0.06]   # the paper's Fig. 7
numerics:
  artificial_viscosity:
    alpha: 0.2
geometry:
  file: geometry/die_model1.stl   # mm; die_model1.step gives the same cavity
inlet:
  shape: rectangle
  centre: [-0.070, 0.030, 0.002]
  normal: [1, 0, 0]
  width_axis: [0, 1, 0]
  width: 0.010
  height: 0.010
  velocity: 9.0
analysis:
  fill:
    stop_fraction: 0.98
output:
  picture_field: speed
  view_direction: [0, 0, -1]  # from above, as the paper's Fig. 7
  view_up: [0, 1, 0]
