# The south and east corridors of the office loop, simulated in the map_server version of the
# floor (worlds/office_loop_map.yaml): any ROS map becomes a world.
description: The office loop's south and east corridors, in a world loaded from a map_server map.
world: ../worlds/office_loop_map.yaml
seed: 1
seeds: 2
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[38.0, 2.0], [38.0, 20.0]]
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Per-variant bounds are the mean over seeds 1-2 measured on 2026-12-15 plus 30 %
    (csm 0.0201 m / 0.098 deg, csm_linefit 0.0193 m / 0.071 deg, icp_ransac 0.0205 m / 0.059 deg, csm_info 0.0206 m / 0.074 deg).
    The map world's boxes have their faces on cell edges, half a cell from the cell centres the
    likelihood field measures to.
  csm: {max_rmse_translation_m: 0.0262, max_rmse_rotation_deg: 0.127}
  csm_linefit: {max_rmse_translation_m: 0.0252, max_rmse_rotation_deg: 0.0925}
  icp_ransac: {max_rmse_translation_m: 0.0266, max_rmse_rotation_deg: 0.0767}
  csm_info: {max_rmse_translation_m: 0.0268, max_rmse_rotation_deg: 0.0957}
