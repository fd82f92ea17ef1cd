%YAML:1.0
---
# vs-controller's configuration with its defaults: what it does without --config (docs/controller.md
# explains every field, its unit and range). Every field is optional; an unknown one is refused.

# Control period, ms (1..1000). --period-ms overrides it.
period_ms: 20

# simulated: SITL, the simulated arm moves as commanded (hal/simulated_arm).
# bus_only: a real arm on the same bus acts on the controller's CameraVelocity frames (hal/bus_only);
#           the controller reports home_deg as the joint state.
arm: simulated

# viper850 (the built-in Viper 850, = hal/simulated_arm/viper850.yaml), or an arm parameter file,
# relative to this file's folder.
arm_parameters: viper850

# Where the arm starts (simulated) or is (bus_only), degrees; within the joint limits below.
# Default: the parameters' home, the Viper 850's ready configuration.
home_deg: [ 0.0, -90.0, 180.0, 0.0, 60.0, 0.0 ]

# The controller's joint limits, degrees and degrees/s: at most the arm's own (its parameter file);
# narrower values keep the arm away from its stops. Default: the arm's.
joint_lower_deg: [ -170.0, -190.0, -29.0, -190.0, -120.0, -360.0 ]
joint_upper_deg: [ 170.0, 45.0, 256.0, 190.0, 120.0, 360.0 ]
max_joint_speed_deg_s: [ 90.0, 90.0, 90.0, 180.0, 180.0, 180.0 ]

# A measurement older than this many periods is a fault (1..255; the tracker may set it over the bus).
watchdog_periods: 3
# E2E alive counter: how far it may advance between two accepted samples (1 = no loss, ..15).
max_counter_delta: 2
# Bounded work: CAN frames drained per step at most (1..1024).
max_frames_per_step: 64

# The control law the controller starts with, until the tracker sends SetGain and SetLimits.
control_law:
  gain_at_zero: 0.5          # adaptive gain lambda(0), 0.001..60
  gain_at_infinity: 0.5      # lambda(inf), 0.001..60
  gain_slope: 0.0            # lambda'(0), 0..600
  max_linear_speed: 0.3      # m/s per component, 0.001..6 (the paper's section 3 peaks: 0.23 m/s)
  max_angular_speed: 1.6     # rad/s per component, 0.001..6 (92 deg/s; section 3 peaks: 85 deg/s)
  max_condition_number: 1000 # of the interaction matrix, 1..65000
