// The supervisor state machine of the controller (docs/safety.md):
//
//   idle ──enable──▶ servoing ──‖e‖ < threshold for N steps──▶ converged
//     ▲                 │  ▲                                       │
//     └────disable──────┘  └──────── ‖e‖ > 2·threshold ────────────┘
//   any ──fault──▶ fault (latched, first cause kept) ──clear──▶ idle
//
// Motion is allowed in servoing and converged only. Converged keeps servoing (it holds the pose
// against disturbances) and only reports that the goal is reached.
#pragma once

#include <cstdint>

#include "vservo/protocol/wire_enums.hpp"

namespace vservo {

using protocol::FaultCode;
using protocol::SupervisorState;

class Supervisor {
 public:
  SupervisorState state() const { return state_; }
  FaultCode fault() const { return fault_; }
  bool motion_allowed() const { return state_ == SupervisorState::servoing || state_ == SupervisorState::converged; }

  // idle → servoing; refused (false, state unchanged) from any other state.
  bool enable() {
    if (state_ != SupervisorState::idle) return false;
    state_ = SupervisorState::servoing;
    converged_steps_ = 0;
    return true;
  }

  // servoing, converged → idle. A fault is not left this way: it must be cleared.
  void disable() {
    if (motion_allowed()) state_ = SupervisorState::idle;
  }

  // Any state → fault. The first cause is kept until cleared: later faults are consequences.
  void raise(FaultCode cause) {
    if (cause == FaultCode::none) return;
    if (state_ != SupervisorState::fault) fault_ = cause;
    state_ = SupervisorState::fault;
  }

  // fault → idle; false in any other state.
  bool clear_fault() {
    if (state_ != SupervisorState::fault) return false;
    state_ = SupervisorState::idle;
    fault_ = FaultCode::none;
    return true;
  }

  // One control step's error norm against the convergence test (threshold, required steps).
  template <typename S>
  void observe_error(S error_norm, S threshold, int required_steps) {
    if (!motion_allowed()) return;
    if (error_norm < threshold) {
      if (converged_steps_ < required_steps) ++converged_steps_;
      if (converged_steps_ >= required_steps) state_ = SupervisorState::converged;
    } else {
      converged_steps_ = 0;
      if (state_ == SupervisorState::converged && error_norm > S(2) * threshold) state_ = SupervisorState::servoing;
    }
  }

 private:
  SupervisorState state_ = SupervisorState::idle;
  FaultCode fault_ = FaultCode::none;
  int converged_steps_ = 0;
};

}  // namespace vservo
