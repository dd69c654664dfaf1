# Every key set to a value other than its default (3D), for the reader tests.
name: full
dimension: 3
particles:
  spacing: 0.005
  smoothing_ratio: 1.5
fluid:
  density: 998.2
  viscosity: 0.0015
  max_velocity: 3.5
  sound_speed: 50
  gamma: 7.5
gravity: [0.5, -1, -9.8]
time:
  start: 0.1
  end: 2.5
  output_interval: 0.05
  output_times: [0.2, 1.25]
numerics:
  viscous_form: morris
  artificial_viscosity:
    enabled: false
    alpha: 0.08
    beta: 0.5
  xsph:
    epsilon: 0.5
  mls:
    enabled: false
    interval: 15
  time_step:
    cfl_factor: 0.3
    force_factor: 0.2
    viscous_factor: 0.1
    max: 0.001
walls:
  slip: free-slip
  lj_strength: 2.5
  lj_speed: gate
  lj_r0_ratio: 0.9
  lj_n1: 6
  lj_n2: 3
  layers: 3
domain:
  periodic: [x, z]
  min: [-0.1, 0, -0.2]
  max: [1.1, 0.8, 0.2]
geometry:
  fluid_boxes:
    - min: [0, 0, -0.2]
      max: [0.3, 0.6, 0.2]
      velocity: [0.1, 0, -0.05]
    - min: [0.5, 0, -0.2]
      max: [0.6, 0.1, 0.2]
  wall_boxes:
    - min: [-0.1, 0, -0.2]
      max: [1.1, 0.8, 0.2]
      open: ["+y", "-x", "+x", "-z", "+z"]
  wall_planes:
    - axis: z
      position: 0.05
      fluid_side: -1
      min: [0.7, 0, 0]
      max: [0.9, 0.1, 0]
output:
  vtu: false
run:
  threads: 4
thermal:
  enabled: true
  melt:
    liquidus: 615
    solidus: 577
    latent_heat: 4.2e5
    specific_heat: 1100
    conductivity: 80
    pour_temperature: 700
  die:
    temperature: 250
    density: 7700
    specific_heat: 470
    conductivity: 25
validation:
  type: dam_break
  column_width: 0.3
  column_height: 0.6
  gap: 0.01
  data: dam_front.csv
