region: {min: [0, 0], max: [1e300, 1e300]}
cameras: [{position: [0, 0]}, {position: [10, 0]}]
targets: [{position: [50, 1e200]}]
