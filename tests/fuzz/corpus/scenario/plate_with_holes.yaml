%YAML:1.0
---
# A non-symmetric plate with two holes, from a bitmap, servoed with the controller's defaults (the
# plane-pose law) from paper §2.2.1's start: the moments of a region with holes are those of its
# warped desired region as much as a polygon's are.
name: "plate with holes, plane-pose law"
description: "A plate with two holes from a bitmap, from the paper 2.2.1 start, with the default moment law."
object:
  shape: bitmap
  # 400 × 300 px of 0.5 mm: a 19 × 14 cm plate, two holes (pixels of 1 mm make the outline's
  # steps visible in the moments, a noise of their own)
  bitmap_file: "data/plate_with_holes.png"
  bitmap_pixel_size: 0.0005
  grey: 220
measurement: dense
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
binarization: { threshold: otsu, polarity: bright }
# Camera poses relative to the object, cMo: [tx, ty, tz (m), θux, θuy, θuz (deg)].
desired_pose: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
# The camera at (−0.15, −0.05, −0.48) m in the object frame looking at (0.1, 0.06, 0), rolled by
# 40°: the object sits off-centre in a strongly tilted view.
initial_pose: [-0.0998, 0.0190, 0.4950, 1.238, -30.304, -41.844]
scene:
  background: 30
  noise_sigma: 2.0
controller:
  # The defaults: the plane-pose law (docs/math.md, "Which moment law"), λ = 1, 0.3 m/s and
  # 1.6 rad/s. Only the convergence test is set: the default 1e-4 on ‖e‖ is below what the
  # rendering noise leaves of the pose features (~4e-4).
  convergence_threshold: 1.0e-3
  convergence_steps: 10
  period_ms: 20
# The arm's home holds the desired pose (the configuration the reference is taught in), the arm
# reaches the start by inverse kinematics (docs/scenarios.md, arm.home_at).
arm:
  home_at: desired
  home_deg: [0, -100, 220, 0, 90, 0]
run:
  max_iterations: 1500
  extra_iterations: 50
  seed: 1
