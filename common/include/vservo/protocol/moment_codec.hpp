// MomentSample and DesiredMoments ⇄ MomentSet (docs/protocol.md, "Moment encoding").
//
// Raw moments of order 6 span ten decades for an object of a tenth of the image, which no 24-bit
// fixed-point field holds. So the sender transmits what is bounded instead:
//   m00,   (xg, yg) = (m10, m01) / m00,   r² = (μ20 + μ02) / m00,   η_ij = μ_ij / (m00 r^(i+j)).
// The η carry no scale (η20 + η02 = 1; for any compact object |η_ij| stays O(1)), so one fixed-point
// step is the same relative precision whatever the object's size; the receiver rebuilds
// μ_ij = η_ij m00 r^(i+j) and the raw moments (centred_moments.hpp). Objects so spread that an η
// leaves its field (e.g. two tiny blobs far apart) are refused by the encoder, not clipped.
#pragma once

#include <cmath>
#include <cstdint>

#include "vservo/common/centred_moments.hpp"
#include "vservo/common/moment_set.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"

namespace vservo::protocol {

// Signal index of η_ij, i + j in 2…6 (η02 is implied and has none).
constexpr int eta_signal(int i, int j) {
  if (i + j == 2) return i == 2 ? kMomentEta20 : kMomentEta11;
  return kMomentEta30 + moment_index(i, j) - moment_index(3, 0);
}
// η06 is the last value signal, before the authenticator's freshness and MAC.
static_assert(eta_signal(0, 6) == static_cast<int>(sizeof(kMomentSignals) / sizeof(SignalSpec)) - 3,
              "the last value signal of the moment message is η06");

template <typename S>
struct MomentValues {
  bool valid = false;  // false: m00 <= 0, zero spread or non-finite moments
  SignalValues<S> values{};
};

template <typename S>
MomentValues<S> moment_signal_values(const MomentSet<S>& moments) {
  using std::isfinite;
  using std::sqrt;
  MomentValues<S> out;
  for (const S& v : moments.m) {
    if (!isfinite(v)) return out;
  }
  const S m00 = moments.m[0];
  if (!(m00 > S(0))) return out;
  const MomentArray<S> centred = centred_moments(moments.m, kMaxMomentOrder);
  const S spread = (mu(centred, 2, 0) + mu(centred, 0, 2)) / m00;
  if (!(spread > S(0))) return out;
  const S r = sqrt(spread);
  SignalValues<S>& v = out.values;
  v[kMomentKind] = moments.kind == MomentKind::dense ? S(kMomentKindDense) : S(kMomentKindDiscrete);
  v[kMomentM00] = m00;
  v[kMomentXg] = moments.m[moment_index(1, 0)] / m00;
  v[kMomentYg] = moments.m[moment_index(0, 1)] / m00;
  v[kMomentSpread] = spread;
  S scale = m00 * r;  // m00 r^n
  for (int n = 2; n <= kMaxMomentOrder; ++n) {
    scale = scale * r;
    for (int j = 0; j <= n; ++j) {
      const int i = n - j;
      if (i == 0 && j == 2) continue;
      v[static_cast<std::size_t>(eta_signal(i, j))] = mu(centred, i, j) / scale;
    }
  }
  out.valid = true;
  return out;
}

template <typename S>
struct DecodedMoments {
  bool valid = false;  // false: the values do not describe an object (zero area or spread)
  MomentSet<S> moments{};
};

template <typename S>
DecodedMoments<S> moments_from_signal_values(const SignalValues<S>& v) {
  using std::sqrt;
  DecodedMoments<S> out;
  const S m00 = v[kMomentM00];
  const S spread = v[kMomentSpread];
  if (!(m00 > S(0)) || !(spread > S(0))) return out;
  const S r = sqrt(spread);
  MomentArray<S> centred{};
  centred[0] = m00;
  S scale = m00 * r;
  for (int n = 2; n <= kMaxMomentOrder; ++n) {
    scale = scale * r;
    for (int j = 0; j <= n; ++j) {
      const int i = n - j;
      const S eta = (i == 0 && j == 2) ? S(1) - v[kMomentEta20] : v[static_cast<std::size_t>(eta_signal(i, j))];
      centred[static_cast<std::size_t>(moment_index(i, j))] = eta * scale;
    }
  }
  out.moments.kind = v[kMomentKind] == S(kMomentKindDiscrete) ? MomentKind::discrete : MomentKind::dense;
  out.moments.m = raw_moments_from_centred(centred, v[kMomentXg], v[kMomentYg], kMaxMomentOrder);
  out.valid = true;
  return out;
}

// All 15 frames of one moment sample; `message` is MomentSample or DesiredMoments. An invalid
// moment set (nothing seen, or a single point) is reported as out_of_range.
template <typename S>
EncodedSample encode_moments(const MessageSpec& message, const MomentSet<S>& moments, std::uint8_t counter) {
  const MomentValues<S> values = moment_signal_values(moments);
  if (!values.valid) {
    EncodedSample out;
    out.status = FrameStatus::out_of_range;
    return out;
  }
  return encode_sample(message, values.values, counter);
}

}  // namespace vservo::protocol
