# The wing refined along its leading edge by a box of the Cartesian background, graded with
# slope 0.3 to the background size (millimetres).
background: 60
cartesian_background:
  domain: [[-100, -100, -200], [1100, 3100, 200]]
  slope: 0.3
  boxes:
    - box: [[-20, -20, -80], [120, 3050, 80]]   # along the leading edge
      size: 15
