#include "vservo/sim/planar/planar_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "coverage_accumulator.hpp"
#include "object_outline.hpp"
#include "ring_clipping.hpp"

namespace vservo::sim {

using planar_detail::CoverageAccumulator;
using planar_detail::Ring;

struct PlanarRenderer::Layer {
  cv::Rect box;                                       // the pixels the object may cover (empty: none)
  cv::Mat1d coverage;                                 // box-sized
  cv::Mat1d radiance;                                 // box-sized, textured objects only: the sampled texture
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the plane n · X = distance, camera frame
  double distance = 0.0;
  double grey = 0.0;
  double projected_area = 0.0;
  double in_image_area = 0.0;
  bool crosses_near_plane = false;
  bool edge_on = false;

  double at(int v, int u) const {
    const int r = v - box.y;
    const int c = u - box.x;
    return r >= 0 && c >= 0 && r < box.height && c < box.width ? coverage(r, c) : 0.0;
  }
  // The object's grey level seen at pixel (u, v) of the box (where it covers the pixel).
  double grey_at(int v, int u) const { return radiance.empty() ? grey : radiance(v - box.y, u - box.x); }
};

namespace {

constexpr double kNearPlane = 1e-4;        // metres: nearer points are behind the camera for us
constexpr double kEdgeOnDistance = 1e-12;  // metres: |n · t| below this, the plane holds the centre
constexpr double kChordTolerance = 1e-4;   // px, distance of a distorted edge from its chord
constexpr double kMaxChord = 32.0;         // px: longer chords are split even if straight at their middle
constexpr int kMaxSubdivision = 24;        // halvings of one edge, bounding the work
constexpr double kFieldMargin = 1.3;       // the valid field: the image's, its half-spans × 1.3

// The distortion must map the (enlarged) field of view one-to-one: a radial factor whose
// derivative d(r k(r))/dr = 1 + 3 k1 r² + 5 k2 r⁴ + 7 k3 r⁶ stays positive, and a Jacobian of
// positive determinant on a grid over the field (tangential terms included).
void check_invertible(const SimCamera& camera, const std::array<double, 4>& box) {
  const double k1 = camera.distortion[0];
  const double k2 = camera.distortion[1];
  const double k3 = camera.distortion[4];
  const double r_max = std::hypot(std::max(-box[0], box[1]), std::max(-box[2], box[3]));
  constexpr int kSteps = 64;
  for (int k = 1; k <= 4 * kSteps; ++k) {
    const double r2 = std::pow(r_max * k / (4 * kSteps), 2);
    if (!(1.0 + r2 * (3.0 * k1 + r2 * (5.0 * k2 + r2 * 7.0 * k3)) > 0.0)) {
      throw std::invalid_argument("SimCamera.distortion folds back within the field of view (radius " +
                                  std::to_string(std::sqrt(r2)) + " in normalised coordinates)");
    }
  }
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      const Eigen::Vector2d n(box[0] + (box[1] - box[0]) * i / kSteps, box[2] + (box[3] - box[2]) * j / kSteps);
      if (!(camera.distort_jacobian(n).determinant() > 0.0)) {
        throw std::invalid_argument("SimCamera.distortion is not invertible within the field of view");
      }
    }
  }
}

// The bounding box of the undistorted image border, enlarged kFieldMargin times about its centre.
std::array<double, 4> field_box(const SimCamera& camera) {
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -x_min;
  double y_min = x_min;
  double y_max = -x_min;
  const auto include = [&](double u, double v) {
    const Eigen::Vector3d r = camera.ray(u, v);
    const Eigen::Vector2d back = camera.project(r);
    if (!((back - Eigen::Vector2d(u, v)).norm() < 1e-6)) {
      throw std::invalid_argument("SimCamera.distortion cannot be inverted at the image border");
    }
    x_min = std::min(x_min, r.x());
    x_max = std::max(x_max, r.x());
    y_min = std::min(y_min, r.y());
    y_max = std::max(y_max, r.y());
  };
  const double left = -0.5;
  const double right = camera.width - 0.5;
  const double top = -0.5;
  const double bottom = camera.height - 0.5;
  constexpr int kSamples = 128;
  for (int k = 0; k <= kSamples; ++k) {
    const double u = left + (right - left) * k / kSamples;
    const double v = top + (bottom - top) * k / kSamples;
    include(u, top);
    include(u, bottom);
    include(left, v);
    include(right, v);
  }
  const double cx = 0.5 * (x_min + x_max);
  const double hx = 0.5 * (x_max - x_min) * kFieldMargin;
  const double cy = 0.5 * (y_min + y_max);
  const double hy = 0.5 * (y_max - y_min) * kFieldMargin;
  return {cx - hx, cx + hx, cy - hy, cy + hy};
}

