// A MomentSample or DesiredMoments sample, from the integer codes of its frames, to the normalised
// moments the fixed-point feature path takes (common/normalised_moments.hpp; docs/protocol.md,
// "Moment encoding"). Every moment signal's factor is a power of two (checked at compile time
// below), so a code becomes a fixed-point value by a rounded shift: for `fixed::Fixed<F>` no
// floating-point operation runs, on the target or anywhere. m00 and r² span decades: m00 becomes a
// mantissa in [1, 2) and an exponent, r and 1/r come from integer square roots of r²'s code.
// Floating-point scalars take the same codes through ldexp (the tests' oracle).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "vservo/fixed/fixed_point.hpp"
#include "vservo/common/normalised_moments.hpp"
#include "vservo/protocol/bit_field.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/protocol/signal_codec.hpp"

namespace vservo::protocol {

namespace detail {

// k with factor = 2^k exactly, or 0 when the factor is no power of two (refused below).
constexpr int binary_exponent(double factor) {
  int k = 0;
  while (factor < 1.0 && k > -64) {
    factor *= 2.0;
    --k;
  }
  while (factor > 1.0 && k < 64) {
    factor /= 2.0;
    ++k;
  }
  return factor == 1.0 ? k : 0;
}

constexpr int kMomentSignalCount = static_cast<int>(sizeof(kMomentSignals) / sizeof(kMomentSignals[0]));

// The value signals' exponents, fixed when the catalogue is compiled.
constexpr std::array<int, kMomentSignalCount> moment_exponents() {
  std::array<int, kMomentSignalCount> out{};
  for (int k = 0; k < kMomentSignalCount; ++k) out[static_cast<std::size_t>(k)] = binary_exponent(kMomentSignals[k].factor);
  return out;
}
inline constexpr std::array<int, kMomentSignalCount> kMomentExponents = moment_exponents();

constexpr bool moment_factors_are_powers_of_two() {
  for (int k = kMomentKind + 1; k < kMomentSignalCount; ++k) {
    if (kMomentSignals[k].role != SignalRole::value) continue;
    const double back = kMomentExponents[static_cast<std::size_t>(k)] < 0
                            ? 1.0 / static_cast<double>(std::uint64_t{1} << static_cast<unsigned>(
                                                            -kMomentExponents[static_cast<std::size_t>(k)]))
                            : static_cast<double>(std::uint64_t{1} << static_cast<unsigned>(
                                                      kMomentExponents[static_cast<std::size_t>(k)]));
    if (kMomentSignals[k].factor != back || kMomentSignals[k].offset != 0.0) return false;
  }
  return true;
}
static_assert(moment_factors_are_powers_of_two(), "every moment value signal is code · 2^k, no offset");

template <typename S>
struct IsFixed : std::false_type {};
template <int F>
struct IsFixed<fixed::Fixed<F>> : std::true_type {};

// code · 2^k.
template <typename S>
S from_code(std::int64_t code, int k) {
  if constexpr (IsFixed<S>::value) {
    const int shift = -k - S::kFractionBits;  // raw = code · 2^(k + F)
    if (shift > 0) return S::from_raw(fixed::detail::round_shift(code, shift));
    return S::from_raw(fixed::detail::scale_up(code, -shift));
  } else {
    using std::ldexp;
    return ldexp(static_cast<S>(code), k);
  }
}

// Number of significant bits of u > 0.
constexpr int bit_length(std::uint64_t u) {
  int n = 0;
  for (; u != 0; u >>= 1U) ++n;
  return n;
}

// code · 2^k (code > 0) as a mantissa in [1, 2) and an exponent.
template <typename S>
BinaryScaled<S> binary_scaled(std::uint64_t code, int k) {
  const int top = bit_length(code) - 1;  // code = 1.xxx · 2^top
  return {from_code<S>(static_cast<std::int64_t>(code), -top), top + k};
}

// The product of two binary-scaled values, renormalised.
template <typename S>
BinaryScaled<S> product(const BinaryScaled<S>& a, const BinaryScaled<S>& b) {
  BinaryScaled<S> p{a.mantissa * b.mantissa, a.exponent + b.exponent};
  if (!(p.mantissa < S(2))) {
    p.mantissa = p.mantissa * S(0.5);
    ++p.exponent;
  }
  return p;
}

// r = sqrt(r²) and 1/r from r²'s code (r² = code · 2^k, k even, code < 2³²: the catalogue's 32-bit field).
template <typename S>
void spread_roots(std::uint64_t code, int k, S& r, S& inverse_r) {
  if constexpr (IsFixed<S>::value) {
    constexpr int f = S::kFractionBits;
    // r · 2^F = sqrt(code · 2^(k + 2F)): the root of an integer of up to 62 bits, rounded.
    const int up = k + 2 * f;  // even
    const std::uint64_t scaled = up >= 0 ? code << static_cast<unsigned>(up) : code >> static_cast<unsigned>(-up);
    const std::uint64_t root = fixed::detail::isqrt(scaled);
    r = S::from_raw(static_cast<std::int64_t>(scaled - root * root > root ? root + 1 : root));
    // 1/r · 2^F = 2^(F − k/2) / sqrt(code) = 2^(F − k/2 + 15) / sqrt(code · 2^30).
    const std::uint64_t root15 = fixed::detail::isqrt(code << 30U);
    const int numerator_bits = f - k / 2 + 15;
    const std::uint64_t numerator = std::uint64_t{1} << static_cast<unsigned>(numerator_bits);
    inverse_r = S::from_raw(static_cast<std::int64_t>((numerator + root15 / 2) / root15));
  } else {
    using std::sqrt;
    r = sqrt(from_code<S>(static_cast<std::int64_t>(code), k));
    inverse_r = S(1) / r;
  }
}

}  // namespace detail

// The raw code of signal `k` of a message from the payloads of its sample's frames (indexed by
// frame), sign-extended for a signed signal.
inline std::int64_t signal_code(const MessageSpec& message, const Payload* payloads, int k) {
  const SignalSpec& spec = message.signals[k];
  const int frame = spec.mux == kNotMultiplexed ? 0 : spec.mux;
  const std::uint64_t raw = read_bits(payloads[frame], spec.start, spec.length);
  return spec.is_signed ? sign_extend(raw, spec.length) : static_cast<std::int64_t>(raw);
}

// The normalised moments of a complete MomentSample or DesiredMoments sample (its frames'
// payloads, by frame index). False when they describe no object (zero area or spread).
template <typename S>
bool normalised_moments_from_frames(const MessageSpec& message, const Payload* payloads, NormalisedMoments<S>& out) {
  auto code = [&](int k) { return signal_code(message, payloads, k); };
  auto value = [&](int k) { return detail::from_code<S>(code(k), detail::kMomentExponents[static_cast<std::size_t>(k)]); };
  const std::int64_t m00 = code(kMomentM00);
  const std::int64_t spread = code(kMomentSpread);
  if (m00 <= 0 || spread <= 0) return false;
  out.kind = code(kMomentKind) == kMomentKindDiscrete ? MomentKind::discrete : MomentKind::dense;
  out.xg = value(kMomentXg);
  out.yg = value(kMomentYg);
  const int spread_exponent = detail::kMomentExponents[kMomentSpread];
  detail::spread_roots(static_cast<std::uint64_t>(spread), spread_exponent, out.r, out.inverse_r);
  const BinaryScaled<S> area = detail::binary_scaled<S>(static_cast<std::uint64_t>(m00), detail::kMomentExponents[kMomentM00]);
  out.area = out.kind == MomentKind::dense
                 ? area
                 : detail::product(area, detail::binary_scaled<S>(static_cast<std::uint64_t>(spread), spread_exponent));
  out.eta = {};
  out.eta[0] = S(1);
  for (int n = 2; n <= kMaxMomentOrder; ++n) {
    for (int j = 0; j <= n; ++j) {
      const int i = n - j;
      if (i == 0 && j == 2) continue;
      out.eta[static_cast<std::size_t>(moment_index(i, j))] = value(eta_signal(i, j));
    }
  }
  out.eta[static_cast<std::size_t>(moment_index(0, 2))] = S(1) - out.eta[static_cast<std::size_t>(moment_index(2, 0))];
  return true;
}

}  // namespace vservo::protocol
