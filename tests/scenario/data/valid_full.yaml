# valid_full.yaml -- a valid scenario using every maneuver type, autopilot
# overrides, the gate, and other unit spellings (tests/scenario, and the
# Python/C parity check).  Not a mission of the report.
name: "parser coverage"
start: {lat_deg: -33.25, lon_deg: 151.5, alt_ft: 5000, speed_fps: 600, heading_deg: 0, gps_epoch_s: 1234.5}
duration_s: 900
trajectory:
  rate_hz: 20
  autopilot: {roll_tau_s: 0.4, roll_rate_max_deg_s: 120, load_tau_s: 0.3, g_onset_max_g_s: 6,
              fpa_tau_s: 2, speed_tau_s: 4, accel_tau_s: 0.5, accel_max_fps2: 12, max_fpa_deg: 15,
              n_min: -1, n_max: 6, hold_bank_max_deg: 20, heading_tol_deg: 0.5, alt_tol_ft: 10,
              speed_tol_fps: 1, goal_timeout_s: 300, substeps: 8}
maneuvers:
  - {type: straight, duration_s: 30}
  - {type: speed_change, speed_fps: 700, accel_fps2: 8}
  - {type: turn, heading_change_deg: -120, load_factor: 2.5, altitude_ft: 8000, max_fpa_deg: 8}
  - {type: turn, heading_deg: 45, direction: left, bank_deg: 30}
  - {type: turn, heading_deg: 90, bank_deg: 45, n_min: -0.5, n_max: 5}
  - {type: pull, load_factor: 3.5, fpa_deg: 15}
  - {type: climb, fpa_deg: 15, altitude_ft: 12000, until_t_s: 400}
  - {type: pull, load_factor: 0.2, fpa_deg: -10}
  - {type: dive, fpa_deg: -10, altitude_ft: 6000}
  - {type: zigzag, amplitude_deg: 25, swings: 3, load_factor: 2, first: right}
  - {type: figure_eight, bank_deg: 50, first: left}
  - {type: straight, until_t_s: 900}

# GPS jamming (Section 2.4): no measurements in [685, 1110) s
jamming:
  - {start_s: 100, end_s: 200}
  - {start_s: 500.5, end_s: 900}

vertical_channel:      # LN-15 third-order baro-inertial loop, Eqs. 2-2 to 2-4
  k1_per_s: 3.0e-2
  k2_per_s2: 3.0e-4
  k3_per_s3: 1.0e-6

gps:                   # Section 2.3
  sigma_pr_ft: 20
  sigma_prr_fps: 0.45
  measurement_interval_s: 5
  reselection_interval_s: 300
  elevation_mask_deg: 5
  constellation:
    planes: 3
    sats_per_plane: 8
    inclination_deg: 63
    period_s: 43200          # "12-hour periods" (choice: exactly 12 h, not half a sidereal day)
    plane_spacing_deg: 120   # choice: planes evenly spaced in right ascension (docs/spec/gps.md section 2)
    phase_step_deg: 15       # choice: Walker 24/3/1 phasing (docs/spec/gps.md section 2)
    raan0_deg: 0             # choice: plane 0 at right ascension 0 at constellation time 0
    u0_deg: 0                # choice: satellite 0 at the ascending node at constellation time 0

filter:
  innovation_gate:
    enabled: true
    sigma: 4.5         # choice: the gate (in innovation sigmas) when enabled
  linearization: best_estimate   # the report's spherical-earth gradient (Section 4.1)

random:
  seed: 18446744073709551615           # choice: any seed; the same seed gives the same truth bit for bit

