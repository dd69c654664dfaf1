# The paper's 2D validation (He et al. 2011, Sec. 4.1, Table 1): water, as the analogue of
# the melt, shot at 8.7 m/s through a 12 mm gate into an S-shaped channel 2 mm thick.
# The drawing was reconstructed from the paper's text (its figure is lost): walls on layer
# WALL, the gate on layer INLET at x = -20 mm, gravity along -y.
name: s_channel_2d
dimension: 2
particles:
  spacing: 0.0008            # 1.25 particles per mm
fluid:
  density: 1000
  viscosity: 1.0e-3          # water at room temperature
  max_velocity: 10.0         # the 8.7 m/s jet plus its spread at impact
time:
  end: 0.25                  # an upper bound: the run stops when the cavity is full
  output_interval: 0.005
  output_times: [0.00715, 0.02503, 0.03934, 0.05364]   # the paper's Table 1
numerics:
  artificial_viscosity:
    alpha: 0.2               # 0.1 lets the shear layer behind the gate step ring at +-400 kPa
geometry:
  file: geometry/s_channel_2d.dxf   # mm
  thickness: 0.002
inlet:
  shape: geometry
  velocity: 8.7
analysis:
  fill:
    stop_fraction: 0.98
output:
  picture_field: pressure
