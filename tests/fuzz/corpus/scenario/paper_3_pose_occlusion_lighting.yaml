%YAML:1.0
---
# Paper §3.2 (its Fig. 4): the positioning on the tracked box from 16 cm and 45°, while textured
# boards (a hand, a tool) slide across the image in front of the object — one during the motion,
# one after it — and the lighting dims and brightens. Expected: converges, the tracker never lost.
name: "paper 3.2: positioning through occlusions and a lighting change"
description: "The positioning of paper 3.2 while hand-like boards pass in front of the camera and the lighting changes."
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
  # Image-space boards 0.2 m from the camera, their leading edge sliding from start_u to end_u.
  boards:
    - { from_iteration: 4, to_iteration: 40, start_u: 660, end_u: 150, width: 90, top_v: 150, tilt_deg: 15 }
    - { from_iteration: 50, to_iteration: 110, start_u: -100, end_u: 700, width: 120, top_v: 60, tilt_deg: -10 }
  # The light dims by 30 % with an offset, then comes back brighter than at the start.
  lighting:
    - { from_iteration: 0, gain: 1.0, offset: 0.0 }
    - { from_iteration: 15, gain: 0.7, offset: 20.0, ramp_iterations: 20 }
    - { from_iteration: 70, gain: 1.2, offset: -10.0, ramp_iterations: 30 }
controller:
  gain_at_zero: 15.0
  gain_at_infinity: 8.0
  gain_slope: 100.0
  convergence_threshold: 2.0e-3
  convergence_steps: 5
  period_ms: 20
run:
  max_iterations: 400
  extra_iterations: 120
  seed: 1
