# f4_mission.yaml -- the report's case (AFAL-TR-77-208, Sections 2.1-2.5, Table 2-5).
#
# The altimeter bias e_po is prescribed along the report's realization
# (docs/spec/results.md section 2); every other source is drawn from its model: random-process
# noise from the seed, random constants at the Table 2-5 values with the signs
# chosen below.  Format: docs/scenario.md.  Units are in the key names; the
# reader (host_sim/scenario.c) converts them to the report's units.
# Every value the report does not give is marked "# choice: ...reason".

name: F-4 tactical mission, report case (prescribed e_po)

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
  eps_z:  {model: dynamic, x0_rad: 5.0e-4}         # choice: the filter's initial 1-sigma (Table 3-1); with XAz = +180" it makes the x accelerometer's effective misalignment the larger (Section 2.5, Figure 2-9)
  da_hat: {model: dynamic, x0: eq_2_18}            # ABz + ASFz g + dgz + (2g/R) dh(0) = 1.32e-2 ft/s^2 (report prints 1.38e-2)
  # --- altimeter scale factor (random constant) ---
  e_hsf:  {model: constant, x0: 0.03}
  # --- clock (Table 2-5, Figure 2-2) ---
  tu:     {model: random_walk, x0_ft: 1000, rw_ft_per_sqrt_s: 1.0}     # N = 1 ft^2/s
  bu:     {model: dynamic, x0_fps: 1.0}            # frequency bias; its rate is the aging state
  aging:  {model: constant, x0_fps2: 2.0e-7}
  tru:    {model: markov_time, x0_fps: 10, sigma_fps: 10, corr_time_s: 7200}
  # --- gyro g-insensitive drifts (random walks) ---
  DXf:    {model: random_walk, x0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  DYf:    {model: random_walk, x0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  DZf:    {model: random_walk, x0_deg_hr: -0.295, rw_deg_hr_per_sqrt_hr: 0.005}   # with DZz: net 1-g drift +0.005 deg/hr
  # --- gyro g-sensitive drifts (random constants, +1 sigma) ---
  DXx:    {model: constant, x0_deg_hr_g: 0.3}
  DXy:    {model: constant, x0_deg_hr_g: 0.3}
  DYx:    {model: constant, x0_deg_hr_g: 0.3}
  DYy:    {model: constant, x0_deg_hr_g: 0.3}
  DZy:    {model: constant, x0_deg_hr_g: 0.3}
  DZz:    {model: constant, x0_deg_hr_g: 0.300}
  DXxy:   {model: constant, x0_deg_hr_g2: 0.04}
  DYxy:   {model: constant, x0_deg_hr_g2: 0.04}
  DZyz:   {model: constant, x0_deg_hr_g2: 0.04}
  # --- gyro scale factors ---
  GSFx:   {model: constant, x0_ppm: 300}
  GSFy:   {model: constant, x0_ppm: 300}
  GSFz:   {model: constant, x0_ppm: 1000}
  # --- gyro input-axis misalignments, +-40 arc sec ---
  # choice: signs alternate within each gyro ("both positive and negative values have been
  # used"); the convention is Table 2-2c's as printed (docs/spec/truth_model.md section 4)
  XGy:    {model: constant, x0_arcsec: 40}
  XGz:    {model: constant, x0_arcsec: -40}
  YGx:    {model: constant, x0_arcsec: -40}
  YGz:    {model: constant, x0_arcsec: 40}
  ZGx:    {model: constant, x0_arcsec: 40}
  ZGy:    {model: constant, x0_arcsec: -40}
  # --- accelerometer biases (random walks) ---
  ABx:    {model: random_walk, x0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABy:    {model: random_walk, x0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABz:    {model: random_walk, x0_ug: 100, rw_ug_per_sqrt_hr: 10}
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
  e_po:   {model: markov_dist, sigma_ft: 500, corr_dist_nmi: 250, table_ft: [
            [0, 500.0], [50, 501.9], [100, 507.4], [150, 516.3], [200, 528.5], [250, 543.6],
            [300, 561.5], [350, 582.0], [400, 604.9], [450, 629.9], [500, 656.9], [550, 685.5],
            [600, 715.7], [650, 747.3], [685, 770.0], [700, 785.0], [725, 813.6], [750, 844.8],
            [775, 878.3], [800, 914.0], [825, 954.3], [850, 999.0], [860, 1017.1],
            [870, 1035.0], [880, 1052.3], [890, 1068.7], [900, 1084.0], [910, 1100.2],
            [920, 1117.8], [930, 1133.8], [940, 1145.5], [950, 1150.0], [960, 1143.1],
            [970, 1126.1], [980, 1104.2], [990, 1082.7], [1000, 1067.0], [1010, 1056.2],
            [1020, 1046.0], [1030, 1036.4], [1040, 1027.4], [1050, 1019.1], [1075, 1001.6],
            [1100, 989.0], [1150, 971.5], [1200, 958.2], [1250, 947.9], [1300, 940.0],
            [1350, 933.1], [1400, 927.1], [1450, 922.6], [1500, 920.0]]}
  # --- gravity deflections and anomaly (first-order Markov in distance, start at +1 sigma) ---
  dge:    {model: markov_dist, x0_ug: 26, sigma_ug: 26, corr_dist_nmi: 10}
  dgn:    {model: markov_dist, x0_ug: 17, sigma_ug: 17, corr_dist_nmi: 10}
  dgz:    {model: markov_dist, x0_ug: 35, sigma_ug: 35, corr_dist_nmi: 60}
  # --- additional altimeter errors (random constants) ---
  c_sp:   {model: constant, x0_ft_per_fps_sq: 1.54e-4}
  tau_b:  {model: constant, x0_s: 0.25}
