// Capacity after faults: the gauges of two zonotopes by hyperplane shifting.
//
// A zonotope Z = {G x : lo ≤ x ≤ hi} in R^d (lo < 0 < hi, G spanning R^d) is
// {y : c·y ≤ h(c)} over the unit normals c of the hyperplanes spanned by d − 1
// independent generators (both signs), with h(c) = Σ_i max(lo_i c·g_i, hi_i c·g_i).
// So its gauge is max_c c·y / h(c), and for y = y0 + D δ over a box |δ_k| ≤ 1
// the worst vertex of each facet is c·y0 + Σ_k |c·D_k|: the box costs one
// term per half-width, not one pass per vertex. Any unit c gives a lower bound
// (Z lies in its half-space), the facet normals give the exact value.
#include "ocmb/capacity/capacity.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/capacity/gauge_lp.hpp"
#include "core/numerics/small_qr.hpp"
#include "ocmb/error.hpp"
#include "ocmb/units.hpp"

namespace ocmb {

using small::Index;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kDependent = 1e-12;  // relative residual below which generators are dependent
constexpr double kAtLimit = 1e-9;     // |c·g_i| / |g_i| above which generator i is at a bound of a facet
constexpr double kTie = 1e-10;        // relative: facets closer than this are tied, and so are vertex signs

// The sign of x with a tie (|x| ≤ kTie·scale) going to +1, so that a vertex does not
// depend on rounding.
double SignOf(double x, double scale) { return x < -kTie * scale ? -1.0 : 1.0; }

inline double Dot(const double* a, const double* b, Index n) {
  double sum = 0;
  for (Index k = 0; k < n; ++k) sum += a[k] * b[k];
  return sum;
}

// v ← v − Σ_j q_j (q_j·v) over the first `count` columns of Q, twice (Kahan–Parlett:
// twice is enough for orthogonality to working precision).
inline void Orthogonalize(const small::Matrix& Q, Index count, double* v) {
  const Index d = Q.rows();
  for (int pass = 0; pass < 2; ++pass)
    for (Index j = 0; j < count; ++j) {
      const double* q = &Q(0, j);
      const double p = Dot(q, v, d);
      for (Index k = 0; k < d; ++k) v[k] -= p * q[k];
    }
}

// Calls visit(c) with the unit normal c of every hyperplane spanned by d − 1
// linearly independent columns of G (d × n), subsets in lexicographic order; a
// dependent prefix prunes every subset that extends it. d = 1: c = [1], once.
// Plain loops: d and n are small, and this is a scan's inner loop.
template <class Visit>
void ForEachFacetNormal(const small::Matrix& G, Visit&& visit) {
  const Index d = G.rows(), n = G.cols();
  small::Vector c(d);
  if (d == 1) {
    c[0] = 1;
    visit(c);
    return;
  }
  small::Matrix Q(d, d - 1);  // orthonormal basis of the chosen generators' span
  Index candidate[small::kMax];
  Index depth = 0;
  candidate[0] = 0;
  while (depth >= 0) {
    const Index i = candidate[depth];
    if (i > n - (d - 1 - depth)) {  // too few generators left for this depth: back up
      --depth;
      continue;
    }
    ++candidate[depth];
    const double* g = &G(0, i);
    double* v = &Q(0, depth);
    for (Index k = 0; k < d; ++k) v[k] = g[k];
    Orthogonalize(Q, depth, v);
    const double residual = std::sqrt(Dot(v, v, d));
    if (!(residual > kDependent * std::sqrt(Dot(g, g, d)))) continue;
    for (Index k = 0; k < d; ++k) v[k] /= residual;
    if (depth < d - 2) {
      ++depth;
      candidate[depth] = i + 1;
      continue;
    }
    // The normal: the coordinate axis farthest from span(Q), made orthogonal to it.
    Index axis = 0;
    double farthest = -1;
    for (Index r = 0; r < d; ++r) {
      double near = 0;
      for (Index j = 0; j < d - 1; ++j) near += Q(r, j) * Q(r, j);
      if (1 - near > farthest) {
        farthest = 1 - near;
        axis = r;
      }
    }
    for (Index k = 0; k < d; ++k) c[k] = k == axis ? 1 : 0;
    Orthogonalize(Q, d - 1, c.data());
    const double norm = std::sqrt(Dot(c.data(), c.data(), d));
    for (Index k = 0; k < d; ++k) c[k] /= norm;
    visit(c);
  }
}

// h(c) and h(−c) of the zonotope {G x : lo ≤ x ≤ hi}, with s_i = c·g_i kept.
struct Support {
  double plus = 0, minus = 0;
};
Support SupportOf(const small::Matrix& G, const small::Vector& c, const Range* bounds, small::Vector& s) {
  Support h;
  const Index d = G.rows();
  for (Index i = 0; i < G.cols(); ++i) {
    const double si = s[i] = Dot(&G(0, i), c.data(), d);
    h.plus += si > 0 ? bounds[i].max * si : bounds[i].min * si;
    h.minus += si > 0 ? -bounds[i].min * si : -bounds[i].max * si;
  }
  return h;
}

// z = J̄ c (6 × d times d), column by column.
inline void TwistOf(const Eigen::Ref<const Eigen::MatrixXd>& Jbar, const small::Vector& c, Vector6d& z) {
  z.setZero();
  for (Index j = 0; j < Jbar.cols(); ++j)
    for (Index k = 0; k < 6; ++k) z[k] += Jbar(k, j) * c[j];
}

// The best facet so far: t = value / support on side `sign` of normal c.
struct Best {
  double t = 0;
  small::Vector c;
  double sign = 1;
  bool found = false;
  void Offer(double value, double support, const small::Vector& normal, double side) {
    if (!(support > 0)) return;  // cannot happen for a full-dimensional Z; guards rounding
    const double candidate = std::max(0.0, value / support);
    // Ties (symmetric mechanisms) go to the first facet, whatever the rounding.
    if (!found || candidate > t * (1 + kTie)) {
      t = candidate;
      c = normal;
      sign = side;
      found = true;
    }
  }
};

// The generators at a bound on the best facet: bit i of at_max (at_min) when
// x_i must sit at hi_i (lo_i) for G x to reach it. `index[i]` is generator i's slot.
void AtLimits(const small::Matrix& G, const Best& best, const Index* index, std::uint64_t* at_max,
              std::uint64_t* at_min) {
  *at_max = *at_min = 0;
  if (!best.found || best.t == 0) return;
  for (Index i = 0; i < G.cols(); ++i) {
    const double s = best.sign * G.col(i).dot(best.c), norm = G.col(i).norm();
    if (!(std::abs(s) > kAtLimit * norm) || index[i] >= 64) continue;
    (s > 0 ? *at_max : *at_min) |= std::uint64_t{1} << index[i];
  }
}

// The free actuators' rows of T as generators (columns), their bounds and slots.
struct FreeActuators {
  small::Matrix T_free;  // n_free × n̄
  Range force[small::kMax], velocity[small::kMax];
  Index slot[small::kMax];
  Index count = 0;
};
void GatherFree(const Eigen::Ref<const Eigen::MatrixXd>& T, const ActuatorSlot* slots, FreeActuators& out) {
  out.count = 0;
  for (Index i = 0; i < T.rows(); ++i) {
    if (slots[i].stuck) continue;
    out.force[out.count] = slots[i].force;
    out.velocity[out.count] = slots[i].velocity;
    out.slot[out.count] = i;
    ++out.count;
  }
  out.T_free.resize(out.count, T.cols());
  for (Index j = 0; j < out.count; ++j) out.T_free.row(j) = T.row(out.slot[j]);
}

// What the structure holds reaches no actuator: the load, and each axis of its box.
void ReachingLoad(const Eigen::Ref<const Eigen::MatrixXd>& Jbar, const CapacityProblem& p, Vector6d& f,
                  Vector6d& half_width) {
  f = HeldByStructure(Jbar, p.f) ? Vector6d::Zero() : p.f;
  half_width = p.f_half_width;
  for (int k = 0; k < 6; ++k)
    if (half_width[k] > 0 && HeldByStructure(Jbar, Vector6d::Unit(k))) half_width[k] = 0;
}

// Load: t* of every vertex of f + f_half_width box in {Tᵀ τ : τ ∈ Box}, eq. (19).
void LoadGauge(const FreeActuators& free, const Eigen::Ref<const Eigen::MatrixXd>& Jbar,
               const CapacityProblem& p, CapacityFigures& out) {
  const Index n_bar = Jbar.cols();
  if (n_bar == 0) return;  // no DOF: the structure holds every load
  const small::Matrix G = free.T_free.transpose();  // n̄ × n_free
  Vector6d f, half_width;
  ReachingLoad(Jbar, p, f, half_width);
  Best best;
  small::Vector s(free.count);
  Vector6d z;
  ForEachFacetNormal(G, [&](const small::Vector& c) {
    TwistOf(Jbar, c, z);                         // c·J̄ᵀf = (J̄ c)·f
    const double a = z.dot(f), e = z.cwiseAbs().dot(half_width);
    const Support h = SupportOf(G, c, free.force, s);
    best.Offer(a + e, h.plus, c, 1);
    best.Offer(e - a, h.minus, c, -1);
  });
  out.load_utilization = best.t;
  if (!best.found) return;
  TwistOf(Jbar, best.c, z);  // the vertex: f − J̄-worst δ, i.e. w + δ with δ_k = −sign·sign(z_k)·hw_k
  const double scale = z.cwiseAbs().maxCoeff();
  for (int k = 0; k < 6; ++k) out.worst_load_sign[k] = SignOf(-best.sign * z[k], scale);
  AtLimits(G, best, free.slot, &out.at_max, &out.at_min);
}

// Rates: t* of every vertex of the rate box (centre ± half-widths) in
// {[S J̄ T_freeᵀ; N_freeᵀ] θ̇ : θ̇ ∈ VBox}: the box [ẋ; 0] sits in the first `task` rows.
void RateGauge(const FreeActuators& free, const Eigen::Ref<const Eigen::MatrixXd>& Jbar,
               const CapacityProblem& p, const std::vector<int>& rows, CapacityFigures& out) {
  const Index n_bar = Jbar.cols(), n = free.count, task = static_cast<Index>(rows.size());
  // N_free: the last n − n̄ columns of Q in T_free = Q R.
  small::Matrix X = free.T_free;
  small::Vector tau;
  small::FactorColumns(X, n_bar, tau);
  small::Matrix N = small::Matrix::Zero(n, n - n_bar);
  N.bottomRows(n - n_bar).setIdentity();
  small::MultiplyQ(X, n_bar, tau, N);
  small::Matrix G(task + n - n_bar, n);
  for (Index i = 0; i < n; ++i) {  // generator i: [S J̄ (row i of T_free)ᵀ; row i of N_free]
    for (Index k = 0; k < task; ++k) {
      double sum = 0;
      for (Index j = 0; j < n_bar; ++j) sum += Jbar(rows[k], j) * free.T_free(i, j);
      G(k, i) = sum;
    }
    for (Index k = 0; k < n - n_bar; ++k) G(task + k, i) = N(i, k);
  }
  Best best;
  small::Vector s(n);
  ForEachFacetNormal(G, [&](const small::Vector& c) {
    const double a = p.rate_centre.size() == 0 ? 0.0 : c.head(task).dot(p.rate_centre.head(task));
    const double e = c.head(task).cwiseAbs().dot(p.rate_half_width.head(task));
    const Support h = SupportOf(G, c, free.velocity, s);
    best.Offer(a + e, h.plus, c, 1);
    best.Offer(e - a, h.minus, c, -1);
  });
  out.rate_utilization = best.t;
  if (!best.found) return;
  const double scale = best.c.head(task).cwiseAbs().maxCoeff();
  for (Index k = 0; k < task; ++k) out.worst_rate_sign[k] = SignOf(best.sign * best.c[k], scale);
  AtLimits(G, best, free.slot, &out.rate_at_max, &out.rate_at_min);
}


// --- The route by linear programme (gauge_lp.hpp) ---------------------------

constexpr double kAtLimitLp = 1e-7;  // |s_i| / max |s| above which a bound's multiplier is not rounding

// The free actuators on the heap: any count.
struct FreeRows {
  Eigen::MatrixXd T_free;  // n_free × n̄
  Eigen::VectorXd force_lo, force_hi, velocity_lo, velocity_hi;
  std::vector<Index> slot;
};
FreeRows GatherFreeRows(const Eigen::Ref<const Eigen::MatrixXd>& T, const ActuatorSlot* slots) {
  FreeRows out;
  for (Index i = 0; i < T.rows(); ++i)
    if (!slots[i].stuck) out.slot.push_back(i);
  const Index n = static_cast<Index>(out.slot.size());
  out.T_free.resize(n, T.cols());
  out.force_lo.resize(n), out.force_hi.resize(n), out.velocity_lo.resize(n), out.velocity_hi.resize(n);
  for (Index j = 0; j < n; ++j) {
    const ActuatorSlot& a = slots[out.slot[j]];
    out.T_free.row(j) = T.row(out.slot[j]);
    out.force_lo[j] = a.force.min, out.force_hi[j] = a.force.max;
    out.velocity_lo[j] = a.velocity.min, out.velocity_hi[j] = a.velocity.max;
  }
  return out;
}

// The worst vertex of the box centre ± half_width (only the axes with a
// half-width vary) by one programme per vertex; ties go to the first.
template <class Centre>
lp::Gauge WorstVertex(lp::GaugeProgramme& programme, const Centre& centre, const Eigen::VectorXd& half_width,
                      const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& right_hand_side) {
  std::vector<Index> varied;
  for (Index k = 0; k < half_width.size(); ++k)
    if (half_width[k] > 0) varied.push_back(k);
  lp::Gauge best;
  bool found = false;
  for (std::uint32_t signs = 0; signs < (1u << varied.size()); ++signs) {
    Eigen::VectorXd vertex = centre;
    for (size_t b = 0; b < varied.size(); ++b) vertex[varied[b]] += (signs >> b & 1 ? -1 : 1) * half_width[varied[b]];
    lp::Gauge g = programme.Solve(right_hand_side(vertex));
    if (!found || g.t > best.t * (1 + kTie)) {
      best = std::move(g);
      found = true;
    }
  }
  return best;
}

void AtLimitsLp(const lp::Gauge& g, const std::vector<Index>& slot, std::uint64_t* at_max, std::uint64_t* at_min) {
  *at_max = *at_min = 0;
  if (!(g.t > 0) || !std::isfinite(g.t) || g.s.size() == 0) return;
  const double largest = g.s.cwiseAbs().maxCoeff();
  for (Index i = 0; i < g.s.size(); ++i) {
    if (!(std::abs(g.s[i]) > kAtLimitLp * largest) || slot[i] >= 64) continue;
    (g.s[i] > 0 ? *at_max : *at_min) |= std::uint64_t{1} << slot[i];
  }
}

void LoadGaugeLp(const FreeRows& free, const Eigen::Ref<const Eigen::MatrixXd>& Jbar, const CapacityProblem& p,
                 CapacityFigures& out) {
  if (Jbar.cols() == 0) return;  // no DOF: the structure holds every load
  Vector6d f, half_width;
  ReachingLoad(Jbar, p, f, half_width);
  lp::GaugeProgramme programme(free.T_free.transpose(), Eigen::MatrixXd(), free.force_lo, free.force_hi);
  const Eigen::VectorXd centre = f, widths = half_width;
  const lp::Gauge g = WorstVertex(programme, centre, widths,
                                  [&](const Eigen::VectorXd& w) -> Eigen::VectorXd { return Jbar.transpose() * w; });
  out.load_utilization = g.t;
  if (!(g.t > 0) || !std::isfinite(g.t)) return;
  const Vector6d z = Jbar * g.c;  // as the facet route: w-sign = −sign(z_k)
  const double scale = z.cwiseAbs().maxCoeff();
  for (int k = 0; k < 6; ++k) out.worst_load_sign[k] = SignOf(-z[k], scale);
  AtLimitsLp(g, free.slot, &out.at_max, &out.at_min);
}

void RateGaugeLp(const FreeRows& free, const Eigen::Ref<const Eigen::MatrixXd>& Jbar, const CapacityProblem& p,
                 const std::vector<int>& rows, CapacityFigures& out) {
  const Index task = static_cast<Index>(rows.size());
  Eigen::MatrixXd SJbar(task, Jbar.cols());
  for (Index k = 0; k < task; ++k) SJbar.row(k) = Jbar.row(rows[k]);
  lp::GaugeProgramme programme(SJbar, free.T_free, free.velocity_lo, free.velocity_hi);
  const Eigen::VectorXd centre =
      p.rate_centre.size() == 0 ? Eigen::VectorXd::Zero(task) : Eigen::VectorXd(p.rate_centre.head(task));
  const Eigen::VectorXd widths = p.rate_half_width.head(task);
  const lp::Gauge g =
      WorstVertex(programme, centre, widths, [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return x; });
  out.rate_utilization = g.t;
  if (!(g.t > 0) || !std::isfinite(g.t)) return;
  const double scale = g.c.cwiseAbs().maxCoeff();
  for (Index k = 0; k < task; ++k) out.worst_rate_sign[k] = SignOf(g.c[k], scale);
  AtLimitsLp(g, free.slot, &out.rate_at_max, &out.rate_at_min);
}

}  // namespace

