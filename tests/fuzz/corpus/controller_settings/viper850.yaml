%YAML:1.0
# The Viper 850-like 6R arm of vservo's simulation (docs/simulation.md, "Arm", explains every field).
# Lengths in metres, angles in degrees, speeds in m/s and degrees/s.
name: viper850
# Standard Denavit-Hartenberg rows, frame i-1 to frame i: Rz(q_i + theta_offset) Tz(d) Tx(a) Rx(alpha).
# ViSP's vpViper table (a1 = 0.075, d1 = 0.335, a2 = 0.365, a3 = 0.090, d4 = 0.405, d6 = 0.080),
# its seventh row (d6 along z) folded into the sixth.
joints:
  - { a: 0.075, alpha_deg: -90.0, d: 0.335, theta_offset_deg: 0.0 }
  - { a: 0.365, alpha_deg: 0.0, d: 0.0, theta_offset_deg: 0.0 }
  - { a: 0.090, alpha_deg: -90.0, d: 0.0, theta_offset_deg: -180.0 }
  - { a: 0.0, alpha_deg: 90.0, d: 0.405, theta_offset_deg: 0.0 }
  - { a: 0.0, alpha_deg: -90.0, d: 0.0, theta_offset_deg: 0.0 }
  - { a: 0.0, alpha_deg: 0.0, d: 0.080, theta_offset_deg: -180.0 }
# ViSP's software joint limits of the Viper 850.
joint_lower_deg: [ -170.0, -190.0, -29.0, -190.0, -120.0, -360.0 ]
joint_upper_deg: [ 170.0, 45.0, 256.0, 190.0, 120.0, 360.0 ]
# Chosen, not ViSP's: the Cartesian limits below bind first away from singularities.
max_joint_speed_deg_s: [ 90.0, 90.0, 90.0, 180.0, 180.0, 180.0 ]
# The ready configuration: ViSP's rest position (0, -90, 180, 0, 90, 0) with the wrist at 60 degrees.
home_deg: [ 0.0, -90.0, 180.0, 0.0, 60.0, 0.0 ]
# Hand-eye flange_M_camera: ViSP's Marlin F033C camera on the Viper 850, R = Rx(rx) Ry(ry) Rz(rz).
camera_translation: [ -0.0453, 0.0005, 0.0728 ]
camera_rotation_xyz_deg: [ 0.07, 2.76, -91.50 ]
# Faster than ViSP's simulators (0.2 m/s, 0.7 rad/s): the paper's §3 servo reaches 23 cm/s and
# 85°/s, and the controller's own limits bind first.
max_translation_speed: 0.6
max_rotation_speed_deg_s: 180.0
# Damped least squares: singular values of the camera Jacobian below the threshold are damped, up to max_damping.
singular_value_threshold: 0.04
max_damping: 0.04
# A twist is reported singular when the damped solution misses more than this fraction of its norm.
singular_tolerance: 0.05
# Seconds: a command that would take a joint past its limit within this horizon is refused.
limit_lookahead: 0.02
# Seconds: the longest integration sub-step of advance().
max_integration_step: 0.001
