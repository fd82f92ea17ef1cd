%YAML:1.0
---
# Paper §2.2.2: robustness. The tracker computes the moments with a focal length 25 % too long and
# a principal point 20 px off; the controller is told Ẑ* = 0.8 m while the object is at 0.5 m; the
# lighting of the servo images differs from that of the desired image; and the object is partly
# out of the field of view at the start. The desired image was taken with the same (wrong) model,
# so s = s* still means the desired pose: the loop converges, more slowly.
name: "paper 2.2.2: calibration errors, wrong depth, lighting, object partly out of view"
description: "Focal length +25 %, principal point +20 px, Z* told 0.8 m instead of 0.5 m, lighting change, object partly out of view at the start."
object:
  shape: complex
  grey: 220
measurement: dense
camera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }
# The principal point 20 px off in both coordinates. With the invariants c6, c7 the sign matters:
# (+20, +20) px turns this start into a wrong equilibrium and (+20, 0) px makes L* singular
# (docs/scenarios.md, "Calibration errors and the choice of invariants").
tracker_camera: { focal_scale: 1.25, principal_point_shift: [-20, -20] }
binarization: { threshold: otsu, polarity: bright }
desired_pose: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
# The camera 20 cm to the side, rolled by 10°: 13 % of the object is beyond the right border of
# the first image (20 % of it before the lighting's gain is counted in).
initial_pose: [0.1970, -0.0347, 0.5000, 0.000, 0.000, -10.000]
scene:
  background: 30
  noise_sigma: 2.0
  desired_lighting: { gain: 1.0, offset: 0 }
  # Darker and foggier while servoing, brighter again later: Otsu's threshold follows.
  lighting:
    - { from_iteration: 0, gain: 0.7, offset: 25 }
    - { from_iteration: 150, gain: 1.15, offset: -10 }
controller:
  # ViSP's velocity limits, as in the paper's §2 runs (the defaults, 0.3 m/s and 1.6 rad/s, are
  # for the §3 speeds): with them these runs give the paper's results.
  max_linear_speed: 0.2
  max_angular_speed: 0.7
  desired_depth: 0.8
  gain: 1.0
  interaction: desired
  first_invariant: c6
  second_invariant: c7
  convergence_threshold: 3.0e-4
  convergence_steps: 10
  period_ms: 20
run:
  max_iterations: 2500
  extra_iterations: 50
  seed: 2
