cameras:
  x: &x [0, 10, 20, 30, 40, 50, 60, 70, 80, 90]
sensors: {count: 16, radius: 50}
targets:
  count: 2
  start: [*x, *x]
