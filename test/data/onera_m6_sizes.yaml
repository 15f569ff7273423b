# Sizes for the ONERA M6 wing of the shared corpus (millimetres): a background of 40, refined
# along the leading edge and the trailing edge by line sources.
background: 40
sources:
  - line: [[0, 0, 0], [690.66, 1196.3, 0]]       # leading edge, root to tip
    size: 8
    r1: 5
    r2: 40
  - line: [[805.9, 0, 0], [1146.57, 1196.3, 0]]  # trailing edge
    size: 6
    r1: 5
    r2: 30
