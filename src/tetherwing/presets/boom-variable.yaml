# Rigid boom with the quasi-static torque-maximising bridle law (thesis section 2.4).
name: boom-variable
system: rigid-boom
description: "Rigid boom, variable bridle angle: beta(theta, theta') maximises the kite torque on the deploy stroke and minimises it on the return"
source: "Ramesh (2014) Table 2.1 (masses, geometry, wind, stroke) and Table 2.2 (k_gen-var = 4700 N m s); section 2.4 and code A.2 (table look-up with interp2, 5 iterations)"
notes: "The thesis reports 7.6 W (section 2.4) and 7.7 W (abstract, chapter 5). Its tables (Figs. 2.9-2.11) span theta' 0-3 rad/s with torques of +-15 N m, which fits a 5 m arm, not the 100 m boom of Table 2.1; here the table is computed for this boom, over the theta' range the motion actually uses (|theta'| < 0.1 rad/s)."

wind:
  speed_m_s: 10.0
  density_kg_m3: 1.23
wing:
  mass_kg: 2.25
  span_m: 0.375
  chord_m: 0.13
  span_efficiency: 0.9
polar:
  table: naca0015_table_b1
  lift_column: cl
  drag_column: cd
boom:
  length_m: 100.0
  mass_kg: 15.0
  generator_constant_N_m_s: 4700.0   # k_gen-var, Table 2.2
bridle:
  law: torque-max
  table_theta_min_deg: -90.0
  table_theta_max_deg: 90.0
  table_theta_points: 181
  table_theta_dot_min_rad_s: -0.1
  table_theta_dot_max_rad_s: 0.1
  table_theta_dot_points: 201
schedule:
  kind: boom-cycle
  theta_end_deg: 50.0
  cycles: 4
