// The raw image moments m_ij of order i + j <= 6 of one planar object, in normalised image
// coordinates (x = (u - u0)/px, y = (v - v0)/py). 28 values: (n+1)(n+2)/2 for n = 6.
//
//   dense region:  m_ij = ∬_region x^i y^j dx dy          (Chaumette 2004)
//   point set:     m_ij = Σ_k x_k^i y_k^j                   (Tahri & Chaumette 2005)
//
// Order 6 is what the decoupled features need: the invariants use moments up to order 5, and the
// interaction-matrix row of an order-n moment needs moments of order n + 1.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>

namespace vservo {

inline constexpr int kMaxMomentOrder = 6;

// Highest order whose interaction row an order-6 set supplies (the row reads order + 1); it is
// also the highest order any feature may use.
inline constexpr int kMaxInteractionOrder = kMaxMomentOrder - 1;

// Number of moments m_ij with i + j <= order.
constexpr int moment_count(int order) { return (order + 1) * (order + 2) / 2; }

inline constexpr int kMomentCount = moment_count(kMaxMomentOrder);
static_assert(kMomentCount == 28, "order 6 has 28 moments");

// Flat index of m_ij, grouped by order: m00 | m10 m01 | m20 m11 m02 | m30 ... so that the moments
// of order <= n are the first moment_count(n) entries.
[[gnu::always_inline]] constexpr int moment_index(int i, int j) {
  const int n = i + j;
  return n * (n + 1) / 2 + j;
}
static_assert(moment_index(0, 0) == 0 && moment_index(1, 0) == 1 && moment_index(0, 1) == 2);
static_assert(moment_index(0, 6) == kMomentCount - 1);

// Which definition the values follow; it changes the interaction matrix (δ in Chaumette 2004) and
// the area-like feature a of Tahri & Chaumette 2005.
enum class MomentKind : std::uint8_t { dense, discrete };

// Array of values indexed like the moments; the generic shape used for raw and centred moments,
// and for their automatic-differentiation counterparts (T = Jet).
template <typename T>
using MomentArray = std::array<T, kMomentCount>;

template <typename S>
struct MomentSet {
  MomentKind kind = MomentKind::dense;
  MomentArray<S> m{};

  // m_ij; a negative index gives 0, which is how the interaction formulas of Chaumette 2004 read
  // ("terms with a negative index vanish").
  constexpr S operator()(int i, int j) const {
    if (i < 0 || j < 0) return S(0);
    assert(i + j <= kMaxMomentOrder);
    return m[static_cast<std::size_t>(moment_index(i, j))];
  }
  constexpr S& at(int i, int j) {
    assert(i >= 0 && j >= 0 && i + j <= kMaxMomentOrder);
    return m[static_cast<std::size_t>(moment_index(i, j))];
  }
};

// Calls f(i, j, index) for every moment of order <= order, in index order.
template <typename F>
constexpr void for_each_moment(int order, F&& f) {
  for (int n = 0; n <= order; ++n) {
    for (int j = 0; j <= n; ++j) f(n - j, j, moment_index(n - j, j));
  }
}

}  // namespace vservo
