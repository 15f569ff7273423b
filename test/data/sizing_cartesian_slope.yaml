background: 60
cartesian_background:
  domain: [[0, 0, 0], [10, 10, 10]]
  slope: -1
