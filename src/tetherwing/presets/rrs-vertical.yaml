# Reel-in-reel-out system (thesis section 4.3) in a vertical plane: gravity, the ground, the IEC wind profile.
name: rrs-vertical
system: tethered-wing
description: "RRS in a vertical plane: theta the elevation from the downwind ground, gravity along -z, the IEC normal wind profile; strokes between a low and a high elevation, 3 cycles then retraction, 3 sets"
source: "The thesis's system: Ramesh (2014) Table 4.3 (wing, tether 200 m, wind, retraction -200 m/s); the vertical plane and g = 9.81 m/s2; the wind profile: IEC 61400-1 (2019) 6.3, the normal wind profile V(z) = V_hub (z / z_hub)^0.2, with V = 10 m/s (Table 4.3) at z_hub = 100 m, about the wing's mean height; the schedule: scripts/search_vertical.py (see notes)"
notes: "The thesis's strokes (-55 to 55 deg about the downwind direction) would run through the ground in a vertical plane: here the wing strokes down from a high elevation and back up from a low one, the top and bottom, switch angles, bridle angles and reel speeds chosen by scripts/search_vertical.py (a seeded random search and a local refinement maximising the exact average power of one set, with the wing at least 30 m above the ground throughout). The optimum lies on some of the search's bounds: the bottom at 9 deg (31 m above the ground at 200 m), the last switch 5 deg above it, phase 3 reeling in at -12 m/s. Gravity makes the up-stroke climb against the wing's weight, and the profile gives the wing less wind low down than high up."

environment:
  plane: vertical            # theta: elevation from the downwind ground; gravity along -z
  gravity_m_s2: 9.81
wind:
  speed_m_s: 10.0            # V_inf, Table 4.3, here at the reference height
  density_kg_m3: 1.23
  shear: power               # IEC 61400-1 normal wind profile
  shear_exponent: 0.2        # IEC 61400-1 (2019) 6.3
  reference_height_m: 100.0  # about the wing's mean height (z = 200 m x sin theta)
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
  theta_deg: 79.1            # the stroke's top (search)
  theta_dot_rad_s: 0.0       # Table B.6
schedule:
  kind: set
  sets: 3
  cycles_per_set: 3
  theta_switch_deg: 73.7     # search
  theta_end_deg: 9.0         # the stroke's bottom (search; z = 31 m at 200 m)
  theta_switch2_deg: 14.0    # search
  theta_end2_deg: 79.1       # back to the top
  beta1_deg: -54.6           # search
  beta2_deg: -100.2          # search
  beta3_deg: 61.0            # search
  beta4_deg: 93.2            # search
  beta5_deg: 0.0             # A.4.1 line 36
  reel_speed1_m_s: -3.2      # search
  reel_speed2_m_s: 9.0       # search
  reel_speed3_m_s: -12.0     # search
  reel_speed4_m_s: 3.2       # search
  reel_speed5_m_s: -200.0    # L_r, Table 4.3
