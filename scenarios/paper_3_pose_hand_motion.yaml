%YAML:1.0
---
# Paper §3.2: "an object moved by hand while the servo keeps the camera rigidly linked to it". After
# the positioning, the box is carried by a smooth hand-like motion — up to 3 cm and 10° per axis,
# periods of 6, 4 and 3 s, ramped in from rest — and the servo follows it.
name: "paper 3.2: a moving object, carried by hand"
description: "After the positioning, the box is moved by hand (3 cm, 10 deg); the servo keeps the rigid link."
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
  kind: hand
  from_iteration: 60
  translation_amplitude: [0.03, 0.03, 0.02]
  rotation_amplitude_deg: [6.0, 8.0, 10.0]
  period_s: 6.0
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
  max_iterations: 460
  stop_when_converged: false
  seed: 1
