scatter_cameras: {count: 6}
region: {min: [-1e308, -1e308], max: [1e308, 1e308]}
targets: [{position: [1, 0]}]
