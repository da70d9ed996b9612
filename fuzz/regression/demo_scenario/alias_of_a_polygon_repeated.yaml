cameras:
  - {position: [0, 0]}
  - {position: [10, 0]}
targets:
  - {position: [5, 5]}
occluders:
  - {polygon: &v [[0, 0], [1, 0], [0, 1]]}
  - {polygon: *v}
  - {polygon: *v}
  - {polygon: *v}