bool HeldByStructure(const Eigen::Ref<const Eigen::MatrixXd>& Jbar, const Vector6d& f) {
  double reached = 0, most = 0;  // |J̄ᵀ f|², ‖J̄‖²_F |f|²; loops: no temporaries on a cycle
  for (Index j = 0; j < Jbar.cols(); ++j) {
    double dot = 0;
    for (Index k = 0; k < 6; ++k) {
      dot += Jbar(k, j) * f[k];
      most += Jbar(k, j) * Jbar(k, j);
    }
    reached += dot * dot;
  }
  return reached <= kHeldByStructure * kHeldByStructure * most * f.squaredNorm();
}

Vector6d LoadWrench(const Mechanism& m) {
  Vector6d w = Vector6d::Zero();
  if (!m.load) return w;
  const PayloadLoad& l = *m.load;
  const Vector3d F_B = l.mass * l.force_per_newton * l.g_B;
  const Vector3d p_OC_B = m.R_BP * l.p_PC_P;
  w.head<3>() = p_OC_B.cross(F_B);
  w.tail<3>() = F_B;
  return w + l.wrench_B;
}

CapacityProblem MakeCapacityProblem(const Mechanism& m) {
  CapacityProblem p;
  const double L = m.characteristic_length;
  const Vector6d D_V = TwistScale(L);  // f' = D_V f (units.hpp)
  if (m.load) {
    p.load = true;
    p.f = -D_V.cwiseProduct(LoadWrench(m));
    p.f_half_width = D_V.cwiseProduct(m.load->disturbance);
  }
  if (m.task_rates.size() > 0) {
    OCMB_DEMAND(m.task_rates.size() == static_cast<Eigen::Index>(m.task_required.size()));
    p.rates = true;
    p.rate_half_width.resize(m.task_rates.size());
    for (Eigen::Index k = 0; k < m.task_rates.size(); ++k)
      p.rate_half_width[k] = m.task_rates[k] / D_V[m.task_required[k]];  // V' = D_V⁻¹ V
  }
  return p;
}

