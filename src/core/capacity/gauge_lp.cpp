// The capacity gauges by COIN-OR CLP (gauge_lp.hpp).
//
// Columns: z (free), then t ≥ 0; objective t. Rows: E z = y (d rows), then
// (B z)_i − hi_i t ≤ 0 and (B z)_i − lo_i t ≥ 0 (n rows each). CLP's row price
// is ∂t*/∂rhs: c = the equality prices, and s_i = −(price of the upper row) −
// (price of the lower row), the Lagrange multipliers of the bounds.
#include "core/capacity/gauge_lp.hpp"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>
#include <limits>
#include <vector>

#include "ocmb/error.hpp"

namespace ocmb::lp {

namespace {
// CLP's feasibility tolerances, on bounds scaled to at most 1: well below the
// 1e-6 relative agreement with the facet form that the tests ask for.
constexpr double kTolerance = 1e-11;
}  // namespace

struct GaugeProgramme::Model {
  ClpSimplex simplex;
  int d = 0, n = 0;
};

GaugeProgramme::GaugeProgramme(const Eigen::MatrixXd& E, const Eigen::MatrixXd& B, const Eigen::VectorXd& lo,
                               const Eigen::VectorXd& hi)
    : model_(std::make_unique<Model>()), scale_(1) {
  const int d = static_cast<int>(E.rows()), m = static_cast<int>(E.cols()), n = static_cast<int>(lo.size());
  OCMB_DEMAND(hi.size() == n && (B.size() == 0 ? n == m : B.rows() == n && B.cols() == m));
  model_->d = d;
  model_->n = n;
  scale_ = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  if (!(scale_ > 0)) scale_ = 1;
  std::vector<int> rows, cols;
  std::vector<double> values;
  auto add = [&](int r, int c, double v) {
    if (v == 0) return;
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  };
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < m; ++c) add(r, c, E(r, c));
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < m; ++c) {
      const double b = B.size() == 0 ? (i == c ? 1.0 : 0.0) : B(i, c);
      add(d + i, c, b);
      add(d + n + i, c, b);
    }
    add(d + i, m, -hi[i] / scale_);
    add(d + n + i, m, -lo[i] / scale_);
  }
  const CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(),
                                static_cast<CoinBigIndex>(values.size()));
  const double inf = COIN_DBL_MAX;
  std::vector<double> col_lo(m + 1, -inf), col_hi(m + 1, inf), objective(m + 1, 0.0);
  col_lo[m] = 0;
  objective[m] = 1;
  std::vector<double> row_lo(d + 2 * n, 0.0), row_hi(d + 2 * n, 0.0);
  for (int i = 0; i < n; ++i) {
    row_lo[d + i] = -inf;    // (B z)_i − hi_i t ≤ 0
    row_hi[d + n + i] = inf; // (B z)_i − lo_i t ≥ 0
  }
  ClpSimplex& s = model_->simplex;
  s.setLogLevel(0);
  s.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(), row_hi.data());
  s.setPrimalTolerance(kTolerance);
  s.setDualTolerance(kTolerance);
}

GaugeProgramme::~GaugeProgramme() = default;

Gauge GaugeProgramme::Solve(const Eigen::VectorXd& y) {
  ClpSimplex& s = model_->simplex;
  const int d = model_->d, n = model_->n;
  OCMB_DEMAND(y.size() == d);
  for (int r = 0; r < d; ++r) s.setRowBounds(r, y[r] / scale_, y[r] / scale_);
  s.dual();
  // The dual simplex, started from a basis with free columns, can call a feasible
  // programme infeasible (seen on 16 of 1,357 random programmes): an answer other
  // than optimal is re-checked by the primal simplex from the slack basis.
  if (s.status() != 0) {
    s.allSlackBasis(true);
    s.primal();
  }
  Gauge g;
  if (s.status() == 1) {
    g.t = std::numeric_limits<double>::infinity();
    return g;
  }
  OCMB_DEMAND(s.status() == 0);  // t ≥ 0 bounds the objective: optimal or infeasible
  g.t = s.objectiveValue();
  const double* price = s.dualRowSolution();
  // Prices are per unit of the scaled right-hand side: c in y's own units is price / scale_.
  g.c.resize(d);
  for (int r = 0; r < d; ++r) g.c[r] = price[r] / scale_;
  g.s.resize(n);
  for (int i = 0; i < n; ++i) g.s[i] = -(price[d + i] + price[d + n + i]);
  return g;
}

}  // namespace ocmb::lp
