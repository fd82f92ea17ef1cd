// Test helper: writes a short rendered box sequence for the vs-track command-line test —
// image%04d.png, model.cao, camera.yaml, init.pos and ground_truth.csv (frame,tx,ty,tz,tux,tuy,tuz).
// Usage: write_box_sequence OUTDIR FRAMES
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "rendered_box.hpp"
#include "vservo/tracker/pose_file.hpp"

using namespace vservo;

namespace {
constexpr double kPi = 3.14159265358979323846;
Pose<double> trajectory(int frame) {
  const double s = frame / 40.0;
  return test::make_pose(0.02 * std::sin(2 * kPi * s), 0.015 * std::cos(2 * kPi * s) - 0.015, 0.5 + 0.05 * s,
                         0.5 + 0.15 * std::sin(2 * kPi * s), 0.6, 0.2 * s);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_box_sequence OUTDIR FRAMES\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int frames = std::stoi(argv[2]);
  const tracker::CaoModel model = test::box_model(0.12, 0.10, 0.08);
  const CameraIntrinsics camera = test::test_camera();
  std::ofstream(dir + "/model.cao") << tracker::to_cao_text(model);
  save_camera_intrinsics(camera, dir + "/camera.yaml");
  if (!tracker::save_pose_file(trajectory(0), dir + "/init.pos").empty()) return 1;
  std::ofstream truth(dir + "/ground_truth.csv");
  truth << "frame,tx,ty,tz,tux,tuy,tuz\n";
  for (int k = 0; k < frames; ++k) {
    const Pose<double> cMo = trajectory(k);
    char name[64];
    std::snprintf(name, sizeof name, "/image%04d.png", k);
    if (!cv::imwrite(dir + name, test::render_model(model, cMo, camera))) return 1;
    const Eigen::Vector3d t = cMo.translation(), r = theta_u(Eigen::Matrix3d(cMo.linear()));
    char row[256];
    std::snprintf(row, sizeof row, "%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", k, t.x(), t.y(), t.z(), r.x(), r.y(), r.z());
    truth << row;
  }
  return 0;
}
