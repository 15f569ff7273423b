background: 60
background_grid: grid_degenerate.yaml
