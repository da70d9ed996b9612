cameras:
  - {position: [0, 0]}
  - {position: [10, 0]}
targets:
  - {position: [5, 5]}
filter: {initial_sigma: 1e200}
motion: {step_sigma: 1e200}
