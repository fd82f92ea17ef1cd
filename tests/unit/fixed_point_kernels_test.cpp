// The fixed-point kernels (common/kernel.hpp) compute what the Eigen expressions they replace
// compute: a Jet's sum, difference and products (jet.hpp) and the column kernels of the SVD, the
// pseudo-inverse and the law (core/column_kernels.hpp), bit for bit in Q11.20 on random operands
// whose products and sums stay in range, with no saturation counted. A dot product whose partial
// sum leaves the range but whose sum does not is exact where the chain of operators counted a
// saturation; a sum out of range is clamped and counted. Floating point takes Eigen's expressions.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <limits>
#include <random>
#include <type_traits>

#include "vservo/common/all_finite.hpp"
#include "vservo/common/jet.hpp"
#include "vservo/core/column_kernels.hpp"
#include "vservo/core/fine_rotation.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/fixed/product_sum.hpp"

using namespace vservo;

namespace {

using Q20 = fixed::Fixed<20>;
using M6 = Eigen::Matrix<Q20, 6, 6>;
using V6 = Eigen::Matrix<Q20, 6, 1>;
using J6 = Jet<Q20, 6>;

// Entries in (−2, 2): a product below 4, a six-term sum below 24, far inside Q11.20's ±2048.
Q20 random_entry(std::mt19937& rng) { return Q20(std::uniform_real_distribution<double>(-2.0, 2.0)(rng)); }

M6 random_matrix(std::mt19937& rng) {
  M6 m;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) m(i, j) = random_entry(rng);
  }
  return m;
}

V6 random_vector(std::mt19937& rng) {
  V6 v;
  for (int i = 0; i < 6; ++i) v(i) = random_entry(rng);
  return v;
}

J6 random_jet(std::mt19937& rng) { return J6(random_entry(rng), random_vector(rng)); }

template <typename A, typename B>
bool same_bits(const A& a, const B& b) {
  for (int j = 0; j < a.cols(); ++j) {
    for (int i = 0; i < a.rows(); ++i) {
      if (a(i, j) != b(i, j)) return false;
    }
  }
  return true;
}

bool same_bits(const J6& a, const J6& b) { return a.a == b.a && same_bits(a.v, b.v); }

}  // namespace

TEST_CASE("jet_kernels_give_the_vector_expressions_results_bit_for_bit") {
  std::mt19937 rng(7);
  fixed::clear_saturation();
  for (int trial = 0; trial < 200; ++trial) {
    const J6 x = random_jet(rng);
    const J6 y = random_jet(rng);
    const Q20 c = random_entry(rng);
    CHECK(same_bits(x + y, J6(x.a + y.a, V6(x.v + y.v))));
    CHECK(same_bits(x - y, J6(x.a - y.a, V6(x.v - y.v))));
    CHECK(same_bits(x * y, J6(x.a * y.a, V6(y.a * x.v + x.a * y.v))));
    CHECK(same_bits(c * y, J6(c * y.a, V6(c * y.v))));
    CHECK(same_bits(x * c, J6(x.a * c, V6(x.v * c))));
  }
  CHECK(fixed::saturation_count() == 0);
}

// An integer coefficient of a Jet polynomial as its scalar (invariant.hpp's k(n)): the same value
// and derivatives as the product by the constant Jet n, bit for bit (its zero gradient's products
// are exact zeros, and n times a fixed-point value is exact), at any n the invariants use and at
// large ones, where both saturate alike.
TEST_CASE("an_integer_coefficient_scales_a_jet_as_the_constant_jet_multiplies_it") {
  STATIC_REQUIRE(std::is_same_v<ConstantFactorOf<J6>, Q20>);
  STATIC_REQUIRE(std::is_same_v<ConstantFactorOf<Jet<float, 6>>, float>);
  STATIC_REQUIRE(std::is_same_v<ConstantFactorOf<double>, double>);
  std::mt19937 rng(17);
  std::uint32_t saturated = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const J6 x = random_jet(rng);
    // Entries below 2: 4000 and −4000 take most products past Q11.20's ±2048.
    for (const int n : {-4000, -6, -4, -1, 0, 1, 2, 3, 5, 10, 12, 16, 1000, 4000}) {
      INFO("n " << n);
      fixed::clear_saturation();
      const J6 as_jet = J6(n) * x;
      const std::uint32_t saturated_as_jet = fixed::saturation_count();
      fixed::clear_saturation();
      const J6 as_scalar = ConstantFactorOf<J6>(n) * x;
      CHECK(same_bits(as_scalar, as_jet));
      CHECK(fixed::saturation_count() == saturated_as_jet);
      saturated += saturated_as_jet;
    }
  }
  CHECK(saturated > 0);
}

