# The kidnapped robot along the flagship corridor (issue 10, item 5): carried along the corridor's
# axis, keeping its heading, so that the scan right after the kidnap looks much like the one the
# prediction expects. Only the doors, doorways and extinguishers tell the places apart; the
# honest outcome is a short confident error or an ambiguous search until one comes into view.
description: >
  The flagship corridor driven there and back with three kidnaps along its axis (heading kept),
  where one place looks much like another until a door or an extinguisher comes into view.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0]]
kidnap:
  - {at_s: 30.0, pose: [40.0, 0.0, 0.0]}     # x ~ 16 -> 40, heading east
  - {at_s: 60.0, pose: [28.0, 0.0, 0.0]}     # x ~ 55 -> 28, heading east
  - {at_s: 150.0, pose: [30.0, 0.0, 180.0]}  # x ~ 67 westward (after the turn) -> 30, heading west
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
