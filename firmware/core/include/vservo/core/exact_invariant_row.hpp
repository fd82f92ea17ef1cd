// The interaction row of a per-order homogeneous invariant (c1 … c10, P_x: invariant.hpp) of
// fixed-point centred moments, from the raw integers of their values and of their derivatives
// (the moments' Jets): numerator N and denominator D as invariant_ratio's polynomials on Jets of
// WideInteger, exact, and then, for each of the six velocity components j,
//
//   ∂c/∂v_j = ∂N_j / D − c · ∂D_j / D        (c = N / D, the quotient rule)
//
// with two rounded divisions (shifted alike to a 30-bit denominator, as exact_invariant.hpp does)
// and one rounded product: about 1½ ulp + |c| · ½ ulp. In Fixed arithmetic each of the dozens of
// products of a Jet's derivative is rounded, and c3's row, like its value, cancels among terms a
// thousand times larger (docs/math.md, "The controller in fixed point"). Each component evaluates
// the polynomials on dual numbers (3 WideInteger products per product): affordable once, at the
// reference (L*), not in every step's L.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "vservo/common/jet.hpp"
#include "vservo/core/centred_moments_at_origin.hpp"
#include "vservo/core/exact_invariant.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/invariant.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/fixed/wide_integer.hpp"

namespace vservo {

namespace detail {

// A value and one derivative, both exact WideIntegers: the operations invariant_ratio uses. One
// velocity component at a time keeps the stack small (a 28-moment array of these is 896 bytes).
struct WideDual {
  fixed::WideInteger a{};
  fixed::WideInteger d{};

  WideDual() = default;
  explicit WideDual(int constant) : a(constant) {}  // a constant: zero derivative
};

inline WideDual dual(const fixed::WideInteger& a, const fixed::WideInteger& d) {
  WideDual r;
  r.a = a;
  r.d = d;
  return r;
}

inline WideDual operator-(const WideDual& x) { return dual(-x.a, -x.d); }
inline WideDual operator+(const WideDual& x, const WideDual& y) { return dual(x.a + y.a, x.d + y.d); }
inline WideDual operator-(const WideDual& x, const WideDual& y) { return dual(x.a - y.a, x.d - y.d); }
inline WideDual operator*(const WideDual& x, const WideDual& y) { return dual(x.a * y.a, x.a * y.d + y.a * x.d); }
// Only the invariants that mix orders take a square root; they are not evaluated here.
inline WideDual sqrt(const WideDual& /*x*/) {
  return dual(fixed::WideInteger::invalid(), fixed::WideInteger::invalid());
}

// Component j of a Jet of Fixed<F>, as raw integers.
template <int F, int N>
WideDual wide_dual_of(const Jet<fixed::Fixed<F>, N>& x, int j) {
  return dual(fixed::WideInteger(x.a.raw()), fixed::WideInteger(x.v(j).raw()));
}

// w / d as a Fixed<F>, with w and d shifted right alike by `shift` bits; false when w does not fit.
template <int F>
bool shifted_quotient(const fixed::WideInteger& w, std::int64_t d, int shift, fixed::Fixed<F>& q) {
  bool fits = false;
  const std::int64_t n = w.shifted_right_rounded(shift, fits);
  std::int32_t raw = 0;
  if (!fits || !rounded_quotient<F>(n, d, raw)) return false;
  q = fixed::Fixed<F>::from_raw(raw);
  return true;
}

// Component j of the row: ∂N_j / D − c · ∂D_j / D; false when a part does not fit.
template <int F, int N>
bool exact_row_component(Invariant kind, const MomentArray<Jet<fixed::Fixed<F>, N>>& mu_all,
                         const Jet<fixed::Fixed<F>, N>& m00, fixed::Fixed<F> value, int j, fixed::Fixed<F>& out) {
  MomentArray<WideDual> wide{};
  const int order = invariant_order(kind);
  for (int i = 0; i <= order; ++i) {
    const auto k = static_cast<std::size_t>(moment_index(order - i, i));
    wide[k] = wide_dual_of(mu_all[k], j);
  }
  const Ratio<WideDual> r = invariant_ratio(kind, wide, wide_dual_of(m00, j));
  const fixed::WideInteger& denominator = r.denominator.a;
  if (!denominator.valid() || denominator.is_zero()) return false;
  const int shift = std::max(0, denominator.bit_length() - 30);
  bool denominator_fits = false;
  const std::int64_t d = denominator.shifted_right_rounded(shift, denominator_fits);
  fixed::Fixed<F> numerator_part(0);
  fixed::Fixed<F> denominator_part(0);
  if (!denominator_fits || !shifted_quotient<F>(r.numerator.d, d, shift, numerator_part) ||
      !shifted_quotient<F>(r.denominator.d, d, shift, denominator_part)) {
    return false;
  }
  out = numerator_part - value * denominator_part;
  return true;
}

}  // namespace detail

template <typename S, int N>
struct ExactInvariantRow {
  // cppcheck-suppress unusedStructMember ; read by take_exact_invariant_rows (below)
  bool ok;  // false: not a per-order homogeneous invariant, a vanishing denominator, or out of range
  Eigen::Matrix<S, N, 1> row;
};

// `value` is the invariant's own exact value (exact_invariant), the c of the quotient rule.
template <int F, int N>
ExactInvariantRow<fixed::Fixed<F>, N> exact_invariant_row(Invariant kind,
                                                          const MomentArray<Jet<fixed::Fixed<F>, N>>& mu_all,
                                                          const Jet<fixed::Fixed<F>, N>& m00, fixed::Fixed<F> value) {
  using Row = Eigen::Matrix<fixed::Fixed<F>, N, 1>;
  if (!is_homogeneous_per_order(kind)) return {false, Row::Zero()};
  Row row;
  for (int j = 0; j < N; ++j) {
    if (!detail::exact_row_component(kind, mu_all, m00, value, j, row(j))) return {false, Row::Zero()};
  }
  return {true, row};
}

// The interaction matrix's rows of the two invariants of `config`, exactly (above), in place of the
// rounded ones `sample` has from the same moments; `moment_jets` are those the sample was computed
// from (feature_interaction.hpp's or normalised_moment_interaction.hpp's). Centred and scaled per
// order as the features are (moment_features.hpp); a row that does not fit stays as it was.
// For L*, once: not within the features' evaluation, whose stack every step's L shares.
template <int F>
void take_exact_invariant_rows(const MomentArray<Jet<fixed::Fixed<F>, 6>>& moment_jets, const FeatureConfig& config,
                               FeatureSample<fixed::Fixed<F>>& sample) {
  using Q = fixed::Fixed<F>;
  if (sample.status != FeatureStatus::ok) return;
  const MomentArray<Jet<Q, 6>> mu_scaled =
      scaled_to_unit_per_order(centred_moments_at_origin(moment_jets, kMaxInteractionOrder));
  const MomentArray<Q> values = values_of(mu_scaled);
  const Invariant chosen[2] = {config.first, config.second};
  for (int k = 0; k < 2; ++k) {
    const ExactInvariant<Q> value = exact_invariant(chosen[k], values, moment_jets[0].a);
    if (!value.ok) continue;
    const ExactInvariantRow<Q, 6> row = exact_invariant_row(chosen[k], mu_scaled, moment_jets[0], value.value);
    if (row.ok) sample.interaction.row(kR1 + k) = row.row.transpose();
  }
}

}  // namespace vservo