// Pixel (u, v) → accumulator coordinates (u + ½, v + ½).
Eigen::Vector2d to_cells(const SimCamera& camera, const Eigen::Vector2d& distorted) {
  return {camera.u0 + camera.px * distorted.x() + 0.5, camera.v0 + camera.py * distorted.y() + 0.5};
}

void refine_edge(const SimCamera& camera, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& pa,
                 const Eigen::Vector2d& pb, int depth, Ring& out) {
  if (depth >= kMaxSubdivision) return;
  const Eigen::Vector2d m = 0.5 * (a + b);
  const Eigen::Vector2d pm = to_cells(camera, camera.distort(m));
  if ((pb - pa).norm() <= kMaxChord && (pm - 0.5 * (pa + pb)).norm() <= kChordTolerance) return;
  refine_edge(camera, a, m, pa, pm, depth + 1, out);
  out.push_back(pm);
  refine_edge(camera, m, b, pm, pb, depth + 1, out);
}

// A ring of normalised coordinates, clipped to the valid field, as a polyline of the distorted
// image in accumulator coordinates.
Ring distorted_ring(const SimCamera& camera, const std::array<double, 4>& box, Ring ring) {
  using planar_detail::clip_ring;
  ring = clip_ring(ring, [&](const Eigen::Vector2d& p) { return p.x() - box[0]; });
  ring = clip_ring(ring, [&](const Eigen::Vector2d& p) { return box[1] - p.x(); });
  ring = clip_ring(ring, [&](const Eigen::Vector2d& p) { return p.y() - box[2]; });
  ring = clip_ring(ring, [&](const Eigen::Vector2d& p) { return box[3] - p.y(); });
  Ring out;
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = ring[k];
    const Eigen::Vector2d& b = ring[k + 1 == n ? 0 : k + 1];
    const Eigen::Vector2d pa = to_cells(camera, camera.distort(a));
    out.push_back(pa);
    refine_edge(camera, a, b, pa, to_cells(camera, camera.distort(b)), 0, out);
  }
  return out;
}

Ring clip_to_image(Ring ring, int width, int height) {
  using planar_detail::clip_ring;
  const double w = width;
  const double h = height;
  ring = clip_ring(ring, [](const Eigen::Vector2d& p) { return p.x(); });
  ring = clip_ring(ring, [w](const Eigen::Vector2d& p) { return w - p.x(); });
  ring = clip_ring(ring, [](const Eigen::Vector2d& p) { return p.y(); });
  return clip_ring(ring, [h](const Eigen::Vector2d& p) { return h - p.y(); });
}

void require_finite(const Pose<double>& pose) {
  if (!pose.matrix().allFinite()) throw std::invalid_argument("PlanarRenderer: camera_M_object must be finite");
}

// SplitMix64 (Steele, Lea & Flood 2014): decorrelates consecutive seeds and frame indices.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}


// Bilinear interpolation between texel centres, continuous texel coordinates (column, row) with
// texel centres at integers, clamped to the image (its border texels extend outwards).
double sample_bilinear(const cv::Mat1b& image, double column, double row) {
  const double c = std::clamp(column, 0.0, image.cols - 1.0);
  const double r = std::clamp(row, 0.0, image.rows - 1.0);
  const int c0 = std::min(static_cast<int>(c), image.cols - 1);
  const int r0 = std::min(static_cast<int>(r), image.rows - 1);
  const int c1 = std::min(c0 + 1, image.cols - 1);
  const int r1 = std::min(r0 + 1, image.rows - 1);
  const double fc = c - c0;
  const double fr = r - r0;
  const double top = (1.0 - fc) * image(r0, c0) + fc * image(r0, c1);
  const double bottom = (1.0 - fc) * image(r1, c0) + fc * image(r1, c1);
  return (1.0 - fr) * top + fr * bottom;
}