TEST_CASE("column_kernels_give_the_eigen_expressions_results_bit_for_bit") {
  std::mt19937 rng(11);
  fixed::clear_saturation();
  for (int trial = 0; trial < 50; ++trial) {
    const M6 a = random_matrix(rng);
    const M6 b = random_matrix(rng);
    const V6 x = random_vector(rng);
    const Q20 c = random_entry(rng);
    const Q20 s = random_entry(rng);
    const Q20 d = Q20(1.5) + abs(random_entry(rng));  // a divisor away from 0
    for (int p = 0; p < 6; ++p) {
      for (int q = 0; q < 6; ++q) CHECK(column_dot(a, p, b, q) == a.col(p).dot(b.col(q)));
      CHECK(column_squared_norm(a, p) == a.col(p).squaredNorm());
      CHECK(column_norm(a, p) == a.col(p).norm());
    }
    M6 rotated = a;
    rotate_columns(rotated, 1, 4, c, s);
    M6 expected = a;
    expected.col(1) = c * a.col(1) - s * a.col(4);
    expected.col(4) = s * a.col(1) + c * a.col(4);
    CHECK(same_bits(rotated, expected));

    // The SVD's rotation at 30 bits (fine_rotation.hpp): with c, s of the scalar shifted up, each
    // coefficient is the two-term dot product rounded once (product_sum.hpp's sum), within an ulp
    // of the expression that rounds both products.
    // A rotation's c, s are within ±1: a word at 30 bits.
    const Q20 cf = c * Q20(0.5);
    const Q20 sf = s * Q20(0.5);
    M6 finely = a;
    rotate_columns_fine(finely, 1, 4, FineRotation{cf.raw() * 1024, sf.raw() * 1024});
    M6 coarsely = a;
    rotate_columns(coarsely, 1, 4, cf, sf);
    for (int r = 0; r < 6; ++r) {
      fixed::ProductSum<Q20> new_p, new_q;
      new_p.add(cf, a(r, 1));
      new_p.subtract(sf, a(r, 4));
      new_q.add(sf, a(r, 1));
      new_q.add(cf, a(r, 4));
      expected(r, 1) = new_p.value();
      expected(r, 4) = new_q.value();
    }
    CHECK(same_bits(finely, expected));
    for (int k = 0; k < 36; ++k) CHECK(std::abs(finely(k).raw() - coarsely(k).raw()) <= 1);

    M6 reduced = a;
    subtract_scaled_column(reduced, 2, c, 0);
    expected = a;
    expected.col(2) -= c * a.col(0);
    CHECK(same_bits(reduced, expected));

    M6 scaled = a;
    scale_column(scaled, 1, c);
    expected = a;
    expected.col(1) *= c;
    CHECK(same_bits(scaled, expected));

    M6 divided = a;
    divide_column(divided, 3, a, d);
    expected = a;
    expected.col(3) = a.col(3) / d;
    CHECK(same_bits(divided, expected));

    M6 outer = M6::Zero();
    add_scaled_outer_product(outer, a, b, 5, d);
    const M6 eigen_outer = (a.col(5) / d) * b.col(5).transpose();
    CHECK(same_bits(outer, eigen_outer));

    CHECK(same_bits(matrix_product(a, b), M6(a * b)));
    CHECK(same_bits(matrix_product(a, x), V6(a * x)));
    CHECK(same_bits(scaled_matrix_product(c, a, x), V6(c * (a * x))));
  }
  CHECK(fixed::saturation_count() == 0);
}

TEST_CASE("a_dot_product_whose_partial_sum_leaves_the_range_is_exact_when_its_sum_is_in_range") {
  // 40 · 40 = 1600 twice is 3200, beyond Q11.20's 2048; the next two terms bring the sum back to 0.
  M6 a = M6::Zero();
  a(0, 0) = Q20(40);
  a(1, 0) = Q20(40);
  a(2, 0) = Q20(-40);
  a(3, 0) = Q20(-40);
  M6 b = M6::Zero();
  for (int r = 0; r < 4; ++r) b(r, 0) = Q20(40);
  fixed::clear_saturation();
  CHECK(column_dot(a, 0, b, 0) == Q20(0));
  CHECK(fixed::saturation_count() == 0);
  // The chain of the scalar's operators clamps the partial sum and counts it.
  Q20 chained = a(0, 0) * b(0, 0);
  for (int r = 1; r < 6; ++r) chained += a(r, 0) * b(r, 0);
  CHECK(fixed::saturation_count() > 0);
}

TEST_CASE("a_dot_product_out_of_range_is_clamped_and_counted") {
  M6 a = M6::Zero();
  for (int r = 0; r < 6; ++r) a(r, 0) = Q20(40);
  fixed::clear_saturation();
  CHECK(column_dot(a, 0, a, 0) == Q20::max());
  CHECK(fixed::saturation_count() == 1);
  for (int r = 0; r < 6; ++r) a(r, 1) = Q20(-40);
  fixed::clear_saturation();
  CHECK(column_dot(a, 0, a, 1) == Q20::lowest());
  CHECK(fixed::saturation_count() == 1);
}

TEST_CASE("floating_point_takes_the_eigen_expressions") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> entry(-2.0, 2.0);
  Eigen::Matrix<double, 6, 6> a;
  Eigen::Matrix<double, 6, 6> b;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      a(i, j) = entry(rng);
      b(i, j) = entry(rng);
    }
  }
  CHECK(column_dot(a, 2, b, 3) == a.col(2).dot(b.col(3)));
  CHECK(column_norm(a, 1) == a.col(1).norm());
  CHECK(matrix_product(a, b) == Eigen::Matrix<double, 6, 6>(a * b));
}

TEST_CASE("all_finite_is_eigens_for_floating_point_and_true_for_fixed_point") {
  Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Ones();
  CHECK(all_finite(v));
  v(3) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(all_finite(v));
  v(3) = std::numeric_limits<double>::infinity();
  CHECK_FALSE(all_finite(v));
  // Fixed point has no NaN or infinity: its overflows are counted instead.
  CHECK(all_finite(M6::Constant(Q20::max())));
}

TEST_CASE("a_default_jet_is_zero_with_a_zero_gradient_in_fixed_and_floating_point") {
  const J6 fixed_jet;
  CHECK(fixed_jet.a == Q20(0));
  CHECK(same_bits(fixed_jet.v, V6::Zero()));
  const J6 from_integer(3);
  CHECK(from_integer.a == Q20(3));
  CHECK(same_bits(from_integer.v, V6::Zero()));
  const Jet<float, 6> float_jet;
  CHECK(float_jet.a == 0.0F);
  CHECK(float_jet.v.isZero(0.0F));
}
