# Reel-in-reel-out system (thesis section 4.3).
name: rrs
system: tethered-wing
description: "RRS: reel in to theta_switch, reel out to theta_end, mirrored return stroke; 3 cycles then retraction, 3 sets"
source: "Ramesh (2014) Table 4.3 (system, stroke, retraction -200 m/s) and Table 4.4 (beta1 = 65 deg, beta2 = 96 deg, beta3 = -65 deg, beta4 = -96 deg, reel-in -12 m/s, theta_switch = -45 deg, reel-out 5 m/s); code A.4.1 (beta5 = 0, same rates on the return stroke)"
notes: "The thesis reports 1.05 kW. Its trapezoidal rule on ode45's output samples the brief negative-tension spike at the start of the retraction as if it lasted a whole output interval; compare --metric thesis with the default exact energy."

wind:
  speed_m_s: 10.0            # V_inf, Table 4.3
  density_kg_m3: 1.23
wing:
  mass_kg: 1.0               # m_k, Table 4.3
  span_m: 1.0                # b, Table 4.3
  chord_m: 0.16666666666666666   # c = 1/6 m, Table 4.3
  span_efficiency: 0.9
polar:
  table: naca0015_table_b1
  lift_column: cl
  drag_column: cd
tether:
  initial_length_m: 200.0    # L, Table 4.3
start:
  theta_deg: -55.0           # theta_start, Table 4.3
  theta_dot_rad_s: 0.0       # Table B.6
schedule:
  kind: set
  sets: 3
  cycles_per_set: 3
  theta_switch_deg: -45.0    # theta_switch, Table 4.4
  theta_end_deg: 55.0        # theta_end, Table 4.3
  beta1_deg: 65.0            # Table 4.4
  beta2_deg: 96.0            # Table 4.4
  beta3_deg: null            # Table 4.4: -65 deg = -beta1 (derived: it follows beta1)
  beta4_deg: null            # Table 4.4: -96 deg = -beta2 (derived: it follows beta2)
  beta5_deg: 0.0             # A.4.1 line 36
  reel_speed1_m_s: -12.0     # Table 4.4
  reel_speed2_m_s: 5.0       # Table 4.4
  reel_speed3_m_s: null      # A.4.1 line 40: -12 m/s = reel_speed1 (derived)
  reel_speed4_m_s: null      # A.4.1 line 41: 5 m/s = reel_speed2 (derived)
  reel_speed5_m_s: -200.0    # L_r, Table 4.3