// The point of the object plane (object frame, z = 0) that pixel (u, v)'s centre ray meets, or
// nothing when the ray meets it behind the camera or not at all.
bool plane_point(const SimCamera& camera, const Pose<double>& cMo, const Eigen::Vector3d& normal, double distance,
                 double u, double v, Eigen::Vector2d& out) {
  const Eigen::Vector3d ray = camera.ray(u, v);
  const double along = normal.dot(ray);
  if (!(std::abs(along) > 0.0)) return false;
  const double depth = distance / along;
  if (!(depth > 0.0)) return false;
  const Eigen::Vector3d in_object = cMo.linear().transpose() * (depth * ray - cMo.translation());
  out = in_object.head<2>();
  return true;
}

// The texture as the pixels see it: sampled at the pixel centre's point of the plane, from the
// level of a Gaussian pyramid (cv::pyrDown) whose texels are about one pixel where the box's
// centre is seen, so that a minified texture is averaged rather than aliased (mip-mapping,
// Williams 1983). pyrDown's texel i of a level is centred on texel 2i of the level below, so
// continuous texel coordinates scale by 2^-level.
cv::Mat1d sample_texture(const SimCamera& camera, const Pose<double>& cMo, const Eigen::Vector3d& normal,
                         double distance, const PlanarTexture& texture, double fallback, const cv::Rect& box,
                         const cv::Mat1d& coverage) {
  cv::Mat1d radiance(box.size(), fallback);
  const double cu = box.x + 0.5 * (box.width - 1);
  const double cv_ = box.y + 0.5 * (box.height - 1);
  Eigen::Vector2d centre;
  Eigen::Vector2d right;
  Eigen::Vector2d below;
  int level = 0;
  // A pixel the outline covers only in part may have its centre just outside the texture: within
  // a pixel's footprint (in texels) of it, the texture's border is extended so that the object's
  // edge shows the texture, not `fallback`; farther out (an outline larger than the texture) it
  // is `fallback`.
  double band = 1.0;
  if (plane_point(camera, cMo, normal, distance, cu, cv_, centre) &&
      plane_point(camera, cMo, normal, distance, cu + 1.0, cv_, right) &&
      plane_point(camera, cMo, normal, distance, cu, cv_ + 1.0, below)) {
    const double footprint = std::max((right - centre).norm(), (below - centre).norm()) / texture.texel_size;
    constexpr int kMaxLevel = 8;
    if (footprint > 1.0) level = std::min(kMaxLevel, static_cast<int>(std::floor(std::log2(footprint))));
    band = std::max(1.0, footprint);
  }
  cv::Mat1b image = texture.image;
  int levels_down = 0;
  for (; levels_down < level && image.cols > 1 && image.rows > 1; ++levels_down) {
    cv::Mat1b smaller;
    cv::pyrDown(image, smaller);
    image = smaller;
  }
  const double scale = std::ldexp(1.0, -levels_down);
  for (int r = 0; r < box.height; ++r) {
    for (int c = 0; c < box.width; ++c) {
      if (!(coverage(r, c) > 0.0)) continue;
      Eigen::Vector2d p;
      if (!plane_point(camera, cMo, normal, distance, box.x + c, box.y + r, p)) continue;
      const Eigen::Vector2d texel = (p - texture.origin) / texture.texel_size - Eigen::Vector2d::Constant(0.5);
      // The texture's extent (grown by the band) is tested at level 0.
      const double lo = -0.5 - band;
      if (!(texel.x() >= lo && texel.y() >= lo && texel.x() <= texture.image.cols - 0.5 + band &&
            texel.y() <= texture.image.rows - 0.5 + band)) {
        continue;
      }
      radiance(r, c) = sample_bilinear(image, texel.x() * scale, texel.y() * scale);
    }
  }
  return radiance;
}

}  // namespace

PlanarRenderer::PlanarRenderer(const SimCamera& camera) : camera_(camera) {
  camera_.validate();
  if (camera_.has_distortion()) {
    valid_box_ = field_box(camera_);
    check_invertible(camera_, valid_box_);
  }
}

