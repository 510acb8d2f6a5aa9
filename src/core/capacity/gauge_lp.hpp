#pragma once
// The capacity gauges as linear programmes (docs/capacity.md),
// for mechanisms whose facet enumeration would be too long: many actuators.
//
//   t*(y) = min t  s.t.  E z = y,  lo_i t ≤ (B z)_i ≤ hi_i t   (lo_i < 0 < hi_i)
//
// Load (eq. 17–19): z = τ_free, E = T_freeᵀ, B = I, y = J̄ᵀ f.
// Rates: z = q̄, E = S J̄, B = T_free, y = ẋ.
// Its dual, max c·y s.t. Σ_i max(lo_i s_i, hi_i s_i) ≤ 1 with Bᵀ s = Eᵀ c, is
// the facet form of capacity.cpp: c is the normal of the facet that limits y,
// s_i > 0 (< 0) where actuator i sits at hi_i (lo_i). Solved by COIN-OR CLP's
// dual simplex, warm-started from the previous basis: the vertices of a load or
// rate box differ only in the right-hand side.
#include <Eigen/Dense>
#include <memory>

namespace ocmb::lp {

struct Gauge {
  double t = 0;        ///< t*(y); +inf when no finite t reaches y
  Eigen::VectorXd c;   ///< the equality rows' multipliers: the limiting facet's normal, c·y = t
  Eigen::VectorXd s;   ///< the bound rows' multipliers: Bᵀ s = Eᵀ c
};

class GaugeProgramme {
 public:
  /// B empty: the identity (z is the actuators' own vector).
  GaugeProgramme(const Eigen::MatrixXd& E, const Eigen::MatrixXd& B, const Eigen::VectorXd& lo,
                 const Eigen::VectorXd& hi);
  ~GaugeProgramme();
  GaugeProgramme(const GaugeProgramme&) = delete;
  GaugeProgramme& operator=(const GaugeProgramme&) = delete;

  Gauge Solve(const Eigen::VectorXd& y);

 private:
  struct Model;
  std::unique_ptr<Model> model_;
  double scale_;  // the largest |bound|: the programme is solved on bounds / scale_, y / scale_
};

}  // namespace ocmb::lp
