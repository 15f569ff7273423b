# A background size for the wing of examples/data/wing.step (millimetres), refined along its
# leading edge (a line source from root to tip) and near the tip (a point source).
background: 60
sources:
  - line: [[0, 0, 0], [500, 3000, 0]]
    size: 12
    r1: 10
    r2: 60
  - point: [750, 3000, 0]
    size: 15
    r1: 50
    r2: 150
