# Constant-length-reel-out system (thesis section 4.2).
name: clrs
system: tethered-wing
description: "CLRS: constant-length phase to theta_switch, reel-out to theta_end, mirrored return stroke; 3 cycles then retraction, 3 sets"
source: "Ramesh (2014) Table 4.1 (all parameters) and Table 4.2 (local maximum: beta1 = 69 deg, beta2 = 96 deg, theta_switch = -34 deg, reel-out 5 m/s); retraction at -200 m/s from section 4.2.1; return stroke mirrored as in section 4.2.2"
notes: "The thesis reports 530 W. With these published parameters the first reel-out phase stalls in this model (see tetherwing run clrs); the report (tetherwing reproduce) searches the neighbourhood."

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
  beta2_deg: 96.0            # Table 4.1
  beta3_deg: null            # Table 4.1: -69 deg = -beta1 (derived: it follows beta1)
  beta4_deg: null            # Table 4.1: -96 deg = -beta2 (derived: it follows beta2)
  beta5_deg: 0.0             # Table 4.1
  reel_speed1_m_s: 0.0       # constant-length phase
  reel_speed2_m_s: 5.0       # Table 4.1
  reel_speed3_m_s: null      # 0 = reel_speed1 (derived)
  reel_speed4_m_s: null      # 5 m/s = reel_speed2 (derived)
  reel_speed5_m_s: -200.0    # section 4.2.1
