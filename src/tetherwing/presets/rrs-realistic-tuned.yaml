# tetherwing scenario: rrs-realistic-tuned
# Every key with its unit and meaning; null means derived, as its comment says.
# SI units inside; degrees only in keys ending _deg.
name: "rrs-realistic-tuned"
system: "tethered-wing"
description: "rrs-realistic with its tether length and control re-optimised for electrical power (the system re-sized at each length)"
source: "scripts/size_realistic.py --tune (--budget 1500 --seed 0 --lengths 45,70,100,150,200,300): differential evolution and a Nelder-Mead polish over schedule.beta1_deg, schedule.beta2_deg, schedule.theta_switch_deg, schedule.reel_speed1_m_s, schedule.beta5_deg, schedule.reel_speed5_m_s, winch.generator_constant_N_m_s at each design length, 3 sets, constraints tension_max_N<=119.377, length_min_m>=75, length_max_m<=300; the thesis's numbers: Ramesh (2014) Table 4.3 (system, stroke, retraction -200 m/s) and Table 4.4 (beta1 = 65 deg, beta2 = 96 deg, beta3 = -65 deg, beta4 = -96 deg, reel-in -12 m/s, theta_switch = -45 deg, reel-out 5 m/s); code A.4.1 (beta5 = 0, same rates on the return stroke)"
notes: "Optimum 80.1348 W of electrical average power over its 3 sets (1845 evaluations) at the design length 150 m, the best of 45,70,100,150,200,300 m. The return stroke mirrors the deploy stroke. Sized at 150 m by tetherwing.models.sizing: operating tension 79.58 N (Loyd's crosswind optimum with the tether's drag, (2/9) rho S V^2 C_L^3 / C_D,eff^2), rated force 119.4 N (safety factor 1.5), tether 0.691 mm (the working stress of TU Delft 20 kW (Fechner et al. 2015; WinchModels.jl): 4000 N on 4 mm, 318.3 MPa), rated speed 12 m/s; scaled from TU Delft 20 kW (Fechner et al. 2015; WinchModels.jl): Coulomb friction 0.0305 F_r, viscous friction 0.0612 F_r / v_r, power 0.625 F_r v_r, drum inertia at the tether 0.6013 s x F_r / v_r, drum radius 40.38 d, torque limit F_r r_d. Assumed: speed loop 0.25 s, acceleration limit F_r / (2 M), efficiencies 0.9, actuator 0.1 s and 90 deg/s. Tether drag coefficient 0.958 and braided-Dyneema density 724 kg/m3 from KiteModels.jl. Loyd's limit with the tether's drag at this length: 265.3 W."

wind:
  speed_m_s: 10.0              # [m s⁻¹] Free-stream speed V_inf: the steady wind, the hub speed of an IEC event, the mean of a turbulent wind; reeling factors scale with it.
  density_kg_m3: 1.23          # [kg m⁻³] Fluid density rho: 1.23 for air (Appendix A), about 1000 for water.
  model: "steady"              # How the wind varies in time, uniform in the plane of motion: steady (the thesis); steps or ramps through times_s, speeds_m_s, directions_deg (held, or linear between); eog, edc (the IEC 61400-1 extreme operating gust and extreme direction change at speed_m_s); turbulence (a seeded IEC series at speed_m_s); file (a CSV time series t_s, speed_m_s, direction_deg, linear between rows). docs/wind.md.
  times_s: null                # [s] Times of the table (steps, ramps), increasing. null = required for steps and ramps.
  speeds_m_s: null             # [m s⁻¹] Wind speed at each time (steps: from that time on). null = required for steps and ramps.
  directions_deg: null         # [deg] Direction of the wind at each time, from the x axis of the plane towards y. null = 0 at every time (steps, ramps).
  file: ""                     # CSV wind file (model file), relative to the scenario file: columns t_s, speed_m_s and optionally direction_deg.
  event_start_s: 5.0           # [s] Start of the IEC event (eog, edc).
  iec_class: "I"               # IEC wind class (reference speed 50, 42.5, 37.5 m/s): sets the EOG's V_e1.
  turbulence_category: "A"     # IEC turbulence category (I_ref 0.18, 0.16, 0.14, 0.12): sets the NTM sigma_1 of the events and the default turbulence intensity.
  height_m: 100.0              # [m] Height for the IEC turbulence scale parameter Lambda_1 = 0.7 min(z, 60 m).
  diameter_m: 0.0              # [m] Rotor diameter D of the IEC size term 1 + 0.1 D / Lambda_1; a tethered wing has no rotor: 0 gives the single-point event.
  gust_m_s: null               # [m s⁻¹] EOG amplitude V_gust. null = IEC: min(1.35 (V_e1 - V), 3.3 sigma_1 / (1 + 0.1 D / Lambda_1)).
  direction_change_deg: null   # [deg] EDC amplitude theta_e (sign: the sense of the change). null = IEC: 4 arctan(sigma_1 / (V (1 + 0.1 D / Lambda_1))).
  turbulence_intensity: null   # sigma_u / V of the turbulent wind. null = IEC normal turbulence model: I_ref (0.75 V + 5.6 m/s) / V.
  spectrum: "kaimal"           # Turbulence spectrum (IEC Annex B).
  length_scale_m: null         # [m] Longitudinal length scale of the spectrum. null = IEC: 8.1 Lambda_1 (Kaimal), 3.5 Lambda_1 (von Karman).
  lateral: false               # Add the in-plane lateral component v (it turns the wind's direction).
  seed: 0                      # Seed of the turbulence's random phases (numpy PCG64).
  duration_s: 600.0            # [s] Length of the turbulence series (periodic: its last sample is its first, and the wind stays there after it).
  dt_s: 0.1                    # [s] Interval of the turbulence series, linear between samples; it divides duration_s.

