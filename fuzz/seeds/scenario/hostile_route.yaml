world: ../worlds/office_loop.yaml
start: [2.0, 2.0, 0.0]
max_duration_s: 60
route: {speed_mps: 0.5, no_progress_s: 5, waypoints: [[4.0, 2.0], [4.0, 0.9]]}
kidnap: [{at_s: 90, pose: [8, 2, 0]}]
clutter:
  boxes: [{center: [2.1, 2.0], size: [0.2, 0.2]}]
people: [{from: [6, 2], to: [6, 1.1]}]
expect:
  route_complete: false
  csm: {max_kidnap_unrecovered: 0.5}
