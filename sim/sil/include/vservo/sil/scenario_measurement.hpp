// The host's measurement of a scenario, as a real host would run it on the simulated camera's
// frames: dense moments of the image or discrete moments of the tracked points (in the tracker's
// possibly wrong camera model), or the pose of the 3D model from the edge tracker, started at the
// operator's initial pose (the true one, off by the scenario's initialisation error).
#pragma once

#include <cstddef>
#include <memory>

#include "vservo/measurement/measurement.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/tracker/cao_model.hpp"

namespace vservo::sil {

// The measurement of the servo images; `point_count`: the size of a points measurement's set.
std::unique_ptr<measurement::Measurement> scenario_measurement(const Scenario& scenario, std::size_t point_count);
// The measurement of the desired images, which teach the reference: the same as the servo's, but a
// pose tracker starts at the desired pose.
std::unique_ptr<measurement::Measurement> reference_measurement(const Scenario& scenario, std::size_t point_count);

// The .cao model of a pose scenario's object: what the tracker knows of what the renderer draws.
tracker::CaoModel scenario_cao_model(const Scenario& scenario);

}  // namespace vservo::sil
