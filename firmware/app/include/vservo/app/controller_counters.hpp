// What the controller counts: every rejected frame by kind (protocol::ReceiveCounters, over all
// identifiers), and the application's own events. Published as FaultCounters once a second.
#pragma once

#include <cstdint>

#include "vservo/protocol/sample_assembler.hpp"

namespace vservo::app {

struct ControllerCounters {
  protocol::ReceiveCounters rx;
  std::uint32_t steps = 0;
  std::uint32_t measurements = 0;        // complete, valid measurement samples of the active mode
  std::uint32_t stale_measurements = 0;  // watchdog expiries
  std::uint32_t commands_refused = 0;    // commands or settings rejected (bad value, wrong state)
  std::uint32_t send_failures = 0;
  std::uint32_t sessions_started = 0;  // the boot's session and every request granted
  std::uint32_t standstill_violations = 0;  // stops after which the arm went on moving
  // Pose servo with feed-forward: restarts of ê_t for a missing measurement, and estimates bounded.
  std::uint32_t error_rate_restarts = 0;
  std::uint32_t error_rate_clamps = 0;
};

}  // namespace vservo::app
