# Rigid boom with a fixed bridle angle (thesis chapter 2, section 2.3.1).
name: boom-fixed
system: rigid-boom
description: "Rigid boom, fixed bridle angle: beta = 52 deg on the deploy stroke, -52 deg on the return"
source: "Ramesh (2014) Table 2.1 (masses, geometry, wind, theta_start = -50 deg, theta_end = 50 deg) and Table 2.2 (beta_fixed = 52 deg, k_gen-fixed = 4800 N m s); code A.1.1 (5 iterations = 4 complete 0 -> 0 cycles, RelTol 1e-5)"
notes: "The thesis reports 5.8 W for this case (section 2.3.1) with the trapezoidal rule on ode45's output; compare --metric thesis with the default exact energy."

wind:
  speed_m_s: 10.0            # V_inf, Table 2.1
  density_kg_m3: 1.23        # A.1.2 line 8
wing:
  mass_kg: 2.25              # m, Table 2.1
  span_m: 0.375              # b, Table 2.1
  chord_m: 0.13              # c, Table 2.1
  span_efficiency: 0.9       # e, section 2.2
polar:
  table: naca0015_table_b1   # Table B.1
  lift_column: cl
  drag_column: cd
boom:
  length_m: 100.0            # l_b, Table 2.1
  mass_kg: 15.0              # m_b, Table 2.1
  generator_constant_N_m_s: 4800.0   # k_gen-fixed, Table 2.2
bridle:
  law: fixed
  beta_deg: 52.0             # beta_fixed, Table 2.2
schedule:
  kind: boom-cycle
  theta_end_deg: 50.0        # theta_end, Table 2.1 (theta_start = -theta_end)
  cycles: 4
