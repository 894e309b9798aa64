# f4_mission_random.yaml -- the report's mission with every error source drawn.
#
# For statistics over seeds (docs/spec/results.md section 2): the same mission, GPS and filter
# options as f4_mission.yaml (a test checks that everything above error_sources
# matches), but the initial value of every error source is drawn with the seed:
# random constants and random-walk initial values from N(0, sigma0^2) with
# sigma0 the Table 2-5 value, Markov states from N(0, sigma^2), the navigation
# errors of Section 2.5 from N(0, (report value)^2), and dh(0), da_hat(0)
# derived from the drawn values by Eqs. 2-17 and 2-18.  Format: docs/scenario.md.
# Every value the report does not give is marked "# choice: ...reason".

name: F-4 tactical mission, all sources drawn

start:
  lat_deg: 42.5        # inferred (docs/spec/trajectory.md section 2): filter sigmas of dlon/dlat differ by 1/cos L
  lon_deg: -71.0       # choice: the report gives none; any longitude works (the epoch goes with it)
  alt_ft: 23335        # Section 2.5
  speed_fps: 819       # Section 2.5
  heading_deg: 90      # Section 2.4 (zig-zags "about an easterly heading"; cruise east)
  gps_epoch_s: 14400   # choice: constellation time at t = 0; scanned in 300-s steps over a day, this epoch keeps >= 9 satellites above the mask along the whole flight and the selected set's GDOP <= 2.6

duration_s: 1500       # choice: "lead-out" to about 1500 s (docs/spec/trajectory.md section 3)

trajectory:
  rate_hz: 10          # the default: 10 Hz
  # The point-mass autopilot that flies the maneuvers (docs/trajectory.md).  The report
  # gives none of these; all are choices, set to the parser's defaults.
  autopilot:
    roll_tau_s: 0.5           # choice: bank follows its command with a 0.5-s lag
    roll_rate_max_deg_s: 90   # choice: F-4 class roll rate
    load_tau_s: 0.25          # choice: load factor lag
    g_onset_max_g_s: 4        # choice: g-onset limit; the bank rate is held to what it can follow
    fpa_tau_s: 1.5            # choice: flight-path angle time constant (altitude capture at critical damping)
    speed_tau_s: 5            # choice: speed time constant
    accel_tau_s: 1.0          # choice: along-track acceleration lag (no step in specific force)
    accel_max_fps2: 10        # choice: default speed-change rate limit (0.3 g)
    max_fpa_deg: 10           # choice: default climb/descent limit of altitude capture
    n_min: 0                  # choice: default load-factor floor of the vertical autopilot
    n_max: 4                  # choice: default load-factor ceiling (the 5-g pull-up is commanded explicitly)
    hold_bank_max_deg: 30     # choice: bank limit of heading hold between turns
    heading_tol_deg: 1        # choice: a turn is complete within 1 deg
    alt_tol_ft: 20            # choice: a climb/dive is complete within 20 ft (and 0.5 deg)
    speed_tol_fps: 0.5        # choice: a speed change is complete within 0.5 ft/s
    goal_timeout_s: 600       # choice: a maneuver that has not reached its goal in 600 s is an error
    substeps: 10              # choice: RK4 steps per sample (0.01 s at 10 Hz)

