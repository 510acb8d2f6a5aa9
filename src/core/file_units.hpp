#pragma once
// T and J̄ from the dimensionless problem to file units (include/ocmb/units.hpp
// for D_V and D_a), one rule for Analyze and the per-cycle Controller: written
// for any Eigen matrix type, so the controller's fixed-capacity matrices
// allocate nothing.
#include <algorithm>
#include <vector>

#include "ocmb/units.hpp"

namespace ocmb {

/// T' (n_a × n̄, orthonormal columns) and J̄' (6 × n̄) to file units (paper
/// eq. 9–10 with θ̇_a = D_a θ̇'_a and V = D_V V'): T_file is an orthonormal basis
/// of D_a range(T'), D_a T' = T_file R, so J̄_file = D_V J̄' R⁻¹ = D_V J̄' G with
/// G = T'ᵀ D_a⁻¹ T_file. `prismatic` has one entry per row of T'.
template <class MT, class MJ, class MTFile, class MJFile>
void ToFileUnits(const MT& T, const MJ& Jbar, const std::vector<bool>& prismatic, double L, MTFile& T_file,
                 MJFile& Jbar_file) {
  const auto n_a = T.rows(), n_bar = T.cols();
  const bool all_prismatic = std::all_of(prismatic.begin(), prismatic.end(), [](bool p) { return p; });
  const bool none_prismatic = std::none_of(prismatic.begin(), prismatic.end(), [](bool p) { return p; });
  if (all_prismatic || none_prismatic) {  // D_a = s I: T' is orthonormal in file units too, G = I / s
    T_file = T;
    Jbar_file = Jbar;
    if (all_prismatic && n_a > 0) Jbar_file /= L;
  } else {
    T_file = T;
    for (decltype(T.rows()) i = 0; i < n_a; ++i) T_file.row(i) *= ActuatorRateScale(prismatic[i], L);
    // Modified Gram–Schmidt, twice ("twice is enough"): D_a T' has full column rank.
    for (int pass = 0; pass < 2; ++pass) {
      for (decltype(T.cols()) j = 0; j < n_bar; ++j) {
        for (decltype(T.cols()) i = 0; i < j; ++i) T_file.col(j) -= T_file.col(j).dot(T_file.col(i)) * T_file.col(i);
        T_file.col(j).normalize();
      }
    }
    MTFile D_inverse_T = T_file;
    for (decltype(T.rows()) i = 0; i < n_a; ++i) D_inverse_T.row(i) /= ActuatorRateScale(prismatic[i], L);
    MTFile G(n_bar, n_bar);
    G.noalias() = T.transpose().lazyProduct(D_inverse_T);
    Jbar_file.resize(Jbar.rows(), n_bar);
    Jbar_file.noalias() = Jbar.lazyProduct(G);
  }
  Jbar_file.bottomRows(3) *= L;
}

}  // namespace ocmb
