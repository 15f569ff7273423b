background: 60
sources:
  - line: [[0, 0, 0], [1, 0, 0]]
    size: 5
    r1: 3
    r2: 2
