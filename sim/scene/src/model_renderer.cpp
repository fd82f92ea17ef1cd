#include "vservo/sim/scene/model_renderer.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "ray_surfaces.hpp"

namespace vservo::sim::scene {

ModelRenderer::ModelRenderer(const PinholeCamera& camera, PixelSamplePattern pattern)
    : camera_(camera), pattern_(std::move(pattern)) {
  if (camera.width < 1 || camera.height < 1 || pattern_.offsets.empty()) throw std::invalid_argument("ModelRenderer");
}

namespace {

// Pixels whose centre ray sees another surface than one of their 8 neighbours, plus the pixels
// around every projected vertex (where a thin corner may slip between pixel centres), grown by
// one pixel: for straight edges this catches every pixel whose square an edge crosses, since such
// an edge separates the 3×3 block of centres around the pixel.
cv::Mat1b edge_pixels(const cv::Mat1i& ids, const cv::Rect& roi, const std::vector<Eigen::Vector2d>& vertices) {
  cv::Mat1b mask(ids.size(), static_cast<unsigned char>(0));
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) {
      const int id = ids(v, u);
      const bool right = u + 1 < ids.cols && ids(v, u + 1) != id;
      const bool down = v + 1 < ids.rows && ids(v + 1, u) != id;
      const bool diagonal = v + 1 < ids.rows && u + 1 < ids.cols && ids(v + 1, u + 1) != id;
      const bool anti = v + 1 < ids.rows && u > 0 && ids(v + 1, u - 1) != id;
      if (right) mask(v, u) = mask(v, u + 1) = 1;
      if (down) mask(v, u) = mask(v + 1, u) = 1;
      if (diagonal) mask(v, u) = mask(v + 1, u + 1) = 1;
      if (anti) mask(v, u) = mask(v + 1, u - 1) = 1;
    }
  }
  for (const auto& p : vertices) {
    const int cu = static_cast<int>(std::lround(p.x())) - roi.x, cv_ = static_cast<int>(std::lround(p.y())) - roi.y;
    for (int v = cv_ - 1; v <= cv_ + 1; ++v) {
      for (int u = cu - 1; u <= cu + 1; ++u) {
        if (u >= 0 && v >= 0 && u < mask.cols && v < mask.rows) mask(v, u) = 1;
      }
    }
  }
  cv::dilate(mask, mask, cv::Mat1b(3, 3, static_cast<unsigned char>(1)));
  return mask;
}

}  // namespace

RenderResult ModelRenderer::render(const SceneView& view) const {
  RenderResult result;
  if (view.background != nullptr) {
    if (view.background->size() != cv::Size(camera_.width, camera_.height)) {
      throw std::invalid_argument("ModelRenderer::render: background size differs from the camera's");
    }
    result.image = view.background->clone();
  } else {
    result.image = cv::Mat1f(camera_.height, camera_.width, 0.0f);
  }
  const RaySurfaces surfaces(view, camera_, true);
  const cv::Rect roi = surfaces.bounds();
  if (roi.area() == 0) return result;

  // Pass 1: one ray through each pixel centre.
  cv::Mat1i ids(roi.size(), -1);
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    for (int u = roi.x; u < roi.x + roi.width; ++u) {
      const Eigen::Vector3d ray = camera_.ray(u, v);
      RayHit object, occluder;
      surfaces.trace(u, v, u, v, ray, object, occluder);
      if (object.hit()) {
        ++result.object_pixels;
        if (occluder.depth < object.depth) ++result.occluded_pixels;
      }
      const RayHit& seen = occluder.depth < object.depth ? occluder : object;
      if (seen.hit()) {
        ids(v - roi.y, u - roi.x) = seen.id;
        result.image(v, u) = surfaces.radiance(seen, ray);
      }
    }
  }

  // Pass 2: the pixels that an edge may cross, area-sampled.
  const cv::Mat1b mask = edge_pixels(ids, roi, surfaces.image_vertices());
  const float weight = 1.0f / static_cast<float>(pattern_.offsets.size());
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    for (int u = roi.x; u < roi.x + roi.width; ++u) {
      if (!mask(v - roi.y, u - roi.x)) continue;
      ++result.supersampled_pixels;
      const float background = view.background != nullptr ? (*view.background)(v, u) : 0.0f;
      float sum = 0.0f;
      for (const auto& o : pattern_.offsets) {
        const double su = u + o.x(), sv = v + o.y();
        const Eigen::Vector3d ray = camera_.ray(su, sv);
        RayHit object, occluder;
        surfaces.trace(u, v, su, sv, ray, object, occluder);
        const RayHit& seen = occluder.depth < object.depth ? occluder : object;
        sum += seen.hit() ? surfaces.radiance(seen, ray) : background;
      }
      result.image(v, u) = sum * weight;
    }
  }
  return result;
}

std::vector<cv::Point> ModelRenderer::silhouette(const ObjectModel& model, const Pose<double>& cMo) const {
  const ModelAppearance look = uniform_appearance(model, 1.0f);
  SceneView view;
  view.model = &model;
  view.appearance = &look;
  view.cMo = cMo;
  const RaySurfaces surfaces(view, camera_, false);
  const cv::Rect roi = surfaces.bounds();
  std::vector<cv::Point> pixels;
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    for (int u = roi.x; u < roi.x + roi.width; ++u) {
      RayHit object, occluder;
      surfaces.trace(u, v, u, v, camera_.ray(u, v), object, occluder);
      if (object.hit()) pixels.emplace_back(u, v);
    }
  }
  return pixels;
}

}  // namespace vservo::sim::scene
