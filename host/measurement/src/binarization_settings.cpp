#include "vservo/measurement/binarization_settings.hpp"

namespace vservo::measurement {

BinarizationSettings read_binarization_settings(FieldReader r) {
  BinarizationSettings b;
  b.graded = r.choice("mode", 0, {"graded", "binary"}) == 0;
  if (r.has("threshold")) {
    const cv::FileNode n = r.node("threshold");
    if (n.isString() && n.string() == "otsu") {
      b.otsu = true;
    } else if (n.isInt()) {
      b.otsu = false;
      b.threshold = r.integer("threshold", 127, 0, 254);
    } else {
      r.fail("threshold", "must be otsu or an integer in [0, 254]");
    }
  }
  b.dark_object = r.choice("polarity", 0, {"bright", "dark"}) == 1;
  r.finish();
  return b;
}

}  // namespace vservo::measurement
