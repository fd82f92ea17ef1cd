// How a grey image becomes the object's region for dense moments (docs/scenarios.md,
// "binarization"): graded sub-pixel weights of the boundary (host/graded_moments.hpp) or a plain
// threshold (Otsu's per image, or fixed), bright object on a dark background or the reverse.
#pragma once

#include "vservo/host/field_reader.hpp"

namespace vservo::measurement {

struct BinarizationSettings {
  bool graded = true;  // sub-pixel moments from the boundary's grey levels
  bool otsu = true;    // binary mode: Otsu's threshold per image; otherwise `threshold`
  int threshold = 127;
  bool dark_object = false;
};

// Reads the fields mode (graded | binary), threshold (otsu | 0..254) and polarity (bright | dark).
BinarizationSettings read_binarization_settings(FieldReader reader);

}  // namespace vservo::measurement
