// The supervisor state machine, transition by transition: motion only after enable, faults latched
// with their first cause until cleared, convergence after N steps below the threshold with a
// hysteresis to leave it.
#include <catch2/catch.hpp>

#include "vservo/core/supervisor.hpp"

using namespace vservo;

TEST_CASE("supervisor_starts_idle_without_motion") {
  Supervisor s;
  CHECK(s.state() == SupervisorState::idle);
  CHECK_FALSE(s.motion_allowed());
  CHECK(s.fault() == FaultCode::none);
}

TEST_CASE("supervisor_enable_allows_motion_and_disable_stops_it") {
  Supervisor s;
  REQUIRE(s.enable());
  CHECK(s.state() == SupervisorState::servoing);
  CHECK(s.motion_allowed());
  CHECK_FALSE(s.enable());  // already servoing
  s.disable();
  CHECK(s.state() == SupervisorState::idle);
}

TEST_CASE("supervisor_fault_is_latched_with_its_first_cause") {
  Supervisor s;
  s.enable();
  s.raise(FaultCode::stale_measurement);
  s.raise(FaultCode::joint_limit);
  CHECK(s.state() == SupervisorState::fault);
  CHECK(s.fault() == FaultCode::stale_measurement);
  CHECK_FALSE(s.motion_allowed());
  CHECK_FALSE(s.enable());
  s.disable();  // a fault is not left by disabling
  CHECK(s.state() == SupervisorState::fault);
  REQUIRE(s.clear_fault());
  CHECK(s.state() == SupervisorState::idle);
  CHECK(s.fault() == FaultCode::none);
  CHECK_FALSE(s.clear_fault());
  s.raise(FaultCode::none);  // not a fault
  CHECK(s.state() == SupervisorState::idle);
}

TEST_CASE("supervisor_converges_after_n_steps_below_threshold_and_leaves_with_hysteresis") {
  Supervisor s;
  s.enable();
  for (int k = 0; k < 4; ++k) s.observe_error(0.5, 1.0, 5);
  CHECK(s.state() == SupervisorState::servoing);
  s.observe_error(1.5, 1.0, 5);  // resets the count
  for (int k = 0; k < 4; ++k) s.observe_error(0.5, 1.0, 5);
  CHECK(s.state() == SupervisorState::servoing);
  s.observe_error(0.5, 1.0, 5);
  CHECK(s.state() == SupervisorState::converged);
  CHECK(s.motion_allowed());
  s.observe_error(1.5, 1.0, 5);  // above threshold, below 2× threshold: stays converged
  CHECK(s.state() == SupervisorState::converged);
  s.observe_error(2.5, 1.0, 5);
  CHECK(s.state() == SupervisorState::servoing);
  s.disable();
  s.observe_error(0.0, 1.0, 1);  // no convergence without motion
  CHECK(s.state() == SupervisorState::idle);
}
