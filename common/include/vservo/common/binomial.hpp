// Binomial coefficients C(n, k) for n <= 6, computed at compile time (Pascal's triangle); used by
// the centred-moment expansion and the exact polygon moments.
#pragma once

#include <array>

namespace vservo {

inline constexpr int kMaxBinomialN = 12;

struct BinomialTable {
  std::array<std::array<int, kMaxBinomialN + 1>, kMaxBinomialN + 1> c{};
  constexpr BinomialTable() {
    for (int n = 0; n <= kMaxBinomialN; ++n) {
      c[static_cast<std::size_t>(n)][0] = 1;
      for (int k = 1; k <= n; ++k) {
        const auto un = static_cast<std::size_t>(n);
        const auto uk = static_cast<std::size_t>(k);
        c[un][uk] = c[un - 1][uk - 1] + (k < n ? c[un - 1][uk] : 0);
      }
    }
  }
};

inline constexpr BinomialTable kBinomial{};

constexpr int binomial(int n, int k) {
  return (k < 0 || k > n) ? 0 : kBinomial.c[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)];
}
static_assert(binomial(6, 3) == 20 && binomial(12, 6) == 924 && binomial(4, 0) == 1);

}  // namespace vservo
