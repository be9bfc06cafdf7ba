# A world with one of each primitive (fuzz seed).
name: every_primitive
walls:
  - {from: [0, -1.0], to: [20, -1.0], thickness: 0.2, side: right, openings: [{at: 5.0, width: 0.9, recess: 0.15, leaf_thickness: 0.05}]}
  - {from: [0, 1.0], to: [20, 1.0], thickness: 0.2, side: left}
  - {from: [0, -1.2], to: [0, 1.2], thickness: 0.2, side: center}
boxes:
  - {center: [10.0, 0.8], size: [0.3, 0.2], yaw_deg: 10}
cylinders:
  - {center: [14.0, -0.8], radius: 0.1}
polygons:
  - {points: [[16.0, 0.7], [16.5, 0.7], [16.2, 0.95]]}
