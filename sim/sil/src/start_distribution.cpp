#include "vservo/sil/start_distribution.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vservo::sil {

namespace {

constexpr double kDegree = M_PI / 180.0;

// SplitMix64 (Steele, Lea & Flood 2014): a portable stream, the same draws on every standard
// library (std::uniform_real_distribution's algorithm is the library's own).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31U);
  }
  // Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

CameraStart draw_once(SplitMix64& rng, const StartDistribution& d, int index) {
  CameraStart s;
  s.index = index;
  const double r = d.look_at_radius * std::sqrt(rng.uniform());
  const double beta = 2.0 * M_PI * rng.uniform();
  s.look_at = Eigen::Vector2d(r * std::cos(beta), r * std::sin(beta));
  s.tilt_deg = rng.uniform(0.0, d.tilt_max_deg);
  s.azimuth_deg = rng.uniform(0.0, 360.0);
  s.roll_deg = rng.uniform(-d.roll_max_deg, d.roll_max_deg);
  s.distance = rng.uniform(d.distance_min, d.distance_max);
  s.cMo = camera_start_pose(s.tilt_deg, s.azimuth_deg, s.roll_deg, s.distance, s.look_at);
  return s;
}

}  // namespace

Pose<double> camera_start_pose(double tilt_deg, double azimuth_deg, double roll_deg, double distance,
                               const Eigen::Vector2d& look_at) {
  const double tau = tilt_deg * kDegree;
  const double phi = azimuth_deg * kDegree;
  const Eigen::Vector3d axis(std::sin(tau) * std::cos(phi), std::sin(tau) * std::sin(phi), std::cos(tau));
  const Eigen::Matrix3d minimal = rotation_exp<double>(tau * Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0));
  const Eigen::Matrix3d roll = rotation_exp<double>(Eigen::Vector3d(0.0, 0.0, roll_deg * kDegree));
  const Eigen::Matrix3d oRc = minimal * roll;
  const Eigen::Vector3d oC = Eigen::Vector3d(look_at.x(), look_at.y(), 0.0) - distance * axis;
  Pose<double> cMo = Pose<double>::Identity();
  cMo.linear() = oRc.transpose();
  cMo.translation() = -oRc.transpose() * oC;
  return cMo;
}

CameraStart draw_start(const ObjectInView& in_view, const StartDistribution& distribution, std::uint64_t seed,
                       int index) {
  // One stream per (seed, start): start k does not depend on how many draws the others rejected.
  SplitMix64 rng(SplitMix64(seed).next() ^ (std::uint64_t{static_cast<unsigned>(index)} * 0xd1b54a32d192ed03ULL));
  for (int k = 0; k < distribution.max_draws; ++k) {
    CameraStart s = draw_once(rng, distribution, index);
    if (in_view(s.cMo, distribution.margin_px)) {
      s.rejected = k;
      return s;
    }
  }
  throw std::runtime_error("start " + std::to_string(index) + ": no draw of " + std::to_string(distribution.max_draws) +
                           " shows the whole object in the image; narrow the distribution");
}

}  // namespace vservo::sil
