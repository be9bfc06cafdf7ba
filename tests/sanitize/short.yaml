# The short scenario `tools/test.sh --sanitize` runs under AddressSanitizer and UBSan: every
# variant (recovery included), 3 m of the flagship corridor with a person, a fault of each kind
# and clutter, and the figures (OSMesa). No bounds: the sanitizers are the test.
description: A short sanitizer run through every code path of a scenario.
world: ../../worlds/corridor70.yaml
seed: 1
seeds: 1
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[4.0, 0.0], [3.0, 0.0]]
kidnap:
  - {at_s: 5.0, pose: [3.5, 0.0, 0.0]}
people:
  - {from: [4.5, 0.55], to: [2.0, 0.55], speed_mps: 1.0}
faults:
  lidar_blind: [{at_s: 2.0, duration_s: 0.5}]
  dust: [{at_s: 3.0, duration_s: 0.5}]
  wheel_slip: [{at_s: 4.0, duration_s: 0.5}]
  push: [{at_s: 6.0, duration_s: 0.5, v_mps: 0.2, w_deg_s: 20}]
  beam_dropout: 0.02
clutter:
  boxes: [{center: [3.0, -0.7], size: [0.3, 0.3]}]
map:
  source: mapping_drive
  waypoints: [[5.0, 0.0]]
localizer:
  recovery: {check_every_scans: 10}
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