# Maneuvers (docs/trajectory.md).  Altitude and speed targets are sticky.
# Times and geometry are choices shaped to Section 2.4 / docs/spec/trajectory.md.
maneuvers:
  # 0-300 s: straight and level cruise, "the first 300 s before any turns"
  - {type: straight, until_t_s: 300}
  # 300-400 s: figure eight (right circle, then left) losing altitude to 10,000 ft.
  # choice: bank 73 deg (3.4 g) so that two circles at 819 ft/s take ~100 s (docs/spec/trajectory.md section 2: ~72 deg);
  # choice: 10 deg descent limit so that 10,000 ft is reached near 400 s
  - {type: figure_eight, first: right, bank_deg: 73, altitude_ft: 10000, max_fpa_deg: 10}
  - {type: straight, until_t_s: 420}
  # Zig-zags about the easterly heading (Figure 2-5); "maximum bank angles of 70 deg ... 3 g".
  # choice: +-30 deg at 60 deg bank, then +-45 deg at 70 deg bank (2.9 g)
  - {type: zigzag, amplitude_deg: 30, swings: 4, bank_deg: 60, first: left}
  - {type: zigzag, amplitude_deg: 45, swings: 4, bank_deg: 70, first: right}
  - {type: straight, until_t_s: 575}
  # "One pull-up has a load factor of 5 g": into the climb to ~19,000 ft (docs/spec/trajectory.md section 2)
  - {type: pull, load_factor: 5, fpa_deg: 20}
  - {type: climb, fpa_deg: 20, altitude_ft: 19000}     # choice: 20 deg climb
  # Jamming starts at 685 s "just before the aircraft begins to descend towards a target"
  - {type: straight, until_t_s: 700}
  # The 15,000-ft dive around 750 s: push over, 30 deg dive, 4 g pull-out at 4,000 ft.
  # choice: -0.5 g push-over, 30 deg dive, 4 g pull-out limit (the 5 g pull-up stays the peak)
  - {type: dive, fpa_deg: -30, altitude_ft: 4000, n_min: -0.5, n_max: 4}
  # Off the target, turn south (900-1100 s "travels southward").  choice: 60 deg bank (2 g)
  - {type: turn, heading_deg: 180, direction: right, bank_deg: 60}
  - {type: straight, until_t_s: 820}
  # Climb away to the mission's highest altitude, reached at ~1110 s, with yaw
  # maneuvering about south.  inferred: the top of the climb is not printed
  # (Figure 2-4 is missing), but Section 4.2 fixes it within a few thousand feet:
  # with the held states e_bh = 1466 ft and e_seff = 0.079, e_hsf = 0.03, c_sp v^2 ~ 100 ft
  # and e_po(1100 s) = 989 ft (Table 4-1), B's altitude error at the top is
  # ~ e_po + 100 + 0.03 h - 1466 (report max +680 -> h ~ 35,000 ft) and C's is
  # ~ e_po + 100 - 0.049 h (report min -885 -> h ~ 40,000 ft); the same expressions
  # give the report's dive-bottom values (B -340, C +770) at 4,000 ft.
  # choice: 37,000 ft between the two, 8.5 deg climb, +-20 deg at 45 deg bank
  - {type: straight, until_t_s: 900, altitude_ft: 37000, max_fpa_deg: 8.5}
  - {type: zigzag, amplitude_deg: 20, swings: 9, bank_deg: 45, first: left, max_fpa_deg: 8.5}
  # Lead-out.  choice: straight south, then a slow-down to 750 ft/s, to 1500 s
  - {type: straight, until_t_s: 1200, max_fpa_deg: 8.5}
  - {type: speed_change, speed_fps: 750, accel_fps2: 3}
  - {type: straight, until_t_s: 1500}

# GPS jamming (Section 2.4): no measurements in [685, 1110) s
jamming:
  - {start_s: 685, end_s: 1110}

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
    enabled: false     # the report had no innovation gate: off to reproduce it
    sigma: 5.0         # choice: the gate (in innovation sigmas) when enabled
  linearization: legacy   # the report's spherical-earth gradient (Section 4.1)

random:
  seed: 1977           # choice: any seed; the same seed gives the same truth bit for bit

