// Exact rendering of a textured model by ray casting: every sample is a pinhole ray through a point
// of the image, intersected with each face plane (inside test on the exactly projected polygon),
// each cylinder side (quadratic) and cap (disc), the nearest hit wins (depth test). Pixels are
// first sampled at their centre; those whose 5×5 neighbourhood sees more than one surface (or a
// model vertex) are edge pixels. An edge pixel crossed by a single straight edge (a projected
// polygon edge or a cylinder limb) is split by that edge's line exactly (its two parts weighted by
// their exact areas, each part's radiance averaged over the samples of a PixelSamplePattern in
// it); any other edge pixel (corners, crossings, the cylinder's rim ellipses) is the average of
// the pattern's samples. So straight edges are exactly area-antialiased and curved ones to
// ~1/34 px, while the inside of surfaces costs one ray per pixel.
// Faces are back-face culled (the models are closed solids); the occluder is two-sided.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/sim/scene/model_appearance.hpp"
#include "vservo/sim/scene/object_model.hpp"
#include "vservo/sim/scene/occluder.hpp"
#include "vservo/sim/scene/pinhole_camera.hpp"
#include "vservo/sim/scene/pixel_sample_pattern.hpp"

namespace vservo::sim::scene {

class RaySurfaces;

struct SceneView {
  const ObjectModel* model = nullptr;
  const ModelAppearance* appearance = nullptr;
  Pose<double> cMo = Pose<double>::Identity();
  const Occluder* occluder = nullptr;  // none when null
  const cv::Mat1f* background = nullptr;  // camera-sized; a uniform 0 when null
};

struct RenderResult {
  cv::Mat1f image;              // grey levels, before lighting and noise
  int object_pixels = 0;        // pixel centres on the object, ignoring the occluder
  int occluded_pixels = 0;      // of those, the ones behind the occluder
  int supersampled_pixels = 0;  // pixels that needed more than the centre ray

  double occluded_fraction() const {
    return object_pixels > 0 ? static_cast<double>(occluded_pixels) / object_pixels : 0.0;
  }
};

class ModelRenderer {
 public:
  explicit ModelRenderer(const PinholeCamera& camera, PixelSamplePattern pattern = default_sample_pattern());

  RenderResult render(const SceneView& view) const;
  // Pixel centres (u, v) that see the object (no occluder) — the object's silhouette.
  std::vector<cv::Point> silhouette(const ObjectModel& model, const Pose<double>& cMo) const;

  const PinholeCamera& camera() const { return camera_; }

 private:
  float edge_pixel_value(const RaySurfaces& surfaces, int u, int v, const std::vector<Eigen::Vector2d>& offsets,
                         float background) const;

  PinholeCamera camera_;
  PixelSamplePattern pattern_;
};

}  // namespace vservo::sim::scene