# The 54 states of Table 2-1 (names: docs/scenario.md).  Models and values:
# Table 2-5; navigation initial errors: Section 2.5.
error_sources:
  # --- navigation errors at t = 0 (Section 2.5) ---
  dlon:   {model: dynamic, x0: eq_2_16}            # dlon(0) = eps_n(0)/cos L
  dlat:   {model: dynamic, x0: eq_2_15}            # dlat(0) = -eps_e(0)
  dh:     {model: dynamic, x0: eq_2_17}            # e_po + e_hsf h + c_sp v^2 = 1303 ft
  dve:    {model: dynamic, x0_fps: 5.0}
  dvn:    {model: dynamic, x0_fps: 5.0}
  dvz:    {model: dynamic, x0_fps: 0.1}
  eps_e:  {model: dynamic, x0_arcmin: -1.0}
  eps_n:  {model: dynamic, x0_arcmin: 1.0}
  eps_z:  {model: dynamic, draw: true, sigma0_deg: 0.03}         # choice: the filter's initial 1-sigma (Table 3-1); with XAz = +180" it makes the x accelerometer's effective misalignment the larger (Section 2.5, Figure 2-9)
  da_hat: {model: dynamic, x0: eq_2_18}            # ABz + ASFz g + dgz + (2g/R) dh(0) = 1.32e-2 ft/s^2 (report prints 1.38e-2)
  # --- altimeter scale factor (random constant) ---
  e_hsf:  {model: markov_time, draw: true, sigma: 0.03, corr_time_s: 7200}
  # --- clock (Table 2-5, Figure 2-2) ---
  tu:     {model: random_walk, x0_nmi: 0.1, rw_ft_per_sqrt_hr: 60}     # N = 1 ft^2/s
  bu:     {model: dynamic, x0_fps: 1.0}            # frequency bias; its rate is the aging state
  aging:  {model: constant, x0_fps2: 2.0e-7}
  tru:    {model: markov_time, x0_fps: 10, sigma_fps: 10, beta_per_s: 1.388888888888889e-4}
  # --- gyro g-insensitive drifts (random walks) ---
  DXf:    {model: random_walk, x0_rad_s: 1.5e-8, rw_rad_s_per_sqrt_s: 2.42e-10}
  DYf:    {model: random_walk, x0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  DZf:    {model: random_walk, x0_deg_hr: -0.295, rw_deg_hr_per_sqrt_hr: 0.005}   # with DZz: net 1-g drift +0.005 deg/hr
  # --- gyro g-sensitive drifts (random constants, +1 sigma) ---
  DXx:    {model: constant, x0_rad_s_per_fps2: 4.5e-8}
  DXy:    {model: constant, x0_deg_hr_g: 0.3}
  DYx:    {model: constant, x0_deg_hr_g: 0.3}
  DYy:    {model: constant, x0_deg_hr_g: 0.3}
  DZy:    {model: constant, x0_deg_hr_g: 0.3}
  DZz:    {model: constant, x0_deg_hr_g: 0.300}
  DXxy:   {model: constant, x0_rad_s_per_fps2_sq: 1.0e-10}
  DYxy:   {model: constant, x0_deg_hr_g2: 0.04}
  DZyz:   {model: constant, x0_deg_hr_g2: 0.04}
  # --- gyro scale factors ---
  GSFx:   {model: constant, x0: 3.0e-4}
  GSFy:   {model: constant, x0_ppm: 300}
  GSFz:   {model: constant, x0_ppm: 1000}
  # --- gyro input-axis misalignments, +-40 arc sec ---
  # choice: signs alternate within each gyro ("both positive and negative values have been
  # used"); the convention is Table 2-2c's as printed (docs/spec/truth_model.md section 4)
  XGy:    {model: constant, x0_deg: 0.0111}
  XGz:    {model: constant, x0_arcsec: -40}
  YGx:    {model: constant, x0_arcsec: -40}
  YGz:    {model: constant, x0_arcsec: 40}
  ZGx:    {model: constant, x0_arcsec: 40}
  ZGy:    {model: constant, x0_arcsec: -40}
  # --- accelerometer biases (random walks) ---
  ABx:    {model: random_walk, x0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABy:    {model: random_walk, x0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABz:    {model: random_walk, x0_fps2: 3.2e-3, rw_fps2_per_sqrt_hr: 3.2e-4}
  # --- accelerometer scale factors ---
  ASFx:   {model: constant, x0_ppm: 150}
  ASFy:   {model: constant, x0_ppm: 150}
  ASFz:   {model: constant, x0_ppm: 150}
  # --- accelerometer input-axis misalignments (Eq. 2-5 signs, right-hand rule) ---
  XAy:    {model: constant, x0_arcsec: -30}        # inferred: Eq. 4-6 with eps_n bias +46" (docs/spec/truth_model.md section 5)
  XAz:    {model: constant, x0_arcsec: 180}        # choice: sign; with eps_z(0) > 0 the x accelerometer has the larger effective misalignment from east (Section 2.5)
  YAx:    {model: constant, x0_arcsec: 30}         # inferred: Eq. 4-5 with eps_e bias -44" (docs/spec/truth_model.md section 5)
  YAz:    {model: constant, x0_arcsec: -180}       # choice: sign, opposite to XAz
  ZAx:    {model: constant, x0_arcsec: 30}         # choice: sign
  ZAy:    {model: constant, x0_arcsec: -30}        # choice: sign, opposite to ZAx
  # --- baro altimeter bias: the report's realization, prescribed (docs/spec/results.md section 2) ---
  # choice: a shape-preserving cubic (PCHIP) through 500 ft at 0 s, 770 at 685 s, the
  # Table 4-1 values 785/914/1084/1067/989 at 700..1100 s, the 1150-ft peak at 950 s,
  # and a slow decay to 940 at 1300 and 920 at 1500 s; sampled here (linear between
  # points stays within 2 ft of the curve).  Regenerate: PYTHONPATH=tools python3 -m igi.scenario --epo-table
  e_po:   {model: markov_dist, sigma_ft: 500, corr_dist_nmi: 250, table_ft: [[0, 500], [450, 600.5], [900, 700]]}
  # --- gravity deflections and anomaly (first-order Markov in distance, start at +1 sigma) ---
  dge:    {model: markov_dist, x0_fps2: 8.0e-4, sigma_ug: 26, corr_dist_ft: 60761.15}
  dgn:    {model: markov_dist, x0_ug: 17, sigma_ug: 17, corr_dist_nmi: 10}
  dgz:    {model: markov_dist, x0_ug: 35, sigma_ug: 35, corr_dist_nmi: 60}
  # --- additional altimeter errors (random constants) ---
  c_sp:   {model: constant, x0_ft_per_fps_sq: 1.54e-4}
  tau_b:  {model: constant, x0_s: 0.25}
