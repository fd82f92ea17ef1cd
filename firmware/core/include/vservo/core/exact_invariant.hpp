// The value of a per-order homogeneous invariant (c1 … c10, P_x: invariant.hpp) of fixed-point
// centred moments, computed exactly from their raw integers: numerator and denominator as the same
// polynomials (invariant_ratio) on WideInteger, then one rounded division. In Fixed arithmetic each
// product of a degree-4 numerator is rounded to ½ ulp, and c3's cancels: on the SSD point set its
// value is about 170 ulp among terms a thousand times larger, and its dozen roundings moved c3 by
// 0.6 % (docs/math.md, "The controller in fixed point"). Here the only roundings are the
// division's (½ ulp) and, when the denominator needs more than 30 bits, one shift of both by the
// same power of two (2⁻³⁰ of it). The moments themselves are as given: what they carry from the
// wire's decode stays.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "vservo/common/jet.hpp"
#include "vservo/core/invariant.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/fixed/wide_integer.hpp"

namespace vservo {

template <typename S>
struct ExactInvariant {
  // cppcheck-suppress unusedStructMember ; read by evaluate_features (moment_features.hpp)
  bool ok;  // false: not a per-order homogeneous invariant, a vanishing denominator, or out of range
  S value;
};

namespace detail {

// (n · 2^F) / d rounded to nearest, half away from zero; false when it does not fit a Fixed<F>.
template <int F>
bool rounded_quotient(std::int64_t n, std::int64_t d, std::int32_t& raw) {
  constexpr auto kLimit = static_cast<std::int64_t>(std::uint64_t{1} << static_cast<unsigned>(62 - F));
  constexpr auto kOne = static_cast<std::int64_t>(std::uint64_t{1} << static_cast<unsigned>(F));
  if (d == 0 || n >= kLimit || n <= -kLimit) return false;
  const std::int64_t scaled = n * kOne;
  std::int64_t q = scaled / d;
  const std::int64_t rest = scaled % d;
  const std::int64_t twice_rest = rest < 0 ? -2 * rest : 2 * rest;
  if (twice_rest >= (d < 0 ? -d : d)) q += (scaled < 0) != (d < 0) ? -1 : 1;
  if (q > fixed::Fixed<F>::kRawMax || q < fixed::Fixed<F>::kRawMin) return false;
  raw = static_cast<std::int32_t>(q);
  return true;
}

}  // namespace detail

template <int F>
ExactInvariant<fixed::Fixed<F>> exact_invariant(Invariant kind, const MomentArray<fixed::Fixed<F>>& mu_all,
                                                fixed::Fixed<F> m00) {
  using Q = fixed::Fixed<F>;
  using fixed::WideInteger;
  if (!is_homogeneous_per_order(kind)) return {false, Q(0)};
  // A per-order homogeneous invariant reads the moments of its order only (invariant.hpp).
  MomentArray<WideInteger> wide{};
  const int order = invariant_order(kind);
  for (int i = 0; i <= order; ++i) {
    const auto k = static_cast<std::size_t>(moment_index(order - i, i));
    wide[k] = WideInteger(mu_all[k].raw());
  }
  const Ratio<WideInteger> r = invariant_ratio(kind, wide, WideInteger(m00.raw()));
  if (!r.numerator.valid() || !r.denominator.valid() || r.denominator.is_zero()) return {false, Q(0)};
  // Numerator and denominator have the same degree in each order's moments, so their ratio needs
  // no scale of its own: both are shifted alike.
  const int shift = std::max(0, r.denominator.bit_length() - 30);
  bool numerator_fits = false;
  bool denominator_fits = false;
  const std::int64_t n = r.numerator.shifted_right_rounded(shift, numerator_fits);
  const std::int64_t d = r.denominator.shifted_right_rounded(shift, denominator_fits);
  std::int32_t raw = 0;
  if (!numerator_fits || !denominator_fits || !detail::rounded_quotient<F>(n, d, raw)) return {false, Q(0)};
  return {true, Q::from_raw(raw)};
}

// Replaces the value of a scalar, or of a Jet keeping its derivatives.
template <typename S>
void set_value(S& x, const S& value) {
  x = value;
}
template <typename S, int N>
void set_value(Jet<S, N>& x, const S& value) {
  x.a = value;
}

}  // namespace vservo
