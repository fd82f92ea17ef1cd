// Discrete moments of a point set: m_ij = Σ_k x_k^i y_k^j, with (x_k, y_k) normalised image
// coordinates (Tahri & Chaumette 2005).
#pragma once

#include <array>
#include <cstddef>

#include "vservo/common/moment_set.hpp"

namespace vservo {

// Adds the points (x[k], y[k]), k < count, to the discrete moments in `moments`.
//
// The monomials of a block of kLanes points are accumulated in separate lanes, so that the inner
// loops have no dependency chain and vectorise; the lanes are summed once at the end.
template <typename S>
void accumulate_point_moments(MomentSet<S>& moments, const S* x, const S* y, std::size_t count) {
  constexpr std::size_t kLanes = 4;
  constexpr std::size_t kPowers = kMaxMomentOrder + 1;
  std::array<std::array<S, kLanes>, kMomentCount> lanes{};

  auto add_block = [&](std::size_t first, std::size_t n) {
    std::array<std::array<S, kLanes>, kPowers> xp{};
    std::array<std::array<S, kLanes>, kPowers> yp{};
    for (std::size_t b = 0; b < kLanes; ++b) {
      const bool used = b < n;
      xp[0][b] = used ? S(1) : S(0);  // unused lanes contribute nothing
      yp[0][b] = S(1);
      const S xb = used ? x[first + b] : S(0);
      const S yb = used ? y[first + b] : S(0);
      for (std::size_t p = 1; p < kPowers; ++p) {
        xp[p][b] = xp[p - 1][b] * xb;
        yp[p][b] = yp[p - 1][b] * yb;
      }
    }
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      auto& acc = lanes[static_cast<std::size_t>(index)];
      const auto& xi = xp[static_cast<std::size_t>(i)];
      const auto& yj = yp[static_cast<std::size_t>(j)];
      for (std::size_t b = 0; b < kLanes; ++b) acc[b] += xi[b] * yj[b];
    });
  };

  std::size_t k = 0;
  for (; k + kLanes <= count; k += kLanes) add_block(k, kLanes);
  if (k < count) add_block(k, count - k);

  for (std::size_t index = 0; index < static_cast<std::size_t>(kMomentCount); ++index) {
    S sum = S(0);
    for (std::size_t b = 0; b < kLanes; ++b) sum += lanes[index][b];
    moments.m[index] += sum;
  }
}

template <typename S>
MomentSet<S> point_moments(const S* x, const S* y, std::size_t count) {
  MomentSet<S> moments;
  moments.kind = MomentKind::discrete;
  accumulate_point_moments(moments, x, y, count);
  return moments;
}

}  // namespace vservo
