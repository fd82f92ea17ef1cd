%YAML:1.0
---
# Paper §2.2.1: a non-symmetric planar object of complex shape, a very large displacement between
# the initial and desired images (16 cm, 52° of which 30° tilt of the optical axis), dense moments
# of the binarised image. Expected: exponential decrease of s − s* without oscillation.
name: "paper 2.2.1: complex object, large motion"
description: "Non-symmetric planar object, 16 cm and 52 deg (30 deg out of the image plane) from the desired pose."
object:
  shape: complex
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
  # ViSP's velocity limits, as in the paper's §2 runs (the defaults, 0.3 m/s and 1.6 rad/s, are
  # for the §3 speeds): with them these runs give the paper's results.
  max_linear_speed: 0.2
  max_angular_speed: 0.7
  gain: 1.0
  interaction: desired
  first_invariant: c6
  second_invariant: c7
  convergence_threshold: 3.0e-4
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 1500
  extra_iterations: 50
  seed: 1
