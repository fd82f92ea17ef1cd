#include "vservo/sil/simulated_camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "vservo/host/file_next_to.hpp"
#include "vservo/sim/planar_shapes.hpp"

namespace vservo::sil {

namespace {

constexpr double kDegree = M_PI / 180.0;

// The occluder rectangle as its own planar object, placed in the object's frame.
sim::PlacedObject make_occluder(const OccluderSpec& spec) {
  sim::PlacedObject placed;
  placed.object = sim::rectangle_object(spec.width, spec.height_extent);
  placed.object.grey = spec.grey;
  Pose<double> oMx = Pose<double>::Identity();
  oMx.translation() = spec.centre;
  // The object's z axis points away from the camera of a fronto-parallel view, so "above the
  // plane, toward the camera" is −z in the object frame.
  oMx.translation().z() = -spec.centre.z();
  oMx.linear() = rotation_exp<double>(Eigen::Vector3d(0.0, 0.0, spec.angle_deg * kDegree));
  placed.object_M_this = oMx;
  return placed;
}

// The texture of `spec` over the object's bounding box (blobs, checkerboard: every point of the
// object shows texture) or centred on its origin (an image file, at its own size).
sim::PlanarTexture make_texture(const TextureSpec& spec, const sim::PlanarObject& object, const std::string& scenario_file) {
  if (spec.pattern == TexturePattern::none) return {};
  if (spec.pattern == TexturePattern::image) {
    const std::string path = file_next_to(spec.file, scenario_file);
    try {
      return sim::load_texture(path, spec.texel_size);
    } catch (const std::invalid_argument&) {
      throw std::runtime_error(scenario_file + ": object.texture.file: cannot read " + path);
    }
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY);
  Eigen::Vector2d hi = -lo;
  for (const auto& ring : object.polygons) {
    for (const Eigen::Vector2d& v : ring) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const Eigen::Vector2d size = hi - lo;
  sim::PlanarTexture texture;
  if (spec.pattern == TexturePattern::checkerboard) {
    const int nx = static_cast<int>(std::ceil(size.x() / spec.square_size));
    const int ny = static_cast<int>(std::ceil(size.y() / spec.square_size));
    texture = sim::checkerboard_texture(std::max(nx, 1), std::max(ny, 1), spec.square_size);
  } else {
    const int nx = static_cast<int>(std::ceil(size.x() / spec.texel_size));
    const int ny = static_cast<int>(std::ceil(size.y() / spec.texel_size));
    texture = sim::random_blob_texture(std::max(nx, 1), std::max(ny, 1), spec.texel_size, spec.seed);
  }
  texture.origin = lo;
  return texture;
}

bool occluder_active(const OccluderSpec& spec, int iteration) {
  return iteration >= spec.from_iteration && (spec.to_iteration < 0 || iteration <= spec.to_iteration);
}

}  // namespace

sim::SimCamera sim_camera(const CameraIntrinsics& camera) {
  sim::SimCamera c;
  c.px = camera.px;
  c.py = camera.py;
  c.u0 = camera.u0;
  c.v0 = camera.v0;
  c.width = camera.width;
  c.height = camera.height;
  for (std::size_t k = 0; k < camera.distortion.size() && k < c.distortion.size(); ++k) {
    c.distortion[k] = camera.distortion[k];
  }
  return c;
}

sim::PlanarObject make_object(const ObjectSpec& spec, const std::string& scenario_file) {
  sim::PlanarObject object;
  switch (spec.shape) {
    case ShapeKind::complex: object = sim::polygon_object(sim::complex_shape()); break;
    case ShapeKind::rectangle: object = sim::rectangle_object(spec.width, spec.height); break;
    case ShapeKind::ellipse: object = sim::ellipse_object(spec.semi_axis_a, spec.semi_axis_b, 256); break;
    case ShapeKind::polygon: object = sim::polygon_object(spec.vertices); break;
    case ShapeKind::bitmap: {
      const std::string path = file_next_to(spec.bitmap_file, scenario_file);
      const cv::Mat1b bitmap = cv::imread(path, cv::IMREAD_GRAYSCALE);
      if (bitmap.empty()) throw std::runtime_error(scenario_file + ": object.bitmap_file: cannot read " + path);
      object = sim::bitmap_object(bitmap, spec.bitmap_pixel_size);
      break;
    }
  }
  object.grey = spec.grey;
  return object;
}

SimulatedCamera::SimulatedCamera(const Scenario& scenario, CameraPoseProvider pose)
    : scenario_(&scenario),
      pose_(std::move(pose)),
      points_(scenario.points.points),
      renderer_(sim_camera(scenario.camera)),
      rng_(scenario.seed) {
  scene_.object = make_object(scenario.object, scenario.source);
  scene_.object.texture = make_texture(scenario.object.texture, scene_.object, scenario.source);
  scene_.background = scenario.background;
  scene_.noise_sigma = scenario.noise_sigma;
  scene_.noise_seed = scenario.seed;
  if (points_.empty() && !scene_.object.polygons.empty()) points_ = scene_.object.polygons.front();
}

std::string SimulatedCamera::description() const {
  return scenario_->measurement == MeasurementKind::points ? "the simulated point tracker" : "the simulated camera";
}

sim::PlanarScene SimulatedCamera::scene_at(int iteration) const {
  sim::PlanarScene scene = scene_;
  const LightingPhase& light = iteration < 0 ? scenario_->desired_lighting : scenario_->lighting_at(iteration);
  scene.gain = light.gain;
  scene.offset = light.offset;
  if (iteration >= 0) {
    for (const OccluderSpec& o : scenario_->occluders) {
      if (occluder_active(o, iteration)) scene.others.push_back(make_occluder(o));
    }
  }
  return scene;
}

cv::Mat1b SimulatedCamera::render(const Pose<double>& cMo, int iteration, sim::RenderStats* stats) const {
  // Every image has its own noise: iteration k is frame k + 1, desired image j (iteration −1 − j)
  // frame 2³² + j.
  const std::uint64_t frame = iteration >= 0 ? static_cast<std::uint64_t>(iteration) + 1U
                                             : (std::uint64_t{1} << 32U) + static_cast<std::uint64_t>(-1 - iteration);
  return renderer_.render(scene_at(iteration), cMo, frame, stats);
}

bool SimulatedCamera::next(source::Frame& frame) {
  if (!pose_) throw std::logic_error("SimulatedCamera::next: no camera pose provider");
  frame = frame_at(pose_(), iteration_);
  frame.index = iteration_++;
  return true;
}

source::Frame SimulatedCamera::frame_at(const Pose<double>& cMo, int iteration) {
  source::Frame f;
  f.index = iteration;
  f.true_cMo = cMo;
  if (scenario_->measurement != MeasurementKind::points) {
    sim::RenderStats stats;
    f.image = render(cMo, iteration, &stats);
    f.visible_fraction = stats.projected_area > 0.0 ? stats.visible_area / stats.projected_area : 0.0;
  } else {
    double visible = 0.0;
    f.points = tracked_points(cMo, visible);
    f.visible_fraction = visible;
  }
  return f;
}

std::vector<cv::Point2d> SimulatedCamera::tracked_points(const Pose<double>& cMo, double& visible_fraction) {
  const sim::SimCamera camera = sim_camera(scenario_->camera);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<cv::Point2d> pixels;
  for (const Eigen::Vector2d& p : points_) {
    const Eigen::Vector3d c = cMo * Eigen::Vector3d(p.x(), p.y(), 0.0);
    if (!(c.z() > 0.0)) continue;
    Eigen::Vector2d uv = camera.project(c);
    if (scenario_->points.pixel_noise > 0.0) {
      uv += scenario_->points.pixel_noise * Eigen::Vector2d(noise(rng_), noise(rng_));
    }
    const bool inside = uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() < camera.width - 0.5 && uv.y() < camera.height - 0.5;
    if (inside) pixels.emplace_back(uv.x(), uv.y());
  }
  visible_fraction = points_.empty() ? 0.0 : static_cast<double>(pixels.size()) / static_cast<double>(points_.size());
  return pixels;
}

std::vector<std::vector<Eigen::Vector3d>> SimulatedCamera::object_outlines() const {
  std::vector<std::vector<Eigen::Vector3d>> outlines;
  for (const auto& polygon : scene_.object.polygons) {
    std::vector<Eigen::Vector3d> outline;
    outline.reserve(polygon.size());
    for (const Eigen::Vector2d& v : polygon) outline.emplace_back(v.x(), v.y(), 0.0);
    outlines.push_back(outline);
  }
  return outlines;
}

}  // namespace vservo::sil
