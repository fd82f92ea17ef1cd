// vs-make-sample: writes a sample scene for vs-moments — the complex planar object of paper §2.2.1
// seen by a 640×480 camera, as a binary image, as tracked corner points, and the camera file.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/sim/planar_shapes.hpp"
#include "vservo/sim/polygon_rasterizer.hpp"

namespace {

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: vs-make-sample OUTDIR\n"
               "Writes OUTDIR/camera.yaml (640x480, f = 600 px), OUTDIR/object.png (the complex planar\n"
               "object of paper 2.2.1, white on black, 0.5 m in front of a slightly tilted camera) and\n"
               "OUTDIR/object_points.txt (its vertices in pixels, one 'u v' per line).\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    usage(stdout);
    return 0;
  }
  if (argc != 2) {
    usage(stderr);
    return 2;
  }
  const std::string dir = argv[1];
  const vservo::CameraIntrinsics camera;  // 640×480, px = py = 600, centre (319.5, 239.5)

  vservo::Pose<double> cMo = vservo::Pose<double>::Identity();
  cMo.linear() = vservo::rotation_exp(Eigen::Vector3d(0.15, -0.1, 0.3));
  cMo.translation() = Eigen::Vector3d(0.02, -0.01, 0.5);

  std::vector<cv::Point2d> pixels;
  for (const auto& p : vservo::sim::complex_shape()) {
    const Eigen::Vector3d c = cMo * Eigen::Vector3d(p.x(), p.y(), 0.0);
    pixels.emplace_back(camera.u0 + camera.px * c.x() / c.z(), camera.v0 + camera.py * c.y() / c.z());
  }
  cv::Mat image(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  vservo::sim::rasterize_polygon(image, pixels, 255);

  try {
    vservo::save_camera_intrinsics(camera, dir + "/camera.yaml");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vs-make-sample: %s\n", e.what());
    return 1;
  }
  if (!cv::imwrite(dir + "/object.png", image)) {
    std::fprintf(stderr, "vs-make-sample: cannot write %s/object.png\n", dir.c_str());
    return 1;
  }
  std::ofstream points(dir + "/object_points.txt");
  points.precision(10);
  for (const auto& p : pixels) points << p.x << ' ' << p.y << '\n';
  if (!points) {
    std::fprintf(stderr, "vs-make-sample: cannot write %s/object_points.txt\n", dir.c_str());
    return 1;
  }
  std::printf("wrote %s/camera.yaml, %s/object.png, %s/object_points.txt\n", dir.c_str(), dir.c_str(), dir.c_str());
  return 0;
}
