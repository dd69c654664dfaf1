# Fluidity test (issue 15): an A380-type melt at 640 degC driven at 0.5 m/s into a strip 2 mm
# thick between the faces of a steel die held at 200 degC behind h_c = 10 kW/(m^2 K) (Biot
# number h_c d / (2 k) = 0.1: interface-controlled). Free-slip faces give the plug flow of
# Flemings' model, so the metal at the front is the first poured; it reaches the rigidity
# fraction after t_f and L_f = V t_f (tests/validation/test_heat_transfer.cpp). With no-slip
# faces the metal stagnating at the walls freezes first and the channel chokes behind the tip.
name: fluidity_2d
dimension: 2
particles:
  spacing: 0.0005           # 4 particles across the strip
fluid:
  density: 2380             # liquid aluminium
  viscosity: 1.3e-3
  max_velocity: 0.5
  sound_speed: 20           # stiff enough for the mushy zone's viscosity at 0.5 m/s
gravity: [0, 0]
time:
  end: 0.25
  output_interval: 0.01
walls:
  slip: free-slip
geometry:
  wall_planes:              # wall rows half a spacing outside the strip's faces
    - {axis: y, position: -0.00025, fluid_side: 1, min: [-0.004, 0], max: [0.16, 0]}
    - {axis: y, position: 0.00225, fluid_side: -1, min: [-0.004, 0], max: [0.16, 0]}
inlet:
  shape: segment
  centre: [0, 0.001]
  normal: [1, 0]
  width: 0.002
  velocity: 0.5
thermal:
  enabled: true
  melt:
    pour_temperature: 640
  die:
    temperature: 200
    heat_transfer_coefficient: 1.0e4
output:
  picture_field: temperature
