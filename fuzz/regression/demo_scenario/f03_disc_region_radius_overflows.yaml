cameras:
  - {position: [0, 0]}
  - {position: [10, 0]}
region: {center: [0, 0], radius: 1e308}
scatter_targets: {count: 3}
