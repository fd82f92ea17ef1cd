%YAML:1.0
---
# A centro-symmetric object: a 20 cm × 10 cm rectangle. Its third-order moments vanish, so α is
# known modulo π only and the invariants are chosen among those that stay informative for such
# objects (the controller's automatic selection with the symmetric flag: s_x, s_y).
name: "symmetric rectangle"
description: "Centro-symmetric object (rectangle 20 x 10 cm), 18 cm and 33 deg from the desired pose."
object:
  shape: rectangle
  width: 0.20
  height: 0.10
  grey: 220
measurement: dense
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
binarization: { threshold: otsu, polarity: bright }
desired_pose: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
# The camera at (0.12, 0.1, −0.58) m looking at the centre, rolled by −30°.
initial_pose: [0.0, 0.0, 0.6007, -12.374, 8.887, 28.848]
scene:
  background: 30
  noise_sigma: 2.0
controller:
  # ViSP's velocity limits, as in the paper's §2 runs (the defaults, 0.3 m/s and 1.6 rad/s, are
  # for the §3 speeds): with them these runs give the paper's results.
  max_linear_speed: 0.2
  max_angular_speed: 0.7
  centro_symmetric: true
  gain: 1.0
  interaction: desired
  convergence_threshold: 3.0e-4
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 1500
  extra_iterations: 50
  seed: 3