void ActuatorSlots(const Mechanism& m, const FaultedState& state, std::vector<ActuatorSlot>& slots) {
  slots.clear();
  const double L = m.characteristic_length;
  for (size_t c = 0; c < m.chains.size(); ++c) {
    if (state.chain_lost[c]) continue;
    int axis = 0;
    for (const Joint& joint : m.chains[c].joints) {
      for (const Axis& a : joint.axes) {
        if (state.active[c][axis]) {
          const double scale = ActuatorRateScale(a.kind == AxisKind::kPrismatic, L);
          ActuatorSlot s;
          if (a.force_limit) s.force = Range{a.force_limit->min * scale, a.force_limit->max * scale};
          if (a.velocity_limit) s.velocity = Range{a.velocity_limit->min / scale, a.velocity_limit->max / scale};
          s.stuck = state.stuck[c][axis];
          slots.push_back(s);
        }
        ++axis;
      }
    }
  }
}

GaugeRoute ChooseGaugeRoute(Eigen::Index generators, Eigen::Index dimension, int vertices) {
  if (generators > small::kMax) return GaugeRoute::kLinearProgramme;
  const double programme = vertices * (kVertexMicros + kVertexMicrosPerGenerator * static_cast<double>(generators));
  // C(generators, dimension − 1) × kFacetMicros, stopping once past the programme's cost.
  const Eigen::Index r = std::min(dimension - 1, generators - dimension + 1);
  double facets = kFacetMicros;
  for (Eigen::Index i = 1; i <= r && facets <= programme; ++i)
    facets = facets * static_cast<double>(generators - r + i) / static_cast<double>(i);
  return facets <= programme ? GaugeRoute::kFacets : GaugeRoute::kLinearProgramme;
}

