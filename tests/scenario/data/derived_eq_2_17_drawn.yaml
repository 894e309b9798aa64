# the worst case of Eq. 2-17 with c_sp drawn at 64 sigma0, beyond the largest double (error_sources.dh.x0, line 13)
start: {lat_deg: 42.5, lon_deg: -71.0, alt_ft: 23335, speed_fps: 819, heading_deg: 90, gps_epoch_s: 0}
duration_s: 100
maneuvers: [{type: straight, until_t_s: 100}]
vertical_channel: {k1_per_s: 3.0e-2, k2_per_s2: 3.0e-4, k3_per_s3: 1.0e-6}
gps: {sigma_pr_ft: 20, sigma_prr_fps: 0.45, measurement_interval_s: 5, reselection_interval_s: 300,
      elevation_mask_deg: 5, constellation: {planes: 3, sats_per_plane: 8, inclination_deg: 63,
      period_s: 43200, plane_spacing_deg: 120, phase_step_deg: 15, raan0_deg: 0, u0_deg: 0}}
random: {seed: 1}
error_sources:
  dlon:   {model: dynamic, x0: eq_2_16}
  dlat:   {model: dynamic, x0: eq_2_15}
  dh:     {model: dynamic, x0: eq_2_17}
  dve:    {model: dynamic, x0_fps: 5.0}
  dvn:    {model: dynamic, x0_fps: 5.0}
  dvz:    {model: dynamic, x0_fps: 0.1}
  eps_e:  {model: dynamic, x0_arcmin: -1.0}
  eps_n:  {model: dynamic, x0_arcmin: 1.0}
  eps_z:  {model: dynamic, x0_rad: 5.0e-4}
  da_hat: {model: dynamic, x0: eq_2_18}
  e_hsf:  {model: constant, x0: 0.03}
  tu:     {model: random_walk, x0_ft: 1000, rw_ft_per_sqrt_s: 1.0}
  bu:     {model: dynamic, x0_fps: 1.0}
  aging:  {model: constant, x0_fps2: 2.0e-7}
  tru:    {model: markov_time, x0_fps: 10, sigma_fps: 10, corr_time_s: 7200}
  DXf:    {model: random_walk, x0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  DYf:    {model: random_walk, x0_deg_hr: 0.003, rw_deg_hr_per_sqrt_hr: 0.003}
  DZf:    {model: random_walk, x0_deg_hr: -0.295, rw_deg_hr_per_sqrt_hr: 0.005}
  DXx:    {model: constant, x0_deg_hr_g: 0.3}
  DXy:    {model: constant, x0_deg_hr_g: 0.3}
  DYx:    {model: constant, x0_deg_hr_g: 0.3}
  DYy:    {model: constant, x0_deg_hr_g: 0.3}
  DZy:    {model: constant, x0_deg_hr_g: 0.3}
  DZz:    {model: constant, x0_deg_hr_g: 0.3}
  DXxy:   {model: constant, x0_deg_hr_g2: 0.04}
  DYxy:   {model: constant, x0_deg_hr_g2: 0.04}
  DZyz:   {model: constant, x0_deg_hr_g2: 0.04}
  GSFx:   {model: constant, x0_ppm: 300}
  GSFy:   {model: constant, x0_ppm: 300}
  GSFz:   {model: constant, x0_ppm: 1000}
  XGy:    {model: constant, x0_arcsec: 40}
  XGz:    {model: constant, x0_arcsec: -40}
  YGx:    {model: constant, x0_arcsec: -40}
  YGz:    {model: constant, x0_arcsec: 40}
  ZGx:    {model: constant, x0_arcsec: 40}
  ZGy:    {model: constant, x0_arcsec: -40}
  ABx:    {model: random_walk, x0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABy:    {model: random_walk, x0_ug: 50, rw_ug_per_sqrt_hr: 10}
  ABz:    {model: random_walk, x0_ug: 100, rw_ug_per_sqrt_hr: 10}
  ASFx:   {model: constant, x0_ppm: 150}
  ASFy:   {model: constant, x0_ppm: 150}
  ASFz:   {model: constant, x0_ppm: 150}
  XAy:    {model: constant, x0_arcsec: -30}
  XAz:    {model: constant, x0_arcsec: 180}
  YAx:    {model: constant, x0_arcsec: 30}
  YAz:    {model: constant, x0_arcsec: -180}
  ZAx:    {model: constant, x0_arcsec: 30}
  ZAy:    {model: constant, x0_arcsec: -30}
  e_po:   {model: markov_dist, x0_ft: 500, sigma_ft: 500, corr_dist_nmi: 250}
  dge:    {model: markov_dist, x0_ug: 26, sigma_ug: 26, corr_dist_nmi: 10}
  dgn:    {model: markov_dist, x0_ug: 17, sigma_ug: 17, corr_dist_nmi: 10}
  dgz:    {model: markov_dist, x0_ug: 35, sigma_ug: 35, corr_dist_nmi: 60}
  c_sp:   {model: constant, draw: true, sigma0_ft_per_fps_sq: 1e301}
  tau_b:  {model: constant, x0_s: 0.25}
