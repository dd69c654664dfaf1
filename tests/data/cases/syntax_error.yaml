dimension: 2
particles:
  spacing: [0.01
fluid:
  max_velocity: 2.0
