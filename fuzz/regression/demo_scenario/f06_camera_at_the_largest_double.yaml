cameras:
  - {position: [0, 0]}
  - {position: [1.79e308, 0]}
targets:
  - {position: [5, 5]}
