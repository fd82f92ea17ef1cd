// Centred moments μ_ij: the moments taken about the centre of gravity (xg, yg) = (m10, m01) / m00,
// invariant to image translation.
//
//   μ_ij = Σ_{k<=i} Σ_{l<=j} C(i,k) C(j,l) (−xg)^(i−k) (−yg)^(j−l) m_kl
//
// Generic in the value type T so that the same expansion runs on scalars and on Jets (which carry
// the interaction matrix along, see core/feature_interaction.hpp).
#pragma once

#include <array>

#include "vservo/common/binomial.hpp"
#include "vservo/common/moment_set.hpp"

namespace vservo {

// μ_ij for i + j <= order (order <= 6); entries above order are left zero. Precondition: m00 != 0.
template <typename T>
MomentArray<T> centred_moments(const MomentArray<T>& m, int order) {
  const T m00 = m[0];
  const T minus_xg = -(m[moment_index(1, 0)] / m00);
  const T minus_yg = -(m[moment_index(0, 1)] / m00);

  std::array<T, kMaxMomentOrder + 1> px{};  // (−xg)^k
  std::array<T, kMaxMomentOrder + 1> py{};  // (−yg)^k
  px[0] = T(1);
  py[0] = T(1);
  for (std::size_t k = 1; k <= kMaxMomentOrder; ++k) {
    px[k] = px[k - 1] * minus_xg;
    py[k] = py[k - 1] * minus_yg;
  }

  MomentArray<T> centred{};
  for_each_moment(order, [&](int i, int j, int index) {
    T sum = T(0);
    for (int k = 0; k <= i; ++k) {
      for (int l = 0; l <= j; ++l) {
        const T weight = T(binomial(i, k) * binomial(j, l));
        sum = sum + weight * px[static_cast<std::size_t>(i - k)] *
                        py[static_cast<std::size_t>(j - l)] * m[static_cast<std::size_t>(moment_index(k, l))];
      }
    }
    centred[static_cast<std::size_t>(index)] = sum;
  });
  // Exactly zero by definition; the expansion leaves rounding residue there.
  centred[moment_index(1, 0)] = T(0);
  centred[moment_index(0, 1)] = T(0);
  return centred;
}

// The inverse expansion: raw moments m_ij (i + j <= order) of an object whose centred moments are
// `centred` (with μ00 = m00, μ10 = μ01 = 0) and whose centroid is (xg, yg).
//
//   m_ij = Σ_{k<=i} Σ_{l<=j} C(i,k) C(j,l) xg^(i−k) yg^(j−l) μ_kl
template <typename T>
MomentArray<T> raw_moments_from_centred(const MomentArray<T>& centred, T xg, T yg, int order) {
  std::array<T, kMaxMomentOrder + 1> px{};
  std::array<T, kMaxMomentOrder + 1> py{};
  px[0] = T(1);
  py[0] = T(1);
  for (std::size_t k = 1; k <= kMaxMomentOrder; ++k) {
    px[k] = px[k - 1] * xg;
    py[k] = py[k - 1] * yg;
  }
  MomentArray<T> raw{};
  for_each_moment(order, [&](int i, int j, int index) {
    T sum = T(0);
    for (int k = 0; k <= i; ++k) {
      for (int l = 0; l <= j; ++l) {
        const T weight = T(binomial(i, k) * binomial(j, l));
        sum = sum + weight * px[static_cast<std::size_t>(i - k)] * py[static_cast<std::size_t>(j - l)] *
                        centred[static_cast<std::size_t>(moment_index(k, l))];
      }
    }
    raw[static_cast<std::size_t>(index)] = sum;
  });
  return raw;
}

template <typename T>
constexpr const T& mu(const MomentArray<T>& centred, int i, int j) {
  return centred[static_cast<std::size_t>(moment_index(i, j))];
}

}  // namespace vservo
