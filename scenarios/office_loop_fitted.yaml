# One lap of the ACES-like office loop, counter-clockwise, with its four corners.
description: One lap of the office loop with sensor and odometry noise fitted from the ACES log (see below).
world: ../worlds/office_loop.yaml
seed: 1
seeds: 2
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[38.0, 2.0], [38.0, 28.0], [2.0, 28.0], [2.0, 2.5]]
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
# The sensor and odometry noise are not the LMS111's datasheet values but those `hallway twin`
# fitted from the shared ACES log (docs/twin.md; `hallway twin ../shared/datasets/aces --out DIR`,
# twin.json, 2026-12-21), so the bounds below are bounds on a sensor and a base that exist: range
# σ 0.077 m + 0.006 per metre (the residual against a 0.05 m keyframe map, so an upper bound of the
# scanner's own noise), 4.3 % short and 4.7 % random readings, no-returns growing with range
# (0.122 per unit of r / 50 m, here 0.049 per unit of r / 20 m), and odometry α1 0.0048 rad²/rad,
# α3 0.00145 m²/m, α4 0.0031 m²/rad, slip 0.0018 (the twin's gyro adds nothing). The geometry
# stays the LMS111's (0.5 deg, 270 deg, 25 Hz, 20 m); the ideal sensor is `office_loop.yaml`.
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
    (csm 0.0673 m / 0.122 deg, csm_linefit 0.0649 m / 0.161 deg, icp_ransac 0.0851 m / 0.236 deg, csm_info 0.0659 m / 0.097 deg).
  csm: {max_rmse_translation_m: 0.0875, max_rmse_rotation_deg: 0.159}
  csm_linefit: {max_rmse_translation_m: 0.0844, max_rmse_rotation_deg: 0.209}
  icp_ransac: {max_rmse_translation_m: 0.1106, max_rmse_rotation_deg: 0.307}
  csm_info: {max_rmse_translation_m: 0.0857, max_rmse_rotation_deg: 0.126}
