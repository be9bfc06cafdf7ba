# A world that fights back: the flagship corridor driven there and back through one of each fault:
# the lidar blinded for 2 s (every beam a no-return), a burst of dust (30 % of the beams spurious
# returns within 1.5 m), a wheel-slip burst (1 s at 50 %: the encoders count twice the motion), the
# robot pushed against a door frame for 3 s with its wheels turning, 5 % of the readings dropped for
# the whole run (the replay fault beam_dropout), and clutter in the corridor that the map does not
# have.
description: >
  corridor70 there and back with a blind lidar, dust, wheel slip, a push against a door frame,
  dropped beams and unmapped clutter.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0]]
faults:
  lidar_blind:
    - {at_s: 30.0, duration_s: 2.0}                                  # near x = 16
  dust:
    - {at_s: 50.0, duration_s: 1.5, fraction: 0.3, max_range_m: 1.5}  # near x = 26
  push:
    - {at_s: 71.0, duration_s: 3.0, v_mps: 0.25, w_deg_s: -40}       # into the door frame at x = 37.4, south
  wheel_slip:
    - {at_s: 100.0, duration_s: 1.0, slip: 0.5}                       # near x = 50
  beam_dropout: 0.05
clutter:
  boxes:
    - {center: [12.5, -0.65], size: [0.5, 0.5]}            # a crate
    - {center: [44.0, 0.68], size: [0.6, 0.35], yaw_deg: 8}  # a trolley
  cylinders:
    - {center: [27.5, 0.8], radius: 0.15}                  # a bin
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Measured on 2026-12-15 over seeds 1-5 (csm 0.0100 m / 0.030 deg, csm_linefit 0.0288 m /
    0.031 deg, icp_ransac 0.0104 m / 0.090 deg, csm_info 0.0203 m / 0.035 deg; every CSM variant
    lost during the blind lidar, 41 scans, and relocalized after it), bounded at the measurement
    plus 30 %. The fault-free, the same route (a copy without people, faults and clutter), seeds 1-5: csm 0.0090 m / 0.014 deg, csm_linefit 0.0081 m / 0.013 deg, icp_ransac 0.0101 m / 0.021 deg, csm_info 0.0088 m / 0.013 deg: under faults csm_linefit is 3.56 / 2.41 of it (the issue's
    3x missed in translation: eq 10 takes the slipping odometry along the corridor) and csm_info
    2.30 / 2.67. No variant but odometry may end a run lost.
  csm: {max_rmse_translation_m: 0.0130, max_rmse_rotation_deg: 0.0394, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.0375, max_rmse_rotation_deg: 0.0407, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.0135, max_rmse_rotation_deg: 0.118, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.0264, max_rmse_rotation_deg: 0.0451, max_ended_lost: 0}
