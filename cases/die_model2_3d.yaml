# The paper's second 3D die (He et al. 2011, Sec. 4.2, Fig. 8): a cup fed from a vertical
# sprue through a runner and two gates; liquid aluminium shot at 9 m/s up the sprue.
name: die_model2_3d
dimension: 3
particles:
  spacing: 0.0015
fluid:
  density: 2380
  viscosity: 1.3e-3
  max_velocity: 30.0         # the two gates are narrower than the sprue: the melt leaves them at
                             # 20-30 m/s. With 10 (c0 = 100 m/s) the density deviation grew to
                             # 20 % by 20 ms and the run guard stopped the run at 28.7 ms (72 % full)
gravity: [0, 0, -9.81]
time:
  end: 0.08
  output_interval: 0.005
  output_times: [0.008, 0.017, 0.030, 0.061]  # the paper's Fig. 8
numerics:
  artificial_viscosity:
    alpha: 0.2
  time_step:
    cfl_factor: 0.3          # with 0.4 the collapse of the last pockets at 96 % full (36.6 ms, by
                             # the right-hand gate's mouth) took the density past the run guard's
                             # 50 %; with 0.3 the worst step is 22 % and the run fills to 98.4 %
geometry:
  file: geometry/die_model2.stl   # mm; die_model2.step gives the same cavity within 0.5 %
inlet:
  shape: circle
  centre: [0.040, 0.025, -0.060]
  normal: [0, 0, 1]
  radius: 0.006
  velocity: 9.0
analysis:
  fill:
    stop_fraction: 0.98
output:
  picture_field: speed
  view_direction: [-0.5, 0.7, -0.5]   # an oblique view from above
  view_up: [0, 0, 1]
