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
variants: [odometry, csm]
expect:
  margin: >
    Bounds are the mean over seeds 1-5 measured on 2026-12-14 (csm 0.0161 m / 0.072 deg) plus 30 %.
  csm: {max_rmse_translation_m: 0.021, max_rmse_rotation_deg: 0.094}
