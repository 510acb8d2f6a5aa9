#include "ocmb/analysis.hpp"

#include <cmath>
#include <cstdio>

#include "ocmb/error.hpp"
#include "ocmb/fast.hpp"
#include "ocmb/hexapod.hpp"

namespace ocmb {

Kinematics Solve(const Mechanism& mechanism, const FaultedState& state, const Options& options) {
  if (options.method == Method::kDense) return SolveDense(mechanism, state, options);
  return FastAnalyzer(mechanism, options).Solve(state);
}

namespace {

std::string Fixed(double value, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string CoordinateList(const std::vector<int>& coordinates) {
  std::string out;
  for (size_t i = 0; i < coordinates.size(); ++i)
    out += (i ? ", " : "") + std::string(kTaskCoordinateNames[coordinates[i]]);
  return out;
}

// Physical units: D_V = diag(1,1,1,L,L,L) on V, D_a = L on prismatic actuator rates.
void ToPhysical(const Mechanism& m, const Kinematics& k, Analysis& a) {
  const double L = m.characteristic_length;
  const Eigen::Index n_a = k.J.cols();
  VectorXd D_a(n_a);
  for (Eigen::Index i = 0; i < n_a; ++i) D_a[i] = k.active_is_prismatic[i] ? L : 1.0;
  VectorXd D_V(6);
  D_V << 1, 1, 1, L, L, L;
  a.T = Orthonormalize(D_a.asDiagonal() * k.T);
  // D_a⁻¹ T_phys = T' G with G = T'ᵀ D_a⁻¹ T_phys, so J̄_phys = D_V J̄' G.
  const MatrixXd G = k.T.transpose() * D_a.cwiseInverse().asDiagonal() * a.T;
  a.Jbar = D_V.asDiagonal() * k.Jbar * G;
  CanonicalBasis(a.T, a.Jbar);
  a.T_projector = a.T * a.T.transpose();
  // τ_η directions: the orthogonal complement of range(T) in physical rates.
  a.actuator_null_directions =
      RightAnnihilator(FullSvd(a.T.transpose()), static_cast<int>(a.T.cols()));
  FixSigns(a.actuator_null_directions);
}

void Ellipsoids(const Kinematics& k, Analysis& a) {
  const Svd svd = FullSvd(k.Jbar);
  const int dof = k.dof;
  MatrixXd axes = svd.U.leftCols(dof);
  FixSigns(axes);
  a.velocity.semi_axes = svd.s.head(dof);
  a.velocity.axes = axes;
  a.force.semi_axes = svd.s.head(dof).cwiseInverse();
  a.force.axes = axes;
  a.force.unbounded_axes = svd.U.rightCols(6 - dof);
  FixSigns(a.force.unbounded_axes);
}

// Task semi-axes in file units when the rows and the actuators are each of one kind.
void PhysicalTaskUnits(const Mechanism& m, const Kinematics& k, const std::vector<int>& rows,
                       const VectorXd& semi_axes, VectorXd& physical, std::string& unit) {
  const std::string rate_unit = TaskRateUnit(rows, k.active_is_prismatic, m.length_unit);
  if (rate_unit.empty()) return;
  const bool rotational = rows.empty() || rows[0] < 3, prismatic = k.active_is_prismatic[0];
  const double L = m.characteristic_length;
  const double row_scale = rotational ? 1.0 : L, column_scale = prismatic ? L : 1.0;
  physical = semi_axes * (row_scale / column_scale);
  unit = rate_unit;
}

double Manipulability(const VectorXd& semi_axes, int count) {
  double product = 1;
  for (int i = 0; i < count && i < semi_axes.size(); ++i) product *= semi_axes[i];
  return product;
}

void Hexapod(const Mechanism& m, Analysis& a) {
  const HexapodGeometry& g = *m.hexapod;
  HexapodResult h;
  // Rows of M: the struts whose actuator is still active, in T's row order.
  std::vector<std::string> actuated;
  for (const std::string& name : a.active_names) actuated.push_back(name.substr(0, name.find('-')));
  h.M = InverseJacobian(g, m.p_BO_B, actuated);
  h.residual_M_Jbar_minus_T = SpectralNorm(h.M * a.Jbar - a.T);
  const VectorXd lengths = StrutLengths(g);
  h.strut_lengths = lengths;
  for (size_t i = 0; i < g.struts.size(); ++i) {
    h.strut_names.push_back(g.struts[i].chain);
    if (!g.struts[i].stroke) continue;
    h.has_stroke = true;
    const double d = lengths[i] - g.struts[i].home_length;
    const auto [lo, hi] = *g.struts[i].stroke;
    const double slack = 1e-9 * g.struts[i].home_length;
    if (d < lo - slack || d > hi + slack) {
      h.within_stroke = false;
      h.out_of_stroke.push_back(g.struts[i].chain + " at " + Fixed(d, 4) + " " + m.length_unit +
                                " from home, outside [" + Fixed(lo, 4) + ", " + Fixed(hi, 4) + "]");
    }
  }
  a.hexapod = h;
}

CountingEstimate Counting(const Mechanism& m, const FaultSet& faults, const Options& options) {
  CountingEstimate c;
  FaultSet stuck_only;
  for (const Fault& f : faults)
    if (f.kind == FaultKind::kStuck) stuck_only.push_back(f);
  c.n = Solve(m, ApplyFaults(m, stuck_only), options).redundant_constraints;
  const FaultedState state = ApplyFaults(m, faults);
  for (size_t ch = 0; ch < m.chains.size(); ++ch) {
    const Chain& chain = m.chains[ch];
    int axis = 0;
    for (const Joint& j : chain.joints) {
      for (const Axis& ax : j.axes) {
        if (ax.active && (state.chain_lost[ch] || !state.active[ch][axis])) ++c.m1;
        ++axis;
      }
    }
    if (state.chain_lost[ch]) {
      const MatrixXd J_i = ChainJacobian(chain, m.p_BO_B, m.characteristic_length);
      const Svd svd = FullSvd(J_i);
      c.m2 += 6 - DecideRank("chain_mobility", "J_i", svd.s, SpectralNorm(J_i), options.rank_tol).rank;
    }
  }
  c.stable = c.n >= c.m1 + c.m2;
  return c;
}

void Decide(const Mechanism& m, Analysis& a) {
  Verdict& v = a.verdict;
  bool ok = true;
  if (a.stable) {
    v.reasons.push_back("stable: no task motion is possible with the actuators locked");
  } else {
    ok = false;
    v.reasons.push_back("unstable: with every actuator locked the payload can still move, along " +
                        std::to_string(a.kinematics.unactuated_task_motion.cols()) +
                        " direction(s) (see unactuated_task_motion)");
  }
  if (a.task.given) {
    if (a.task.available) {
      v.reasons.push_back("required task coordinates " + CoordinateList(a.task.required) +
                          " remain available (rank S·J̄ = " + std::to_string(a.task.rank.rank) + ")");
    } else {
      ok = false;
      v.reasons.push_back("required task coordinates " + CoordinateList(a.task.required) +
                          " are not all available: rank S·J̄ = " + std::to_string(a.task.rank.rank) +
                          " < " + std::to_string(a.task.required.size()));
    }
  } else if (a.dof == a.nominal_dof) {
    v.reasons.push_back("no task given: the nominal " + std::to_string(a.nominal_dof) + " DOF are kept");
  } else {
    ok = false;
    v.reasons.push_back("no task given, so every nominal DOF is required: DOF dropped from " +
                        std::to_string(a.nominal_dof) + " to " + std::to_string(a.dof));
  }
  if (m.min_manipulability_ratio > 0) {
    const bool enough = a.task.manipulability_ratio >= m.min_manipulability_ratio;
    ok = ok && enough;
    v.reasons.push_back(std::string(enough ? "" : "too little manipulability: ") +
                        "task manipulability ratio " + Fixed(a.task.manipulability_ratio) +
                        (enough ? " ≥ " : " < ") + "the required " + Fixed(m.min_manipulability_ratio));
  }
  if (a.hexapod && a.hexapod->has_stroke && !a.hexapod->within_stroke) {
    ok = false;
    for (const std::string& s : a.hexapod->out_of_stroke) v.reasons.push_back("out of stroke: " + s);
  }
  if (a.counting.stable != a.stable)
    v.reasons.push_back(std::string("note: the counting estimate (n ≥ m1 + m2) says ") +
                        (a.counting.stable ? "stable" : "unstable") +
                        "; the numerical test above decides");
  if (a.ill_conditioned)
    v.reasons.push_back("ill-conditioned: a rank decision lies within 1e3 × rank_tol of its "
                        "threshold; the verdict may be decided by rounding (see rank_margins)");
  v.tolerated = ok;
}

}  // namespace

TaskReference MakeTaskReference(const Mechanism& m, const Kinematics& nominal, double rank_tol) {
  TaskReference ref;
  ref.given = !m.task_required.empty();
  ref.rows = ref.given ? m.task_required : std::vector<int>{0, 1, 2, 3, 4, 5};
  ref.nominal_dof = nominal.dof;
  ref.min_ratio = m.min_manipulability_ratio;
  // The nominal figures are their own reference: rank first, then manipulability.
  ref.nominal_rank = static_cast<int>(ref.rows.size());
  const TaskFigures t = EvaluateTask(nominal, ref, rank_tol);
  ref.nominal_rank = t.rank.rank;
  ref.nominal_manipulability = Manipulability(t.semi_axes, ref.nominal_rank);
  return ref;
}

std::string TaskRateUnit(const std::vector<int>& rows, const std::vector<bool>& active_is_prismatic,
                         const std::string& length_unit) {
  bool rotational = true, translational = true;
  for (int r : rows) (r < 3 ? translational : rotational) = false;
  bool prismatic = true, revolute = true;
  for (bool p : active_is_prismatic) (p ? revolute : prismatic) = false;
  if (!(rotational || translational) || !(prismatic || revolute) || active_is_prismatic.empty()) return "";
  return std::string(rotational ? "rad" : length_unit) + "/" + (prismatic ? length_unit : std::string("rad"));
}

TaskFigures EvaluateTask(const Kinematics& k, const TaskReference& ref, double rank_tol) {
  TaskFigures t;
  MatrixXd SJbar(ref.rows.size(), k.Jbar.cols());
  for (size_t r = 0; r < ref.rows.size(); ++r) SJbar.row(r) = k.Jbar.row(ref.rows[r]);
  const Svd svd = FullSvd(SJbar);
  t.rank = DecideRank("task", "S*Jbar", svd.s, k.scale_J, rank_tol);
  // Semi-axes past the decided rank are zero: rounding noise is not manipulability.
  t.semi_axes = VectorXd::Zero(ref.rows.size());
  t.semi_axes.head(t.rank.rank) = svd.s.head(t.rank.rank);
  t.axes = svd.U;
  FixSigns(t.axes);
  t.available = ref.given ? t.rank.rank == static_cast<int>(ref.rows.size()) : k.dof == ref.nominal_dof;
  t.manipulability = Manipulability(t.semi_axes, ref.nominal_rank);
  t.manipulability_ratio = ref.nominal_manipulability > 0 ? t.manipulability / ref.nominal_manipulability : 0;
  return t;
}

bool Tolerated(const Kinematics& k, const TaskFigures& task, const TaskReference& ref) {
  return k.stable && task.available && (ref.min_ratio <= 0 || task.manipulability_ratio >= ref.min_ratio);
}

bool VerdictIllConditioned(const Kinematics& k, const TaskFigures& task) {
  return k.rank_J_Cp.ill_conditioned || k.rank_unactuated.ill_conditioned ||
         k.rank_constrained.ill_conditioned || k.rank_Jbar.ill_conditioned || task.rank.ill_conditioned;
}

Analysis Analyze(const Mechanism& mechanism, const FaultSet& faults, const Options& options) {
  const Mechanism& m = mechanism;
  Analysis a;
  a.mechanism = m.name;
  a.length_unit = m.length_unit;
  for (const Fault& f : faults) a.faults.push_back(FaultName(m, f));
  a.characteristic_length = m.characteristic_length;
  a.rank_tol = options.rank_tol;

  a.method = ToString(options.method);
  const Kinematics nominal = Solve(m, ApplyFaults(m, {}), options);
  a.kinematics = Solve(m, ApplyFaults(m, faults), options);
  const Kinematics& k = a.kinematics;
  a.joints = static_cast<int>(k.joint_names.size());
  a.active = static_cast<int>(k.active_ids.size());
  a.passive = static_cast<int>(k.passive_ids.size());
  a.constraints = k.constraints();
  a.stable = k.stable;
  a.dof = k.dof;
  a.nominal_dof = nominal.dof;
  a.redundant_constraints = k.redundant_constraints;
  a.case_number = k.case_number;
  for (int id : k.active_ids) a.active_names.push_back(k.joint_names[id]);
  ToPhysical(m, k, a);
  Ellipsoids(k, a);
  a.internal_redundant_dimension = k.redundant_constraints;
  a.internal_dependent_dimension = k.dependent_constraints;
  a.internal_force_resolvable = k.dependent_constraints == 0;

  const TaskReference ref = MakeTaskReference(m, nominal, options.rank_tol);
  const TaskFigures figures = EvaluateTask(k, ref, options.rank_tol);
  const TaskFigures nominal_figures = EvaluateTask(nominal, ref, options.rank_tol);
  TaskResult& t = a.task;
  t.given = ref.given;
  t.required = ref.rows;
  t.rank = figures.rank;
  t.semi_axes = figures.semi_axes;
  t.axes = figures.axes;
  t.available = figures.available;
  t.manipulability = figures.manipulability;
  t.manipulability_ratio = figures.manipulability_ratio;
  t.nominal_semi_axes = nominal_figures.semi_axes;
  PhysicalTaskUnits(m, k, t.required, t.semi_axes, t.semi_axes_physical, t.physical_unit);
  PhysicalTaskUnits(m, nominal, t.required, t.nominal_semi_axes, t.nominal_semi_axes_physical, t.physical_unit);

  if (m.hexapod) Hexapod(m, a);

  a.rank_margins = {k.rank_J_Cp, k.rank_unactuated, k.rank_constrained, k.rank_Jbar, t.rank,
                    k.rank_J_C};
  // Resolvability (the last decision) is reported but does not decide the verdict.
  a.ill_conditioned = VerdictIllConditioned(k, figures);
  a.counting = Counting(m, faults, options);
  Decide(m, a);
  // The reasons above explain the one rule that the scan applies too.
  const bool stroke_ok = !a.hexapod || a.hexapod->within_stroke;
  OCMB_DEMAND(a.verdict.tolerated == (Tolerated(k, figures, ref) && stroke_ok));
  return a;
}

}  // namespace ocmb
