// The host's end of the CAN protocol (docs/protocol.md): what a tracker or an operator tool sends to
// the controller — commands, settings, references and measurements, each with its own alive counter
// — and the decoded telemetry the controller publishes. Works on any hal::CanBus (the loopback bus
// of the one-process simulation, SocketCAN for separate processes), so the simulation and the real
// host speak through the same code. Errors are values: every send returns the first failure.
#pragma once

#include <array>
#include <cstdint>

#include "vservo/common/moment_set.hpp"
#include "vservo/common/se3.hpp"
#include "vservo/hal/can_bus.hpp"
#include "vservo/host/controller_telemetry.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/wire_enums.hpp"

namespace vservo {

// Why a send did not go out: the encoder refused a value, or the bus refused a frame.
struct LinkStatus {
  protocol::FrameStatus encoding = protocol::FrameStatus::ok;
  hal::SendStatus bus = hal::SendStatus::ok;
  bool ok() const { return encoding == protocol::FrameStatus::ok && bus == hal::SendStatus::ok; }
};
const char* describe(const LinkStatus& status);

struct MomentServoSelection {
  protocol::ServoMode mode = protocol::ServoMode::moments;
  bool centro_symmetric = false;  // α known modulo π only (paper §2.1, symmetric objects)
  int interaction_model = 2;      // 0 L*, 1 L, 2 their mean (SelectMode.InteractionModel)
  int first_invariant = 0;        // 0 automatic selection, else 1…14 (SelectMode.FirstInvariant)
  int second_invariant = 0;
  bool feed_forward = false;  // pose servo: compensate the object's motion (SelectMode.FeedForward)
  bool plane_pose_law = false;  // moment servo: 2½D on the plane pose from the moments (SelectMode.MomentLaw)
};

struct TargetSettings {
  double desired_depth = 0.5;            // Ẑ*, metres: what the controller assumes, maybe wrong
  double convergence_threshold = 1e-4;  // ‖s − s*‖
  int convergence_steps = 10;
  int watchdog_periods = 3;
};

class ControllerLink {
 public:
  explicit ControllerLink(hal::CanBus& bus);

  LinkStatus command(protocol::CommandCode code);
  LinkStatus select(const MomentServoSelection& selection);
  LinkStatus set_gain(double at_zero, double at_infinity, double slope_at_zero);
  LinkStatus set_limits(double max_linear_speed, double max_angular_speed, double max_condition_number);
  LinkStatus set_target(const TargetSettings& target);
  LinkStatus desired_moments(const MomentSet<double>& moments);
  LinkStatus desired_pose(const Pose<double>& cdMo);
  LinkStatus moments(const MomentSet<double>& moments);
  LinkStatus pose(const Pose<double>& cMo, double inlier_ratio, double residual_px, int sites);
  LinkStatus tracking(protocol::TrackingState state, int images, double time_ms);

  // Decodes every frame received since the last call into telemetry(); returns how many
  // telemetry samples completed.
  int poll();
  const ControllerTelemetry& telemetry() const { return telemetry_; }
  const protocol::ReceiveCounters& receive_counters() const { return rx_counters_; }

 private:
  LinkStatus send(protocol::MessageIndex index, const protocol::SignalValues<double>& values);
  LinkStatus send_frames(const protocol::EncodedSample& sample);
  std::uint8_t next_counter(protocol::MessageIndex index);
  bool route(const protocol::CanFrame& frame);

  hal::CanBus* bus_;
  std::array<std::uint8_t, protocol::kMessageCount> tx_counters_{};
  protocol::ReceiveCounters rx_counters_;
  protocol::SampleAssembler<double> heartbeat_rx_;
  protocol::SampleAssembler<double> velocity_rx_;
  protocol::SampleAssembler<double> joint_position_rx_;
  protocol::SampleAssembler<double> joint_velocity_rx_;
  protocol::SampleAssembler<double> counters_rx_;
  ControllerTelemetry telemetry_;
};

}  // namespace vservo
