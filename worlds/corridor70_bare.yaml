# The degenerate case: the corridor70 walls with nothing on them. Along the corridor's axis a scan
# looks the same everywhere (within the lidar's 20 m range the end walls are the only cue).
name: corridor70_bare
walls:
  - {from: [0, -1.0], to: [70, -1.0], thickness: 0.2, side: right}
  - {from: [0, 1.0], to: [70, 1.0], thickness: 0.2, side: left}
  - {from: [0, -1.2], to: [0, 1.2], thickness: 0.2, side: left}
  - {from: [70, -1.2], to: [70, 1.2], thickness: 0.2, side: right}
