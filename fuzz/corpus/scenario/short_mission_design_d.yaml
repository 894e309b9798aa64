# short_mission.yaml -- a 60-s mission for the command-line tests (tests/cli/).
#
# The report's start (Section 2.5) and error sources (Table 2-5, the signs of
# tools/scenarios/f4_mission.yaml), one 30-deg turn, a 10-s jamming window.
# Unlike f4_mission.yaml, e_po is not prescribed: it follows its Markov model,
# so two seeds give two different truth realizations.  test_cli.py derives each
# malformed variant from this file by a one-line edit.  Format: docs/scenario.md.

name: CLI test mission (60 s)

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

measurements:
  sigma_baro_ft: 10

filter:
  innovation_gate:
    enabled: false     # the report had no innovation gate: off to reproduce it
    sigma: 5.0         # choice: the gate (in innovation sigmas) when enabled
  linearization: legacy
  sigma_baro_ft: 10
  tilt_q_floor_rad2ps: 4.65e-12
  design_d:
    sigma0_abh_fps2: 4.948e-3
    n_abh_fps2sq_ps: 2.876e-11
    sigma_mis_v_rad: 1.4544e-4
    sigma_mis_h_rad: 8.855e-4
    sigma_gz_fps2: 1.1261e-3
    d_gz_ft: 364560   # the report's spherical-earth gradient (Section 4.1)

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
  e_po:   {model: markov_dist, x0_ft: 500, sigma_ft: 500, corr_dist_nmi: 250}
  # --- gravity deflections and anomaly (first-order Markov in distance, start at +1 sigma) ---
  dge:    {model: markov_dist, x0_ug: 26, sigma_ug: 26, corr_dist_nmi: 10}
  dgn:    {model: markov_dist, x0_ug: 17, sigma_ug: 17, corr_dist_nmi: 10}
  dgz:    {model: markov_dist, x0_ug: 35, sigma_ug: 35, corr_dist_nmi: 60}
  # --- additional altimeter errors (random constants) ---
  c_sp:   {model: constant, x0_ft_per_fps_sq: 1.54e-4}
  tau_b:  {model: constant, x0_s: 0.25}
