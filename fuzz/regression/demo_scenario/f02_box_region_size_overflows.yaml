region: {min: [-1e308, -1e308], max: [1e308, 1e308]}
scatter_targets: {count: 3}
cameras:
  - {position: [0, 0]}
  - {position: [10, 0]}
