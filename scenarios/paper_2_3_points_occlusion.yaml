%YAML:1.0
---
# Paper §2.3's points through a partial occlusion: paper_2_3_points_klt.yaml's start and tracker,
# and a card 2 cm above the object hiding its right part (a third of the points) from iteration 30
# to 80, while the camera moves. The hidden points are predicted by the homography of the others
# (the set stays the same, the measurement valid) and re-acquired when the card has gone.
name: "paper 2.3: points tracked by KLT through an occlusion"
description: "KLT-tracked corners, a card hides a third of them during iterations 30-80."
object:
  shape: complex
  texture: { pattern: blobs, texel_size: 0.002, seed: 3 }
measurement: tracked_points
tracked_points:
  tracker: klt
  window_size: 21
  pyramid_levels: 3
  detector: harris
  count: 30
  min_distance_px: 15
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
desired_pose: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
initial_pose: [0.04, -0.03, 0.58, 8.0, -10.0, 25.0]
scene:
  background: 30
  noise_sigma: 2.0
  occluders:
    - { centre: [0.085, -0.02, 0.02], width: 0.07, length: 0.12, grey: 90, from_iteration: 30, to_iteration: 80 }
controller:
  max_linear_speed: 0.2
  max_angular_speed: 0.7
  gain: 1.0
  moment_law: decoupled
  interaction: desired
  convergence_threshold: 1.0e-2
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 800
  extra_iterations: 150
  seed: 5
