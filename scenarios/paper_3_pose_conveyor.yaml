%YAML:1.0
---
# Paper §3.2's rigid link to a moving object, here on a conveyor: after the positioning (from 16 cm
# and 45°), the box moves at a constant 5 cm/s along the arm's base x axis and the 2½D servo keeps
# the camera at the desired pose relative to it. The paper's plain law (feed_forward: false) lags
# behind by a steady error (∂e/∂t)/λ ≈ 4 mm; the motion compensation set here removes it to
# 0.07 mm (translation_error_mm once the motion is steady).
name: "paper 3.2: a moving object, on a conveyor"
description: "After the positioning, the box moves at 5 cm/s along the base x axis; the servo follows it."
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
motion:
  kind: conveyor
  from_iteration: 60
  velocity: [0.05, 0.0, 0.0]
controller:
  gain_at_zero: 15.0
  gain_at_infinity: 8.0
  gain_slope: 100.0
  convergence_threshold: 2.0e-3
  convergence_steps: 5
  period_ms: 20
  # The motion compensation: the object moves.
  feed_forward: true
run:
  max_iterations: 260
  stop_when_converged: false
  seed: 1
