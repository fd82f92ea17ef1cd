// Closed-loop runs of many scenarios in parallel worker processes: forked after the scenarios are
// read (each worker has its own copy of everything, so runs share no state), worker w running
// scenarios w, w + J, w + 2J, …, each outcome sent back as one line through the worker's pipe.
// A run is deterministic, so the outcomes do not depend on the number of workers.
#pragma once

#include <functional>
#include <vector>

#include "vservo/sil/scenario.hpp"
#include "vservo/sil/start_outcome.hpp"

namespace vservo::sil {

// Called in the parent as each outcome arrives: the run's index and how many have arrived.
using RunProgress = std::function<void(int index, const StartOutcome& outcome, int done)>;

// Outcomes in the order of `scenarios`. A run that throws is an outcome with cause "error" and the
// message. Throws std::runtime_error when a worker cannot be started or dies before reporting all
// its runs.
std::vector<StartOutcome> run_forked(const std::vector<Scenario>& scenarios, const StartTolerance& tolerance,
                                     int jobs, const RunProgress& progress = {});

}  // namespace vservo::sil
