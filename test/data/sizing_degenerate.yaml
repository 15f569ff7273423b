background: 60
sources:
  - triangle: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
    size: 5
    r1: 1
    r2: 2
