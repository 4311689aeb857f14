# Constant-length-reel-out system (thesis section 4.2), at the completing local maximum nearest Table 4.2.
name: clrs-tuned
system: tethered-wing
description: "CLRS at the nearest local maximum that completes: Tables 4.1/4.2 with beta2 = 94 deg (not 96), beta4 = -94 deg"
source: "Ramesh (2014) Tables 4.1/4.2 (all parameters but beta2, beta4), retraction at -200 m/s (section 4.2.1), mirrored return stroke (section 4.2.2); beta2 = 94 deg from the neighbourhood search in notes"
notes: "Found by tetherwing.reproduce.chapter4.clrs_search (2026-12-13): the published parameters stall in the first reel-out phase; on a grid around them (beta1 60-78 deg step 3, beta2 84-108 step 2, theta_switch -46 to -22 step 4, reel-out 3-7 m/s step 0.5, 5733 points, 21 % complete) the completed local maximum nearest the published point, refined on a half-step grid, differs only in beta2: 94 deg instead of 96. tetherwing reproduce reruns the search and checks it against this file."

wind:
  speed_m_s: 10.0            # V_inf, Table 4.1
  density_kg_m3: 1.23
wing:
  mass_kg: 1.0               # m_k, Table 4.1
  span_m: 1.0                # b, Table 4.1
  chord_m: 0.16666666666666666   # c = 1/6 m, Table 4.1
  span_efficiency: 0.9
polar:
  table: naca0015_table_b1
  lift_column: cl
  drag_column: cd
tether:
  initial_length_m: 200.0    # L_o, Table 4.1
start:
  theta_deg: -55.0           # theta_start, Table 4.1
  theta_dot_rad_s: 0.0       # Table B.2
schedule:
  kind: set
  sets: 3
  cycles_per_set: 3
  theta_switch_deg: -34.0    # theta_switch, Tables 4.1/4.2
  theta_end_deg: 55.0        # theta_end, Table 4.1
  beta1_deg: 69.0            # Table 4.1
  beta2_deg: 94.0            # search (notes); Table 4.1 has 96
  beta3_deg: null            # Table 4.1: -69 deg = -beta1 (derived: it follows beta1)
  beta4_deg: null            # -94 deg = -beta2 (derived; Table 4.1 has -96)
  beta5_deg: 0.0             # Table 4.1
  reel_speed1_m_s: 0.0       # constant-length phase
  reel_speed2_m_s: 5.0       # Table 4.1
  reel_speed3_m_s: null      # 0 = reel_speed1 (derived)
  reel_speed4_m_s: null      # 5 m/s = reel_speed2 (derived)
  reel_speed5_m_s: -200.0    # section 4.2.1
