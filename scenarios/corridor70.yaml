# Flagship: the TurtleBot2 with a SICK LMS111 drives the whole 70 m corridor with three turns
# (paper section IV.C, fig 16): there, back, there again and a little way back.
description: >
  The paper's real-corridor experiment in simulation: 70 m x 2 m corridor with doors and
  fire-fighting equipment, TurtleBot2 at 0.5 m/s, LMS111 at 25 Hz, three turns.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0], [68.5, 0.0], [60.0, 0.0]]
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Per-variant bounds are the mean over seeds 1-5 measured on 2026-12-14 plus 30 %
    (csm 0.0161 m / 0.072 deg, csm_linefit 0.0104 m / 0.050 deg, icp_ransac 0.0103 m / 0.022 deg, csm_info 0.0131 m / 0.036 deg).
    The ratio bounds are the issue's: csm_linefit at most 0.8 (translation) and 0.85 (rotation) of
    csm (the paper: 0.73 and 0.74).
  csm: {max_rmse_translation_m: 0.021, max_rmse_rotation_deg: 0.0938}
  csm_linefit: {max_rmse_translation_m: 0.0136, max_rmse_rotation_deg: 0.0647}
  icp_ransac: {max_rmse_translation_m: 0.0134, max_rmse_rotation_deg: 0.0281}
  csm_info: {max_rmse_translation_m: 0.017, max_rmse_rotation_deg: 0.0466}
  ratios:
    - {variant: csm_linefit, over: csm, max_translation: 0.8, max_rotation: 0.85}