PlanarRenderer::Layer PlanarRenderer::rasterize(const PlanarObject& object, const Pose<double>& cMo) const {
  Layer layer;
  layer.grey = object.grey;
  layer.normal = cMo.linear().col(2);
  layer.distance = layer.normal.dot(cMo.translation());
  if (std::abs(layer.distance) <= kEdgeOnDistance) {
    layer.edge_on = true;
    return layer;
  }
  // The plane-to-image homography [r1 r2 t] has determinant t · r3 = n · t: the image of the object
  // is mirrored when the camera sees the plane's back.
  const double orientation = layer.distance > 0.0 ? 1.0 : -1.0;
  std::vector<Ring> visible_rings;
  for (const Ring& ring : planar_detail::object_rings(object)) {
    std::vector<Eigen::Vector3d> in_camera;
    in_camera.reserve(ring.size());
    for (const Eigen::Vector2d& p : ring) {
      in_camera.push_back(cMo * Eigen::Vector3d(p.x(), p.y(), 0.0));
      if (in_camera.back().z() < kNearPlane) layer.crosses_near_plane = true;
    }
    in_camera = planar_detail::clip_ring(in_camera, [](const Eigen::Vector3d& c) { return c.z() - kNearPlane; });
    Ring normalised;
    for (const Eigen::Vector3d& c : in_camera) normalised.emplace_back(c.x() / c.z(), c.y() / c.z());
    Ring cells;
    if (camera_.has_distortion()) {
      cells = distorted_ring(camera_, valid_box_, std::move(normalised));
    } else {
      for (const Eigen::Vector2d& n : normalised) cells.push_back(to_cells(camera_, n));
    }
    if (cells.size() < 3) continue;
    layer.projected_area += orientation * planar_detail::signed_area(cells);
    Ring visible = clip_to_image(std::move(cells), camera_.width, camera_.height);
    if (visible.empty()) continue;
    layer.in_image_area += orientation * planar_detail::signed_area(visible);
    visible_rings.push_back(std::move(visible));
  }
  layer.projected_area = std::max(0.0, layer.projected_area);
  layer.in_image_area = std::max(0.0, layer.in_image_area);
  if (visible_rings.empty()) return layer;
  // Accumulate over the rings' bounding box only: the work and memory follow the object's size.
  Eigen::Vector2d lo = visible_rings.front().front();
  Eigen::Vector2d hi = lo;
  for (const Ring& ring : visible_rings) {
    for (const Eigen::Vector2d& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const int x0 = std::clamp(static_cast<int>(std::floor(lo.x())), 0, camera_.width - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor(lo.y())), 0, camera_.height - 1);
  const int x1 = std::clamp(static_cast<int>(std::ceil(hi.x())), x0 + 1, camera_.width);
  const int y1 = std::clamp(static_cast<int>(std::ceil(hi.y())), y0 + 1, camera_.height);
  layer.box = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  CoverageAccumulator accumulator(layer.box.width, layer.box.height);
  const Eigen::Vector2d shift(x0, y0);
  for (Ring& ring : visible_rings) {
    for (Eigen::Vector2d& p : ring) p -= shift;
    accumulator.add_ring(ring, orientation);
  }
  layer.coverage = accumulator.finish();
  if (!object.texture.empty()) {
    layer.radiance = sample_texture(camera_, cMo, layer.normal, layer.distance, object.texture, object.grey, layer.box,
                                    layer.coverage);
  }
  return layer;
}

cv::Mat1d PlanarRenderer::coverage(const PlanarObject& object, const Pose<double>& camera_M_object) const {
  object.validate();
  require_finite(camera_M_object);
  const Layer layer = rasterize(object, camera_M_object);
  cv::Mat1d full(camera_.height, camera_.width, 0.0);
  if (!layer.box.empty()) layer.coverage.copyTo(full(layer.box));
  return full;
}

cv::Mat1d PlanarRenderer::composite(const PlanarScene& scene, const Pose<double>& camera_M_object, cv::Rect& box,
                                    RenderStats* stats) const {
  scene.validate();
  require_finite(camera_M_object);
  std::vector<Layer> layers;
  layers.push_back(rasterize(scene.object, camera_M_object));
  for (const PlacedObject& other : scene.others) {
    layers.push_back(rasterize(other.object, camera_M_object * other.object_M_this));
  }
  box = cv::Rect();
  for (const Layer& layer : layers) box |= layer.box;
  const double bg = scene.background;
  cv::Mat1d image(box.height, box.width, bg);
  double visible = 0.0;
  if (layers.size() == 1) {
    if (!box.empty()) {
      if (layers[0].radiance.empty()) {
        const double span = layers[0].grey - bg;
        image += span * layers[0].coverage;
      } else {
        // Coverage as opacity over the background, the texture's grey where the object is.
        image += (layers[0].radiance - bg).mul(layers[0].coverage);
      }
      visible = cv::sum(layers[0].coverage)[0];
    }
  } else {
    struct Hit {
      double depth, cover, grey;
      bool main;
    };
    std::vector<Hit> hits;
    for (int r = 0; r < image.rows; ++r) {
      double* out = image[r];
      const int v = r + box.y;
      for (int c = 0; c < image.cols; ++c) {
        const int u = c + box.x;
        hits.clear();
        for (std::size_t k = 0; k < layers.size(); ++k) {
          const double cover = layers[k].at(v, u);
          if (cover > 0.0) hits.push_back({0.0, cover, layers[k].grey_at(v, u), k == 0});
        }
        if (hits.empty()) continue;
        if (hits.size() > 1) {
          // Depth along the pixel centre's ray: Z = d / (n · ray); a plane the ray meets behind the
          // camera (or never) is drawn last.
          const Eigen::Vector3d ray = camera_.ray(u, v);
          std::size_t h = 0;
          for (const Layer& layer : layers) {
            if (!(layer.at(v, u) > 0.0)) continue;
            const double z = layer.distance / layer.normal.dot(ray);
            hits[h++].depth = z > 0.0 ? z : std::numeric_limits<double>::infinity();
          }
          std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.depth < b.depth; });
        }
        double value = 0.0;
        double transmitted = 1.0;
        for (const Hit& hit : hits) {
          value += transmitted * hit.cover * hit.grey;
          if (hit.main) visible += transmitted * hit.cover;
          transmitted *= 1.0 - hit.cover;
        }
        out[c] = value + transmitted * bg;
      }
    }
  }
  if (stats != nullptr) {
    const Layer& main = layers.front();
    *stats = RenderStats{};
    stats->projected_area = main.projected_area;
    stats->in_image_area = main.in_image_area;
    stats->visible_area = visible;
    stats->object_pixel_fraction = visible / (static_cast<double>(camera_.width) * camera_.height);
    stats->outside_fraction =
        main.projected_area > 0.0 ? std::clamp(1.0 - main.in_image_area / main.projected_area, 0.0, 1.0) : 0.0;
    stats->crosses_near_plane = main.crosses_near_plane;
    stats->edge_on = main.edge_on;
  }
  return image;
}

