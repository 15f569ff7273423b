# The wing meshed through its tetrahedral background grid (stretched along the span).
background: 60
background_grid: wing_grid.yaml
