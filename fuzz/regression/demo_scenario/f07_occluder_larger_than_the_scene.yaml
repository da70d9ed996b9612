cameras:
  - {position: [0, 0]}
  - {position: [10, 0]}
targets:
  - {position: [5, 5]}
occluders:
  - {disc: {center: [50, 50], radius: 1e300}}
