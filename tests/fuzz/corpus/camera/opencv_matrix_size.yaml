%YAML:1.0
---
image_width: 1280
image_height: 960
camera_matrix: !!opencv-matrix
   rows:   rows: 1
   cols: 8
   dt: d
   data: [ -0.2, 0.05, 1.e-3, -2.e-3, 0., 0.01, 0., 0. ]
