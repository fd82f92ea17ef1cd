// What a received frame means to a controller stepping in lockstep (simulated time moving one
// control period per tracker image): the frame that completes a measurement ends the period, a
// command must be acted on at once, and every other frame waits for the next step. The tracker
// ends every image with its TrackingStatus frame (after the MomentSample or ObjectPose frames).
// The CRC is checked first: a corrupted or injected frame never makes the simulated world move.
// Both lockstep controllers decide by this one rule: vs-controller's LockstepBus and the
// Cortex-M lockstep image's.
#pragma once

#include <cstdint>

#include "vservo/protocol/bit_field.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/stop_frame.hpp"

namespace vservo::protocol {

enum class StepTrigger : std::uint8_t { none, measurement, command };

namespace step_trigger_detail {

// Whether `frame` is the last frame (the authenticator) of a sample of `message_index`; the frame
// index of a multiplexed message is its signal 2 (catalogue convention).
constexpr bool completes(MessageIndex message_index, const CanFrame& frame) {
  const MessageSpec& spec = message(message_index);
  const SignalSpec& index = spec.signals[2];
  return frame.id == spec.id &&
         read_bits(frame.data, index.start, index.length) == static_cast<std::uint64_t>(spec.authenticator_frame());
}

}  // namespace step_trigger_detail

// A sample's last frame completes it, so that the step sees it whole; a stop steps at its first
// frame too, since the controller honours that frame alone. An arm node's join request is a
// command too: the node takes a session only from an announce echoing its newest nonce and asks
// again after 200 ms of its own clock, so an answer held until the next image (or the tracker's
// next repetition of its settings, 2 s) would always echo a nonce it had given up.
constexpr StepTrigger trigger_of(const CanFrame& frame) {
  if (!frame_crc_ok(frame)) return StepTrigger::none;
  if (step_trigger_detail::completes(kTrackingStatus, frame)) return StepTrigger::measurement;
  if (step_trigger_detail::completes(kControllerCommand, frame) ||
      step_trigger_detail::completes(kSessionRequest, frame) ||
      step_trigger_detail::completes(kArmJoinRequest, frame) || is_stop_frame(frame)) {
    return StepTrigger::command;
  }
  return StepTrigger::none;
}

}  // namespace vservo::protocol