wing:
  mass_kg: 1.0                   # [kg] Wing (kite) mass m.
  span_m: 1.0                    # [m] Span b; area S = b c, aspect ratio AR = b / c.
  chord_m: 0.16666666666666666   # [m] Chord c.
  span_efficiency: 0.9           # Span efficiency e of the induced drag c_l^2/(pi e AR) (Eq. 2.8).
  added_mass: true               # Add the potential-flow added mass of the wing normal to its chord, rho pi c^2 b / 4 (Newman 1977): negligible in air, about 22 kg for the thesis's wing in water. Off in the thesis.

polar:
  table: "naca0015_table_b1"     # Built-in polar name, or a CSV path (relative to the scenario file) with columns alpha_deg and the lift and drag columns below, covering one full turn.
  lift_column: "cl"              # CSV column of the 2D lift coefficient c_l. Table B.1's `CL` column is `cl` shifted by one row, not a 3D correction, so the model takes `cl` and adds induced drag itself, as the Appendix A code does.
  drag_column: "cd"              # CSV column of the 2D drag coefficient c_d.
  lift_slope_correction: false   # Scale c_l by the finite-wing slope ratio a/a0 of Eq. 2.9 (Appendix A does not).
  lift_slope_efficiency: 0.9     # e1 of Eq. 2.9.

tether:
  initial_length_m: 150.0             # [m] Initial tether length l_0.
  min_length_m: 0.01                  # [m] The run fails (tether_length) if the tether gets this short; the model is singular at l = 0, and below 1e-6 m the integrator cannot resolve the approach.
  slack: true                         # The tether cannot push: where its tension would fall below 0 it goes slack and the wing flies free; it snaps taut (inelastically) where the wing reaches the tether length again. The thesis lets the tether push (false).
  diameter_m: 0.0006910196365106409   # [m] Tether diameter d: its cross-flow drag (drag_model) and its mass rho_t pi d^2 / 4 per metre. 0 in the thesis (no drag, no mass).
  drag_model: "distributed"           # The tether's drag: distributed (the cross-flow drag of the straight line, 1/2 rho d C_D,t |v_perp| v_perp per metre across it, integrated along it exactly: a moment about the ground station, no radial force) or lumped (the field's quarter rule: C_D,t d l / (4 S) added to the wing's drag coefficient along its apparent wind, exact only in still air at constant length; kept for comparison). docs/realistic.md.
  drag_coefficient: 0.958             # Cross-flow drag coefficient C_D,t of the tether (about 1 for a cylinder; 0.958 in KiteModels.jl).
  density_kg_m3: 724.0                # [kg m⁻³] Tether material density rho_t (Dyneema SK75: 970; 724 as a braided line in KiteModels.jl).

