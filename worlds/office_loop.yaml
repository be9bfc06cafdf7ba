# An ACES-like floor, 40 m x 30 m: a loop of 2 m corridors around a block of rooms. The south and
# north corridors pass rooms with open doorways (feature-rich), then plain walls with a few closed
# doors (long straight); the east and west corridors are mostly plain. Corridor centre lines:
# y = 2 (south), x = 38 (east), y = 28 (north), x = 2 (west).
name: office_loop
walls:
  # Outer walls (faces at x = 1, x = 39, y = 1, y = 29; bodies outside).
  - from: [0.8, 1.0]
    to: [39.2, 1.0]
    thickness: 0.2
    side: right
    openings:
      - {at: 27.2, width: 0.9, recess: 0.15}
  - from: [0.8, 29.0]
    to: [39.2, 29.0]
    thickness: 0.2
    side: left
    openings:
      - {at: 14.2, width: 0.9, recess: 0.15}
  - {from: [1.0, 0.8], to: [1.0, 29.2], thickness: 0.2, side: left}
  - from: [39.0, 0.8]
    to: [39.0, 29.2]
    thickness: 0.2
    side: right
    openings:
      - {at: 7.2, width: 1.2, recess: 0.18}
  # The inner block (faces at x = 3, x = 37, y = 3, y = 27; bodies inside the block).
  - from: [3.0, 3.0]
    to: [37.0, 3.0]
    thickness: 0.2
    side: left
    openings:
      - {at: 2.5, width: 0.9}                  # doorways into the south rooms
      - {at: 7.5, width: 0.9}
      - {at: 12.5, width: 0.9}
      - {at: 21.0, width: 0.9, recess: 0.15}
      - {at: 28.0, width: 0.9, recess: 0.15}
  - from: [3.0, 27.0]
    to: [37.0, 27.0]
    thickness: 0.2
    side: right
    openings:
      - {at: 7.0, width: 0.9, recess: 0.15}
      - {at: 21.5, width: 0.9}                 # doorways into the north rooms
      - {at: 26.5, width: 0.9}
      - {at: 31.5, width: 0.9}
  - {from: [3.0, 3.0], to: [3.0, 27.0], thickness: 0.2, side: right}
  - from: [37.0, 3.0]
    to: [37.0, 27.0]
    thickness: 0.2
    side: left
    openings:
      - {at: 9.0, width: 0.9, recess: 0.15}
      - {at: 17.0, width: 0.9, recess: 0.15}
  # South rooms: partitions and back wall.
  - {from: [8.0, 3.1], to: [8.0, 7.1], thickness: 0.15}
  - {from: [13.0, 3.1], to: [13.0, 7.1], thickness: 0.15}
  - {from: [18.0, 3.1], to: [18.0, 7.1], thickness: 0.15}
  - {from: [3.1, 7.0], to: [18.1, 7.0], thickness: 0.15}
  # North rooms: partitions and back wall.
  - {from: [22.0, 22.9], to: [22.0, 26.9], thickness: 0.15}
  - {from: [27.0, 22.9], to: [27.0, 26.9], thickness: 0.15}
  - {from: [32.0, 22.9], to: [32.0, 26.9], thickness: 0.15}
  - {from: [21.9, 23.0], to: [36.9, 23.0], thickness: 0.15}
boxes:
  # Furniture in the rooms.
  - {center: [5.5, 5.5], size: [0.8, 0.6]}
  - {center: [10.5, 5.2], size: [1.2, 0.6], yaw_deg: 15}
  - {center: [15.5, 5.7], size: [0.6, 0.6]}
  - {center: [24.5, 24.8], size: [1.0, 0.6]}
  - {center: [29.5, 24.3], size: [0.7, 0.7], yaw_deg: 30}
  - {center: [34.5, 24.6], size: [1.2, 0.5]}
  # A cabinet in the west corridor.
  - {center: [1.2, 14.0], size: [0.4, 1.0]}
cylinders:
  - {center: [3.12, 20.0], radius: 0.09}       # fire extinguisher, west corridor
  - {center: [38.88, 22.0], radius: 0.09}      # fire extinguisher, east corridor
