background: 60
sources:
  - point: [0, 0, 0]
    size: -5
    r1: 1
    r2: 2