cv::Mat1d PlanarRenderer::render_radiance(const PlanarScene& scene, const Pose<double>& camera_M_object,
                                          RenderStats* stats) const {
  cv::Rect box;
  const cv::Mat1d part = composite(scene, camera_M_object, box, stats);
  cv::Mat1d image(camera_.height, camera_.width, scene.background);
  if (!box.empty()) part.copyTo(image(box));
  return image;
}

cv::Mat1b PlanarRenderer::render(const PlanarScene& scene, const Pose<double>& camera_M_object,
                                 std::uint64_t frame_index, RenderStats* stats) const {
  cv::Rect box;
  const cv::Mat1d part = composite(scene, camera_M_object, box, stats);
  const auto light = [&](double value) { return scene.gain * value + scene.offset; };
  cv::Mat1b image(camera_.height, camera_.width, cv::saturate_cast<unsigned char>(light(scene.background)));
  cv::Mat1f noise;
  if (scene.noise_sigma > 0.0) {
    noise.create(camera_.height, camera_.width);
    cv::RNG rng(mix(mix(scene.noise_seed) ^ frame_index) | 1U);  // cv::RNG treats a zero state specially
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noise_sigma);
  }
  const double lit_background = light(scene.background);
  for (int v = 0; v < image.rows; ++v) {
    const bool in_rows = v >= box.y && v < box.y + box.height;
    if (noise.empty() && !in_rows) continue;  // already the lit background
    unsigned char* out = image[v];
    const float* n = noise.empty() ? nullptr : noise[v];
    const double* in = in_rows ? part[v - box.y] : nullptr;
    for (int u = 0; u < image.cols; ++u) {
      const bool inside = in != nullptr && u >= box.x && u < box.x + box.width;
      const double value = inside ? light(in[u - box.x]) : lit_background;
      out[u] = cv::saturate_cast<unsigned char>(n != nullptr ? value + n[u] : value);
    }
  }
  return image;
}

}  // namespace vservo::sim
