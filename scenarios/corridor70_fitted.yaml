# Flagship: the TurtleBot2 with a SICK LMS111 drives the whole 70 m corridor with three turns
# (paper section IV.C, fig 16): there, back, there again and a little way back.
description: >
  The paper's real-corridor experiment in simulation: 70 m x 2 m corridor with doors and
  fire-fighting equipment, TurtleBot2 at 0.5 m/s, LMS111 at 25 Hz, three turns.
  Sensor and odometry noise fitted from the ACES log (see the comment below).
world: ../worlds/corridor70.yaml
seed: 1
seeds: 2
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0], [68.5, 0.0], [60.0, 0.0]]
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
# The sensor and odometry noise are not the LMS111's datasheet values but those `hallway twin`
# fitted from the shared ACES log (docs/twin.md; `hallway twin ../shared/datasets/aces --out DIR`,
# twin.json, 2026-12-21), so the bounds below are bounds on a sensor and a base that exist: range
# σ 0.077 m + 0.006 per metre (the residual against a 0.05 m keyframe map, so an upper bound of the
# scanner's own noise), 4.3 % short and 4.7 % random readings, no-returns growing with range
# (0.122 per unit of r / 50 m, here 0.049 per unit of r / 20 m), and odometry α1 0.0048 rad²/rad,
# α3 0.00145 m²/m, α4 0.0031 m²/rad, slip 0.0018 (the twin's gyro adds nothing). The geometry
# stays the LMS111's (0.5 deg, 270 deg, 25 Hz, 20 m); the ideal sensor is `corridor70.yaml`.
lidar:
  range_sigma_m: 0.077
  range_sigma_per_m: 0.006
  short_rate: 0.043
  short_lambda_per_m: 0.001
  random_rate: 0.047
  dropout_per_range: 0.049
encoders: {scale_sigma: 0, slip_sigma_sqrt_m: 0, rot_var_per_rad: 0.0048, trans_var_per_m: 0.00145, trans_var_per_rad: 0.0031, slip: 0.0018}
gyro: {noise_sigma_deg_s: 0, bias_deg_s: 0, bias_sigma_deg_s: 0}
expect:
  margin: >
    Per-variant bounds are the mean over seeds 1-2 measured on 2026-12-21 plus 30 %
    (csm 0.0487 m / 0.117 deg, csm_linefit 0.0485 m / 0.165 deg, icp_ransac 0.0640 m / 0.189 deg, csm_info 0.0482 m / 0.110 deg).
  csm: {max_rmse_translation_m: 0.0633, max_rmse_rotation_deg: 0.152}
  csm_linefit: {max_rmse_translation_m: 0.0631, max_rmse_rotation_deg: 0.214}
  icp_ransac: {max_rmse_translation_m: 0.0832, max_rmse_rotation_deg: 0.245}
  csm_info: {max_rmse_translation_m: 0.0627, max_rmse_rotation_deg: 0.142}