# The 54 states of Table 2-1 (names: docs/scenario.md).  Every initial value is
# drawn (draw: true) from sigma0 (Markov: from sigma) -- choice: the spread of a
# drawn value is the report's one-sigma value, as Table 2-5 describes its entries.
error_sources:
  # --- navigation errors at t = 0 (Section 2.5 values used as one-sigma) ---
  dlon:   {model: dynamic, x0: eq_2_16}
  dlat:   {model: dynamic, x0: eq_2_15}
  dh:     {model: dynamic, x0: eq_2_17}            # from the drawn e_po, e_hsf, c_sp
  dve:    {model: dynamic, draw: true, sigma0_fps: 5.0}
  dvn:    {model: dynamic, draw: true, sigma0_fps: 5.0}
  dvz:    {model: dynamic, draw: true, sigma0_fps: 0.1}
  eps_e:  {model: dynamic, draw: true, sigma0_arcmin: 1.0}
  eps_n:  {model: dynamic, draw: true, sigma0_arcmin: 1.0}
  eps_z:  {model: dynamic, draw: true, sigma0_rad: 5.0e-4}   # choice: the filter's initial 1-sigma (Table 3-1)
  da_hat: {model: dynamic, x0: eq_2_18}            # from the drawn ABz, ASFz, dgz and dh(0)
  # --- altimeter scale factor ---
  e_hsf:  {model: constant, draw: true, sigma0: 0.03}
  # --- clock ---
  tu:     {model: random_walk, draw: true, sigma0_ft: 1000, rw_ft_per_sqrt_s: 1.0}
  bu:     {model: dynamic, draw: true, sigma0_fps: 1.0}
  aging:  {model: constant, draw: true, sigma0_fps2: 2.0e-7}
  tru:    {model: markov_time, draw: true, sigma_fps: 10, corr_time_s: 7200}
  # --- gyro g-insensitive drifts ---
  DXf:    {model: random_walk, draw: true, sigma0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  DYf:    {model: random_walk, draw: true, sigma0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  # choice: DZf and DZz stay at the report's pair (not drawn).  The report defines them
  # jointly -- a free-fall drift of -0.295 deg/hr against +0.300 deg/hr/g so that the
  # calibrated 1-g azimuth drift is +0.005 deg/hr -- and two independent draws would make
  # the 1-g azimuth drift ~0.3 deg/hr, sixty times the report's.
  DZf:    {model: random_walk, x0_deg_hr: -0.295, rw_deg_hr_per_sqrt_hr: 0.005}
  # --- gyro g-sensitive drifts ---
  DXx:    {model: constant, draw: true, sigma0_deg_hr_g: 0.3}
  DXy:    {model: constant, draw: true, sigma0_deg_hr_g: 0.3}
  DYx:    {model: constant, draw: true, sigma0_deg_hr_g: 0.3}
  DYy:    {model: constant, draw: true, sigma0_deg_hr_g: 0.3}
  DZy:    {model: constant, draw: true, sigma0_deg_hr_g: 0.3}
  DZz:    {model: constant, x0_deg_hr_g: 0.300}    # choice: see DZf
  DXxy:   {model: constant, draw: true, sigma0_deg_hr_g2: 0.04}
  DYxy:   {model: constant, draw: true, sigma0_deg_hr_g2: 0.04}
  DZyz:   {model: constant, draw: true, sigma0_deg_hr_g2: 0.04}
  # --- gyro scale factors ---
  GSFx:   {model: constant, draw: true, sigma0_ppm: 300}
  GSFy:   {model: constant, draw: true, sigma0_ppm: 300}
  GSFz:   {model: constant, draw: true, sigma0_ppm: 1000}
  # --- gyro input-axis misalignments ---
  XGy:    {model: constant, draw: true, sigma0_arcsec: 40}
  XGz:    {model: constant, draw: true, sigma0_arcsec: 40}
  YGx:    {model: constant, draw: true, sigma0_arcsec: 40}
  YGz:    {model: constant, draw: true, sigma0_arcsec: 40}
  ZGx:    {model: constant, draw: true, sigma0_arcsec: 40}
  ZGy:    {model: constant, draw: true, sigma0_arcsec: 40}
  # --- accelerometer biases ---
  ABx:    {model: random_walk, draw: true, sigma0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABy:    {model: random_walk, draw: true, sigma0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABz:    {model: random_walk, draw: true, sigma0_ug: 100, rw_ug_per_sqrt_hr: 10}
  # --- accelerometer scale factors ---
  ASFx:   {model: constant, draw: true, sigma0_ppm: 150}
  ASFy:   {model: constant, draw: true, sigma0_ppm: 150}
  ASFz:   {model: constant, draw: true, sigma0_ppm: 150}
  # --- accelerometer input-axis misalignments ---
  XAy:    {model: constant, draw: true, sigma0_arcsec: 30}
  XAz:    {model: constant, draw: true, sigma0_arcsec: 180}
  YAx:    {model: constant, draw: true, sigma0_arcsec: 30}
  YAz:    {model: constant, draw: true, sigma0_arcsec: 180}
  ZAx:    {model: constant, draw: true, sigma0_arcsec: 30}
  ZAy:    {model: constant, draw: true, sigma0_arcsec: 30}
  # --- baro altimeter bias: drawn from its Markov model (docs/spec/results.md section 2) ---
  e_po:   {model: markov_dist, draw: true, sigma_ft: 500, corr_dist_nmi: 250}
  # --- gravity deflections and anomaly ---
  dge:    {model: markov_dist, draw: true, sigma_ug: 26, corr_dist_nmi: 10}
  dgn:    {model: markov_dist, draw: true, sigma_ug: 17, corr_dist_nmi: 10}
  dgz:    {model: markov_dist, draw: true, sigma_ug: 35, corr_dist_nmi: 60}
  # --- additional altimeter errors ---
  c_sp:   {model: constant, draw: true, sigma0_ft_per_fps_sq: 1.54e-4}
  tau_b:  {model: constant, draw: true, sigma0_s: 0.25}   # choice: drawn like the others (a negative draw is an over-compensated lag)
