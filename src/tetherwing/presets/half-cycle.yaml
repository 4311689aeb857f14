# Half cycle of the tethered wing with a variable tether length (thesis chapter 3).
name: half-cycle
system: tethered-wing
description: "Half cycle: reel in until theta' = 1.5 rad/s, then reel out until theta' = 0"
source: "Ramesh (2014) Table 3.1 (m = 1 kg, l = 5 m, b = 1 m, c = 1/6 m, V_inf = 5 m/s, theta = -70 deg) and section 3.1.3 (reel in until theta' = 1.5 rad/s, reel out until theta' = 0). beta1, beta2 and the reel rates are not published: chosen by scripts/search_half_cycle.py (see notes)"
notes: "beta1 = 8 deg at -3 m/s and beta2 = 96 deg at 2 m/s come from scripts/search_half_cycle.py (2026-12-13): reel-in rates 1-3 m/s x beta1 0-180 deg, Pareto front in (energy used, time) with tension >= 0, then beta2 0-180 deg x reel-out 0.5-5 m/s maximising the exact half-cycle average power, refined on 1 deg / 0.25 m/s; it found 4.317 W. The thesis reports 5.29 W (section 3.1.3) for parameters it does not publish."

wind:
  speed_m_s: 5.0             # V_inf, Table 3.1
  density_kg_m3: 1.23
wing:
  mass_kg: 1.0               # m, Table 3.1
  span_m: 1.0                # b, Table 3.1
  chord_m: 0.16666666666666666   # c = 1/6 m, Table 3.1
  span_efficiency: 0.9       # e = 0.9, section 3.1.2
polar:
  table: naca0015_table_b1
  lift_column: cl
  drag_column: cd
tether:
  initial_length_m: 5.0      # l, Table 3.1
start:
  theta_deg: -70.0           # initial angle of tether, Table 3.1
  theta_dot_rad_s: 0.0
schedule:
  kind: half-cycle
  beta1_deg: 8.0              # search (notes)
  reel_speed1_m_s: -3.0       # search; 3 m/s is one of the rates of Figs. 3.2-3.4
  theta_dot_target_rad_s: 1.5   # section 3.1.3
  beta2_deg: 96.0             # search (notes)
  reel_speed2_m_s: 2.0        # search (notes)
  theta_dot_final_rad_s: 0.0    # section 3.1.3
