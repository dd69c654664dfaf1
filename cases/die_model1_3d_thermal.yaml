# The paper's first 3D die (cases/die_model1_3d.yaml) with heat transfer (issue 15): an
# A380-type aluminium melt poured at 680 degC into an H13-type hot-work steel die at 200 degC,
# the die's walls conducting. Property values (typical handbook figures, not one supplier's):
#   A380 melt: liquidus 595 degC, solidus 540 degC (NADCA Product Specification Standards for
#   Die Castings, alloy data); latent heat 389 kJ/kg, specific heat 1080 J/(kg K), conductivity
#   95 W/(m K), liquid density 2380 kg/m^3 (aluminium near its melting point; ASM Handbook
#   Vol. 15, Casting, thermophysical data).
#   H13 die: density 7800 kg/m^3, specific heat 460 J/(kg K), conductivity 28 W/(m K) (AISI H13
#   data sheets at 200-500 degC).
# Everything else, shot included, as the isothermal case, so the two fill patterns compare.
name: die_model1_3d_thermal
dimension: 3
particles:
  spacing: 0.0015
fluid:
  density: 2380
  viscosity: 1.3e-3
  max_velocity: 10.0
gravity: [0, 0, -9.81]
time:
  end: 0.08
  output_interval: 0.005
  output_times: [0.015, 0.03, 0.045, 0.06]
numerics:
  artificial_viscosity:
    alpha: 0.2
geometry:
  file: geometry/die_model1.stl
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
thermal:
  enabled: true
  melt:
    liquidus: 595
    solidus: 540
    latent_heat: 389e3
    specific_heat: 1080
    conductivity: 95
    pour_temperature: 680
  die:
    temperature: 200
    density: 7800
    specific_heat: 460
    conductivity: 28
output:
  picture_field: temperature
  view_direction: [0, 0, -1]
  view_up: [0, 1, 0]
