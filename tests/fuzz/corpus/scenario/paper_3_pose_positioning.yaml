%YAML:1.0
---
# Paper §3.2: the 2½D visual servo on the pose of a known 3D object that the model-based edge
# tracker measures in every image (textured box over clutter), from a large displacement: the
# camera starts 16 cm and 45° away, looking at the box's top and +x faces where the desired view
# shows its top and −y faces (faces appear and disappear on the way). Expected: positioned in
# fewer than 35 images at peak speeds near 23 cm/s and 85°/s, the tracker never lost.
name: "paper 3.2: positioning on a tracked 3D object"
description: "Textured box over clutter, pose by the edge tracker, 2.5D servo from 16 cm and 45 deg."
measurement: pose
model:
  object: box
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
# cMo: [tx, ty, tz (m), θux, θuy, θuz (deg)]. Desired: the camera 0.43 m from the box, 35° above
# its −y face; initial: from above its +x face, rolled by 10°.
desired_pose: [0.0, 0.0, 0.4301, 0.0, 171.413, 54.932]
initial_pose: [0.0, 0.0, 0.4779, -65.198, 153.777, 45.834]
scene:
  noise_sigma: 2.0
controller:
  gain_at_zero: 15.0
  gain_at_infinity: 8.0
  gain_slope: 100.0
  convergence_threshold: 2.0e-3
  convergence_steps: 5
  period_ms: 20
run:
  max_iterations: 300
  extra_iterations: 50
  seed: 1
