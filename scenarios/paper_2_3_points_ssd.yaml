%YAML:1.0
---
# Paper §2.3: discrete moments of points "extracted using Harris detector and tracked using a SSD
# algorithm" in the camera images. 30 Harris corners are chosen in the desired image of the
# complex object (textured with random blobs), found in the first servo image by ORB matching
# and tracked by integer SSD block matching (host/points). The same start is servoed by the
# sub-pixel KLT tracker in paper_2_3_points_klt.yaml.
name: "paper 2.3: points tracked by SSD"
description: "30 Harris corners tracked by integer SSD, 15 cm and 28 deg from the desired pose."
object:
  shape: complex
  texture: { pattern: blobs, texel_size: 0.002, seed: 3 }
measurement: tracked_points
tracked_points:
  tracker: ssd
  detector: harris
  count: 30
  min_distance_px: 15
  half_window: 7
  search_radius: 12
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
desired_pose: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
initial_pose: [0.04, -0.03, 0.58, 8.0, -10.0, 25.0]
scene:
  background: 30
  noise_sigma: 2.0
controller:
  max_linear_speed: 0.2
  max_angular_speed: 0.7
  gain: 1.0
  moment_law: decoupled
  interaction: desired
  convergence_threshold: 5.0e-2
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 800
  extra_iterations: 150
  seed: 5