CapacityFigures EvaluateCapacity(const Eigen::Ref<const Eigen::MatrixXd>& T,
                                 const Eigen::Ref<const Eigen::MatrixXd>& Jbar,
                                 const Eigen::Ref<const Eigen::MatrixXd>& unactuated, const ActuatorSlot* slots,
                                 const CapacityProblem& p, const std::vector<int>& task_rows, bool task_available,
                                 GaugeRoute route) {
  OCMB_DEMAND(T.cols() == Jbar.cols());
  CapacityFigures out;
  out.worst_rate_sign.setOnes(static_cast<Index>(task_rows.size()));
  Index n_free = 0;
  for (Index i = 0; i < T.rows(); ++i) n_free += slots[i].stuck ? 0 : 1;
  const Index n_bar = T.cols(), task = static_cast<Index>(task_rows.size());
  auto by_facets = [&](Index dimension, const auto& half_widths) {
    int vertices = 1;
    for (Index k = 0; k < half_widths.size(); ++k) vertices *= half_widths[k] > 0 ? 2 : 1;
    return route == GaugeRoute::kFacets ||
           (route == GaugeRoute::kAuto && ChooseGaugeRoute(n_free, dimension, vertices) == GaugeRoute::kFacets);
  };
  const bool load_by_facets = by_facets(n_bar, p.f_half_width);
  const bool rates_by_facets = by_facets(task + n_free - n_bar, p.rate_half_width);
  FreeActuators free;
  FreeRows rows;
  if ((p.load && load_by_facets) || (p.rates && rates_by_facets)) {
    OCMB_DEMAND(n_free <= small::kMax);  // the stuck ones are not gathered
    GatherFree(T, slots, free);
  }
  if ((p.load && !load_by_facets) || (p.rates && !rates_by_facets)) rows = GatherFreeRows(T, slots);
  if (p.load) {
    // Eq. (13): a load with a component along the unactuated motion cannot be resisted.
    const double scale = p.f.norm() + p.f_half_width.sum();
    for (Index j = 0; j < unactuated.cols(); ++j) {
      const double along = std::abs(unactuated.col(j).dot(p.f)) + unactuated.col(j).cwiseAbs().dot(p.f_half_width);
      if (along > 1e-9 * scale) out.load_along_unactuated_motion = true;
    }
    if (out.load_along_unactuated_motion) out.load_utilization = kInfinity;
    else if (load_by_facets) LoadGauge(free, Jbar, p, out);
    else LoadGaugeLp(rows, Jbar, p, out);
  }
  if (p.rates) {
    OCMB_DEMAND(p.rate_half_width.size() == static_cast<Index>(task_rows.size()) &&
                (p.rate_centre.size() == 0 || p.rate_centre.size() == p.rate_half_width.size()));
    // Only actuated motion counts: an unstable set does not control its task motion.
    if (!task_available || unactuated.cols() > 0) out.rate_utilization = kInfinity;
    else if (rates_by_facets) RateGauge(free, Jbar, p, task_rows, out);
    else RateGaugeLp(rows, Jbar, p, task_rows, out);
  }
  return out;
}

}  // namespace ocmb
