region: {min: [0, 0], max: [1e300, 1e-300]}
scatter_cameras: {count: 6}
targets: [{position: [0, 0]}]
