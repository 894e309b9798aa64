# short_random.yaml -- the 60-s mission of tests/cli/data/short_mission.yaml with every
# error source drawn as in tools/scenarios/f4_mission_random.yaml, for the covariance
# analysis's cross-check against a small campaign in CI (tests/covariance): every source
# of Table 2-5 is then a column of the budget and varies from seed to seed.
# Format: docs/scenario.md.

name: covariance test mission (60 s, all sources drawn)

start:
  lat_deg: 42.5        # inferred (docs/spec/trajectory.md section 2): filter sigmas of dlon/dlat differ by 1/cos L
  lon_deg: -71.0       # choice: the report gives none; any longitude works (the epoch goes with it)
  alt_ft: 23335        # Section 2.5
  speed_fps: 819       # Section 2.5
  heading_deg: 90      # Section 2.4 (zig-zags "about an easterly heading"; cruise east)
  gps_epoch_s: 0       # choice: constellation time at t = 0 (see docs/scenario.md: the driver checks four satellites are always visible)

duration_s: 60         # a short mission: the CLI tests must be fast

trajectory:
  rate_hz: 10

maneuvers:
  - {type: straight, until_t_s: 20}
  - {type: turn, heading_change_deg: 30, bank_deg: 45}
  - {type: straight, until_t_s: 60}

jamming:
  - {start_s: 40, end_s: 50}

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

statistics:
  pre_jamming_start_s: 10   # choice: the pre-jamming window is 10-40 s (the default, 100 s, is after this mission's jamming)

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
