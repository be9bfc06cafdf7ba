# The kidnapped robot in the office loop (issue 10, item 5): two laps counter-clockwise, and four
# times the robot is carried, at rest and unseen by its odometry, into another corridor, where it
# drives on along the route. Each CSM-based variant must notice (lost), find itself with the
# whole-map search and track again.
description: >
  Two laps of the office loop with four kidnaps into other corridors (each at rest, unseen by
  the odometry); the CSM-based variants must detect each one and relocalize over the whole map.
world: ../worlds/office_loop.yaml
seed: 1
seeds: 5
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[38.0, 2.0], [38.0, 28.0], [2.0, 28.0], [2.0, 2.5],
              [38.0, 2.0], [38.0, 28.0], [2.0, 28.0], [2.0, 2.5]]
kidnap:
  - {at_s: 25.0, pose: [30.0, 28.0, 180.0], resume_waypoint: 3}  # south corridor -> north, heading west
  - {at_s: 70.0, pose: [38.0, 8.0, 90.0], resume_waypoint: 2}    # north corridor -> east, heading north
  - {at_s: 115.0, pose: [2.0, 20.0, -90.0], resume_waypoint: 4}  # north corridor -> west, heading south
  - {at_s: 160.0, pose: [25.0, 2.0, 0.0], resume_waypoint: 5}    # south corridor -> south, 18 m on
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
