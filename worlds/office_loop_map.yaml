# The office_loop floor as a ROS map_server map (0.05 m per pixel), the way a ROS user would bring
# a map of their own building: occupied pixels become static boxes in the simulator, and the grid
# itself is the localizer's map. Made by `hallway run scenarios/office_loop.yaml` (its map.pgm).
image: office_loop_map.pgm
resolution: 0.05
origin: [-0.225, -0.225, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
