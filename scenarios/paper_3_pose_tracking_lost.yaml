%YAML:1.0
---
# Tracking lost in the closed loop: during the positioning, a board wider than the image slides in
# front of the camera and hides the box entirely. The tracker must report the frame lost, the
# controller raise its tracking-lost fault and command zero velocity at once, and the run stop.
name: "tracking lost: the object hidden during the servo"
description: "A board hides the whole object at iteration 15 of the positioning; the controller must stop the arm."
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
  boards:
    - { from_iteration: 12, to_iteration: 20, start_u: 700, end_u: -60, width: 2000, top_v: -100, tilt_deg: 5 }
controller:
  gain_at_zero: 15.0
  gain_at_infinity: 8.0
  gain_slope: 100.0
  convergence_threshold: 2.0e-3
  convergence_steps: 5
  period_ms: 20
run:
  max_iterations: 200
  seed: 1
