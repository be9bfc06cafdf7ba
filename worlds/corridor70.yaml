# The paper's real corridor (section IV.C, figs 15-16): about 70 m long and 2 m wide, closed at
# both ends, walls with doors (most closed and set into the wall as recesses, three open doorways
# into small rooms) and fire-fighting equipment (extinguishers and hose cabinets) on both sides,
# spaced irregularly. The corridor runs along x from 0 to 70 m; its wall faces are at y = ±1 m.
name: corridor70
walls:
  # South wall: face at y = -1, body below it (right-hand side walking +x).
  - from: [0, -1.0]
    to: [70, -1.0]
    thickness: 0.2
    side: right
    openings:
      - {at: 4.3, width: 0.9, recess: 0.12}
      - {at: 11.8, width: 0.9, recess: 0.15}
      - {at: 19.5, width: 0.9}                 # open doorway, room behind
      - {at: 26.1, width: 1.2, recess: 0.15}   # double door
      - {at: 37.4, width: 0.9, recess: 0.12}
      - {at: 45.9, width: 0.9, recess: 0.18}
      - {at: 58.2, width: 0.9}                 # open doorway, room behind
      - {at: 64.7, width: 0.9, recess: 0.12}
  # North wall: face at y = +1, body above it (left-hand side walking +x).
  - from: [0, 1.0]
    to: [70, 1.0]
    thickness: 0.2
    side: left
    openings:
      - {at: 7.6, width: 0.9, recess: 0.15}
      - {at: 15.2, width: 0.9, recess: 0.12}
      - {at: 23.9, width: 0.9, recess: 0.15}
      - {at: 31.0, width: 0.9}                 # open doorway, room behind
      - {at: 41.3, width: 1.2, recess: 0.18}   # double door
      - {at: 50.6, width: 0.9, recess: 0.12}
      - {at: 55.1, width: 0.9, recess: 0.15}
      - {at: 67.0, width: 0.9, recess: 0.12}
  # End walls (faces at x = 0 and x = 70).
  - {from: [0, -1.2], to: [0, 1.2], thickness: 0.2, side: left}
  - {from: [70, -1.2], to: [70, 1.2], thickness: 0.2, side: right}
  # Room behind the south doorway at x = 19.5.
  - {from: [18.0, -1.1], to: [18.0, -4.3], thickness: 0.2}
  - {from: [21.5, -1.1], to: [21.5, -4.3], thickness: 0.2}
  - {from: [17.9, -4.2], to: [21.6, -4.2], thickness: 0.2}
  # Room behind the south doorway at x = 58.2.
  - {from: [56.5, -1.1], to: [56.5, -4.6], thickness: 0.2}
  - {from: [60.4, -1.1], to: [60.4, -4.6], thickness: 0.2}
  - {from: [56.4, -4.5], to: [60.5, -4.5], thickness: 0.2}
  # Room behind the north doorway at x = 31.0.
  - {from: [29.2, 1.1], to: [29.2, 4.5], thickness: 0.2}
  - {from: [33.4, 1.1], to: [33.4, 4.5], thickness: 0.2}
  - {from: [29.1, 4.4], to: [33.5, 4.4], thickness: 0.2}
cylinders:
  # Fire extinguishers standing against the walls (radius 9 cm).
  - {center: [2.6, -0.90], radius: 0.09}
  - {center: [17.3, -0.90], radius: 0.09}
  - {center: [33.8, -0.90], radius: 0.09}
  - {center: [52.4, -0.90], radius: 0.09}
  - {center: [9.9, 0.90], radius: 0.09}
  - {center: [28.4, 0.90], radius: 0.09}
  - {center: [47.7, 0.90], radius: 0.09}
  - {center: [61.5, 0.90], radius: 0.09}
boxes:
  # Hose cabinets mounted on the walls, protruding 0.2 m.
  - {center: [40.2, -0.90], size: [0.7, 0.2]}
  - {center: [20.8, 0.90], size: [0.7, 0.2]}
  - {center: [62.9, -0.90], size: [0.7, 0.2]}
  # Furniture in the side rooms.
  - {center: [20.2, -3.4], size: [1.2, 0.6]}
  - {center: [58.0, -3.9], size: [0.8, 0.8]}
  - {center: [32.2, 3.6], size: [1.0, 0.5]}