winch:
  drum_radius_m: 0.02789991782411713              # [m] Drum radius r_d (0.1615 m: the TU Delft 20 kW ground station, Fechner et al. 2015).
  inertia_kg_m2: 0.004656331344675908             # [kg m²] Inertia J of drum, gearbox and machine at the drum; the reel motion's mass is J / r_d^2.
  max_torque_N_m: 3.3306094529388                 # [N m] Machine torque limit at the drum; the force limit at the tether is this / r_d. null = no limit.
  max_speed_m_s: 12.0                             # [m s⁻¹] Reel speed limit: commands beyond are held at it. null = no limit.
  max_power_W: 895.3277588311843                  # [W] Machine power limit. null = no limit.
  speed_time_constant_s: 0.25                     # [s] Speed control: l'' = (command - l') / this. 0: the reel speed is the phase's command at once (the thesis); > 0 makes the reel speed a state that follows the drum's dynamics.
  max_acceleration_m_s2: 9.978212799167533        # [m s⁻²] Speed control: |l''| limit (the ramp between two commands). null = no limit.
  generator_efficiency: 0.9                       # Electrical over mechanical power while generating.
  motor_efficiency: 0.9                           # Mechanical over electrical power while motoring.
  viscous_friction_N_s_m: 0.6088228760052053      # [N s m⁻¹] Drum friction per reel speed, at the tether.
  coulomb_friction_N: 3.6409995525801495          # [N] Drum dry friction at the tether (a smooth sign through 0.15 m/s).
  reel_out_control: "generator"                   # Control of the reel-out phases: speed (the reel speed follows the phase's command), generator (torque control tau = k_w omega, the tethered analogue of the boom's k_gen; the reel speed follows from the dynamics), tension (torque control at a tension set-point). The other phases are speed controlled.
  generator_constant_N_m_s: 0.01818723040283774   # [N m s] k_w of the generator law tau = k_w omega (reel_out_control: generator). null = required for the generator control.
  tension_setpoint_N: null                        # [N] Tension the machine holds on reel-out (reel_out_control: tension). null = required for the tension control.

actuator:
  time_constant_s: 0.1   # [s] The bridle angle follows its law's command with this first-order lag; 0: at once (the thesis).
  max_rate_deg_s: 90.0   # [deg s⁻¹] The actuator's largest rate |d beta / dt| (needs a time constant > 0). null = no limit.

start:
  theta_deg: -55.0       # [deg] Initial tether angle from downwind.
  theta_dot_rad_s: 0.0   # [rad s⁻¹] Initial angular velocity.

