# Plane Poiseuille flow (Morris, Fox & Zhu 1997): plates 1 mm apart, periodic along x,
# driven from rest by a body force g_x = 1e-4 m/s^2; u_max = g L^2 / (8 nu) = 1.25e-5 m/s.
name: poiseuille_2d
dimension: 2
particles:
  spacing: 2.5e-5           # L / 40
fluid:
  viscosity: 1.0e-3         # nu = 1e-6 m^2/s
  max_velocity: 1.25e-5
gravity: [1.0e-4, 0]
time:
  end: 1.0                  # nu t / L^2 = 1: steady to 5e-5
  output_interval: 0.01
domain:
  periodic: [x]
  min: [0, 0]
  max: [2.5e-4, 1.0e-3]
geometry:
  fluid_boxes:
    - min: [0, 0]
      max: [2.5e-4, 1.0e-3]
  wall_boxes:
    - min: [0, 0]
      max: [2.5e-4, 1.0e-3]
validation:
  type: poiseuille
  gap: 1.0e-3
