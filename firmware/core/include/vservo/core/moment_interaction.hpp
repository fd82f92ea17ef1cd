// Interaction matrix of a raw image moment: ṁ_ij = L_mij · (v, ω) for a camera moving with twist
// (v, ω) in front of a planar object 1/Z = A x + B y + C (Chaumette, "Image moments: a general and
// useful set of features for visual servoing", IEEE T-RO 20(4), 2004, for dense regions;
// Tahri & Chaumette, T-RO 21(6), 2005, for point sets). δ = 1 for a dense region, 0 for points:
//
//   v_x: −i(A m_ij + B m_{i−1,j+1} + C m_{i−1,j}) − δ A m_ij
//   v_y: −j(A m_{i+1,j−1} + B m_ij + C m_{i,j−1}) − δ B m_ij
//   v_z: (i + j + 3δ)(A m_{i+1,j} + B m_{i,j+1} + C m_ij) − δ C m_ij
//   ω_x: (i + j + 3δ) m_{i,j+1} + j m_{i,j−1}
//   ω_y: −(i + j + 3δ) m_{i+1,j} − i m_{i−1,j}
//   ω_z: i m_{i−1,j+1} − j m_{i+1,j−1}
//
// The row of an order-n moment reads moments of order n + 1: with order-6 sets, rows exist up to
// order 5.
#pragma once

#include <Eigen/Core>

#include "vservo/common/moment_set.hpp"
#include "vservo/core/plane.hpp"

namespace vservo {

template <typename S>
using InteractionRow = Eigen::Matrix<S, 1, 6>;

// Precondition: i, j >= 0 and i + j <= kMaxInteractionOrder.
template <typename S>
InteractionRow<S> moment_interaction_row(const MomentSet<S>& m, int i, int j, const Plane<S>& plane) {
  const S delta = m.kind == MomentKind::dense ? S(1) : S(0);
  const S si = S(i);
  const S sj = S(j);
  const S order_weight = S(i + j) + S(3) * delta;
  const S mij = m(i, j);
  InteractionRow<S> row;
  row(0) = -si * (plane.a * mij + plane.b * m(i - 1, j + 1) + plane.c * m(i - 1, j)) - delta * plane.a * mij;
  row(1) = -sj * (plane.a * m(i + 1, j - 1) + plane.b * mij + plane.c * m(i, j - 1)) - delta * plane.b * mij;
  row(2) = order_weight * (plane.a * m(i + 1, j) + plane.b * m(i, j + 1) + plane.c * mij) - delta * plane.c * mij;
  row(3) = order_weight * m(i, j + 1) + sj * m(i, j - 1);
  row(4) = -order_weight * m(i + 1, j) - si * m(i - 1, j);
  row(5) = si * m(i - 1, j + 1) - sj * m(i + 1, j - 1);
  return row;
}

}  // namespace vservo
