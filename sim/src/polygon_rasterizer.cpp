#include "vservo/sim/polygon_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vservo::sim {

void rasterize_polygon(cv::Mat& image, const std::vector<cv::Point2d>& polygon, unsigned char foreground) {
  if (image.type() != CV_8UC1) throw std::invalid_argument("rasterize_polygon: image must be CV_8UC1");
  const std::size_t n = polygon.size();
  std::vector<double> crossings;
  for (int v = 0; v < image.rows; ++v) {
    const double y = v;
    crossings.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const cv::Point2d& a = polygon[k];
      const cv::Point2d& b = polygon[(k + 1) % n];
      // Half-open in y: the edge covers rows with min(ya, yb) <= y < max(ya, yb).
      if ((a.y <= y && y < b.y) || (b.y <= y && y < a.y)) {
        crossings.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    }
    std::sort(crossings.begin(), crossings.end());
    auto* row = image.ptr<unsigned char>(v);
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Pixel centres u with left <= u < right.
      const int first = std::max(0, static_cast<int>(std::ceil(crossings[k])));
      const int last = std::min(image.cols, static_cast<int>(std::ceil(crossings[k + 1])));
      for (int u = first; u < last; ++u) row[u] = foreground;
    }
  }
}

}  // namespace vservo::sim