schedule:
  kind: "set"                           # Schedule template.
  sets: 3                               # Number of sets.
  cycles_per_set: 3                     # Cycles (phases 1-4) before each retraction.
  theta_switch_deg: -17.5250324602342   # [deg] End of phase 1 (theta_switch).
  theta_end_deg: 55.0                   # [deg] End of phase 2 (theta_end).
  theta_switch2_deg: null               # [deg] End of phase 3. null = -theta_switch_deg.
  theta_end2_deg: null                  # [deg] End of phase 4. null = -theta_end_deg.
  bridle_law: "fixed"                   # fixed: each phase holds its beta; alpha-tracking: the wing measures its inflow angle gamma and sets beta = alpha_target + gamma, so that the angle of attack is the phase's target (through the actuator, with its lag and rate limit).
  beta1_deg: 61.63499304519456          # [deg] Phase 1 bridle angle (fixed law; not read under alpha-tracking). null = required for the fixed law.
  beta2_deg: 88.86421053988151          # [deg] Phase 2 bridle angle. null = required for the fixed law.
  beta3_deg: null                       # [deg] Phase 3 bridle angle. null = -beta1_deg.
  beta4_deg: null                       # [deg] Phase 4 bridle angle. null = -beta2_deg.
  alpha1_deg: null                      # [deg] Phase 1 target angle of attack (alpha-tracking). null = required for alpha-tracking.
  alpha2_deg: null                      # [deg] Phase 2 target angle of attack (alpha-tracking). null = required for alpha-tracking.
  alpha3_deg: null                      # [deg] Phase 3 target angle of attack. null = -alpha1_deg.
  alpha4_deg: null                      # [deg] Phase 4 target angle of attack. null = -alpha2_deg.
  beta5_deg: 71.1502842707453           # [deg] Phase 5 (retraction) bridle angle (fixed; see alpha5_deg).
  alpha5_deg: null                      # [deg] Phase 5 (retraction) target angle of attack: with bridle_law alpha-tracking, the retraction tracks it too. null = beta5_deg held fixed.
  reel_speed1_m_s: -4.628479535706977   # [m s⁻¹] Phase 1 reel speed l' (negative: reel in; 0: constant length). null = reeling_factor1 x wind.speed_m_s.
  reeling_factor1: null                 # Phase 1's reel speed as a fraction of the wind speed, f = l' / V_inf (QSM's reeling factor): the schedule scales with the wind. Give this or reel_speed1_m_s. null = the reel speed is given.
  reel_speed2_m_s: 5.0                  # [m s⁻¹] Phase 2 reel speed. null = reeling_factor2 x wind.speed_m_s.
  reeling_factor2: null                 # Phase 2's reel speed as a fraction of the wind speed, f = l' / V_inf (QSM's reeling factor): the schedule scales with the wind. Give this or reel_speed2_m_s. null = the reel speed is given.
  reel_speed3_m_s: null                 # [m s⁻¹] Phase 3 reel speed. null = reeling_factor3 x wind.speed_m_s, else reel_speed1_m_s.
  reeling_factor3: null                 # Phase 3's reel speed as a fraction of the wind speed, f = l' / V_inf (QSM's reeling factor): the schedule scales with the wind. Give this or reel_speed3_m_s. null = the reel speed is given.
  reel_speed4_m_s: null                 # [m s⁻¹] Phase 4 reel speed. null = reeling_factor4 x wind.speed_m_s, else reel_speed2_m_s.
  reeling_factor4: null                 # Phase 4's reel speed as a fraction of the wind speed, f = l' / V_inf (QSM's reeling factor): the schedule scales with the wind. Give this or reel_speed4_m_s. null = the reel speed is given.
  reel_speed5_m_s: -5.045804634319299   # [m s⁻¹] Phase 5 (retraction) reel speed. null = reeling_factor5 x wind.speed_m_s.
  reeling_factor5: null                 # Phase 5's reel speed as a fraction of the wind speed, f = l' / V_inf (QSM's reeling factor): the schedule scales with the wind. Give this or reel_speed5_m_s. null = the reel speed is given.
  retraction_length_m: null             # [m] Phase 5 ends at this tether length. null = tether.initial_length_m.

solver:
  engine: "compiled"                # Integration engine.
  method: "DOP853"                  # Runge-Kutta pair, by solve_ivp's name (both engines): DOP853 (8th order, 7th-order dense output) or RK45 (Dormand-Prince 5(4), 4th-order dense output; fewer evaluations than DOP853 at loose tolerances, more at tight ones: tetherwing bench).
  rtol: 1.0e-10                     # Relative tolerance (below 1e-13 the error estimate approaches rounding noise; scipy refuses less than 2.2e-14).
  atol: 1.0e-10                     # Absolute tolerance (on theta [rad], theta' [rad s⁻¹], l [m], energy [J]).
  max_phase_duration_s: 2000.0      # [s] A phase that has not ended after this long fails with time_limit (2000 s is the ode45 horizon of Appendix A).
  rest_theta_dot_rad_s: 1.0e-06     # [rad s⁻¹] Stall detector: the wing is at rest when |theta'| is below this ...
  rest_theta_ddot_rad_s2: 1.0e-06   # [rad s⁻²] ... and |theta''| is below this (both small: larger thresholds would call every turn of theta' a rest).
  split_kinks: true                 # Integrate each smooth piece of the right-hand side on its own (the polar is linear between nodes, the bridle table bilinear per cell) and restart at every node or grid line, so the integrator keeps its order; false integrates across the kinks (README, Accuracy).
  max_steps: 100000                 # Step attempts (accepted or rejected) a phase may take; beyond, it fails with step_budget, so every run ends in bounded time (at most a few seconds a phase).
  thesis_samples: null              # N of the thesis metric's linspace(t_phase_start, thesis_t_final_s, N). null = 9000 for the rigid boom, 7000 for the tethered wing (Appendix A).
  thesis_t_final_s: 2000.0          # [s] End of that linspace (tfinal in Appendix A).
