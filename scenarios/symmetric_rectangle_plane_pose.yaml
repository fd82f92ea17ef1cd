%YAML:1.0
---
# The centro-symmetric rectangle of symmetric_rectangle.yaml with the plane-pose law: told the
# object is symmetric, the law takes of the two poses a half-turn apart (the same image) the nearer
# (docs/math.md, "Which moment law").
name: "symmetric rectangle, plane-pose law"
description: "Centro-symmetric object (rectangle 20 x 10 cm), 18 cm and 33 deg from the desired pose, plane-pose law."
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
  # The defaults but the symmetry; the convergence test as in the other plane-pose scenarios.
  centro_symmetric: true
  convergence_threshold: 1.0e-3
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 1500
  extra_iterations: 50
  seed: 3
