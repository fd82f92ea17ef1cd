// The host's end of the CAN protocol (docs/protocol.md): what a tracker or an operator tool sends to
// the controller — commands, settings, references and measurements, each with its own alive counter
// — and the decoded telemetry the controller publishes. Works on any hal::CanBus (the loopback bus
// of the one-process simulation, SocketCAN for separate processes), so the simulation and the real
// host speak through the same code. Errors are values: every send returns the first failure.
//
// What it sends to the controller is authenticated with the installation's key in the controller's
// session (docs/protocol.md, "Authentication"): open_session() asks for a new session, poll()
// takes the controller's announcement, and only then do commands, settings and measurements go
// out. A stop goes out whatever the session: the controller honours it unauthenticated.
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
#include "vservo/protocol/sample_authentication.hpp"
#include "vservo/protocol/wire_enums.hpp"

namespace vservo {

// Why a send did not go out: the encoder refused a value, or the bus refused a frame.
struct LinkStatus {
  protocol::FrameStatus encoding = protocol::FrameStatus::ok;
  hal::SendStatus bus = hal::SendStatus::ok;
  bool no_session = false;  // an authenticated message before the controller announced a session
  bool ok() const { return !no_session && encoding == protocol::FrameStatus::ok && bus == hal::SendStatus::ok; }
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

// Where the link stands with the controller's session.
enum class SessionState : std::uint8_t {
  none,         // no session asked for yet
  requested,    // SessionRequest sent, waiting for the announcement that echoes its nonce
  established,  // the controller announced the session this link asked for
  lost,         // the controller announced another session (it restarted, or another host asked)
};
const char* to_string(SessionState state);

class ControllerLink {
 public:
  ControllerLink(hal::CanBus& bus, const protocol::AesKey& key);
  // The link points into itself (its receivers at its channel): it stays where it was built.
  ControllerLink(const ControllerLink&) = delete;
  ControllerLink& operator=(const ControllerLink&) = delete;
  ControllerLink(ControllerLink&&) = delete;
  ControllerLink& operator=(ControllerLink&&) = delete;
  ~ControllerLink() = default;

  // Asks the controller for a new session (a random nonce, or the given one); poll() establishes it
  // when the controller's announcement echoes the nonce.
  LinkStatus open_session();
  LinkStatus open_session(std::uint32_t nonce);
  SessionState session_state() const { return session_state_; }
  std::uint32_t session() const { return channel_.session(); }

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

  // A sample encoded by the caller (its own alive counter, say), authenticated and sent as the
  // link's own: for tools and tests that probe the controller's receive checks.
  LinkStatus send_encoded(protocol::MessageIndex index, const protocol::EncodedSample& sample) {
    return send_frames(index, sample);
  }

  // Decodes every frame received since the last call into telemetry(); returns how many
  // telemetry samples completed.
  int poll();
  const ControllerTelemetry& telemetry() const { return telemetry_; }
  const protocol::ReceiveCounters& receive_counters() const { return rx_counters_; }

 private:
  LinkStatus send(protocol::MessageIndex index, const protocol::SignalValues<double>& values);
  LinkStatus send_frames(protocol::MessageIndex index, protocol::EncodedSample sample);
  std::uint8_t next_counter(protocol::MessageIndex index);
  bool route(const protocol::CanFrame& frame);
  void on_announce(const protocol::SignalValues<double>& values);

  hal::CanBus* bus_;
  protocol::SecureChannel channel_;
  SessionState session_state_ = SessionState::none;
  std::uint32_t requested_nonce_ = 0;
  std::array<std::uint8_t, protocol::kMessageCount> tx_counters_{};
  std::array<std::uint32_t, protocol::kMessageCount> tx_freshness_{};  // per message, from 0 in each session
  protocol::ReceiveCounters rx_counters_;
  protocol::SampleAssembler<double> heartbeat_rx_;
  protocol::SampleAssembler<double> velocity_rx_;
  protocol::SampleAssembler<double> joint_position_rx_;
  protocol::SampleAssembler<double> arm_joint_position_rx_;  // an arm node's, when the controller's arm is bus-only
  protocol::SampleAssembler<double> joint_velocity_rx_;
  protocol::SampleAssembler<double> counters_rx_;
  protocol::SampleAssembler<double> announce_rx_;
  ControllerTelemetry telemetry_;
};

}  // namespace vservo
