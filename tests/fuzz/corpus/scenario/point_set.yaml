%YAML:1.0
---
# Discrete moments (paper §2.3, Tahri & Chaumette 2005): ten tracked image points, the vertices of
# the complex object, measured with 0.05 px of tracking noise per coordinate (a sub-pixel tracker,
# as the paper's §2.3 recommends: its fifth-order invariants amplify the noise, so the convergence
# threshold sits above their noise, ~2e-3).
name: "point set (discrete moments)"
description: "Ten tracked points, 0.05 px noise, 19 cm and 28 deg from the desired pose."
object:
  shape: complex
measurement: points
points:
  pixel_noise: 0.05
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
desired_pose: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
# The camera at (−0.1, 0.12, −0.6) m looking at the centre, rolled by 25°.
initial_pose: [0.0, 0.0, 0.62, -13.007, -6.849, -23.942]
controller:
  # ViSP's velocity limits, as in the paper's §2 runs (the defaults, 0.3 m/s and 1.6 rad/s, are
  # for the §3 speeds): with them these runs give the paper's results.
  max_linear_speed: 0.2
  max_angular_speed: 0.7
  gain: 1.0
  interaction: desired
  convergence_threshold: 4.0e-3
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 1500
  extra_iterations: 50
  seed: 4
