background: [60
