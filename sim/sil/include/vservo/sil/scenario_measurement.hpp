// The host's measurement of a scenario, as a real host would run it on the simulated camera's
// frames: dense moments of the image or discrete moments of the points (projected by the simulated
// camera, or tracked in its images from the desired image's corners; in the tracker's possibly
// wrong camera model), or the pose of the 3D model from the edge tracker, started at the
// operator's initial pose (the true one, off by the scenario's initialisation error).
#pragma once

#include <memory>

#include "vservo/measurement/measurement.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/sil/scenario_camera.hpp"
#include "vservo/tracker/cao_model.hpp"

namespace vservo::sil {

// The measurement of the servo images of `camera` (the scenario's). Tracked points are chosen in
// the camera's first desired image; throws ScenarioError naming the tracked_points section when
// that image gives no usable set.
std::unique_ptr<measurement::Measurement> scenario_measurement(const Scenario& scenario, ScenarioCamera& camera);
// The measurement of the desired images, which teach the reference: the same as the servo's, but a
// pose tracker starts at the desired pose; a point tracker has the servo's points (`servo`, the
// scenario_measurement of the same camera) and a tracker of its own.
std::unique_ptr<measurement::Measurement> reference_measurement(const Scenario& scenario, ScenarioCamera& camera,
                                                                const measurement::Measurement& servo);

// The .cao model of a pose scenario's object: what the tracker knows of what the renderer draws.
tracker::CaoModel scenario_cao_model(const Scenario& scenario);

}  // namespace vservo::sil
