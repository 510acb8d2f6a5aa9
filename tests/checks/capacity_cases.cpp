// Writes seeded random capacity problems with ocmb's answers, as JSON, for
// tests/checks/capacity_lp_test.py to check against linear programmes built from the
// paper's dense form (eq. 11 for loads, J_C θ̇ = 0 for rates) and solved by scipy.
//
// Each case: the dense J_T and J_C (dimensionless), the active and passive
// joints, the stuck actuators, dimensionless limits, the load box and the rate
// box, and ocmb's utilizations from Analyze (dense and fast) and from
// SetEvaluator::Evaluate and the route by linear programme (GaugeRoute); with two or more task rows, the radii of the rate-set
// slice by the first two (RateSliceRadii) along a few directions. Usage: capacity_cases [COUNT] > cases.json
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "test_util.hpp"

using namespace ocmb;
using nlohmann::json;

namespace {

json Matrix(const MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    rows.push_back(row);
  }
  return rows;
}

json Vector(const VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

json Utilization(double t) { return std::isfinite(t) ? json(t) : json(nullptr); }

// Random limits on every active axis (asymmetric, min < 0 < max), a load with
// 0–3 disturbed components and, with a task, rates.
void Requirements(Mechanism& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> low(0.3, 3), unit(-1, 1);
  for (Chain& c : m.chains)
    for (Joint& j : c.joints)
      for (Axis& a : j.axes) {
        if (!a.active) continue;
        a.force_limit = Range{-low(rng), low(rng)};
        a.velocity_limit = Range{-low(rng), low(rng)};
      }
  PayloadLoad load;
  load.mass = std::uniform_real_distribution<double>(0, 0.3)(rng);
  load.p_PC_P = 0.2 * Vector3d(unit(rng), unit(rng), unit(rng));
  load.g_B = Vector3d(0, 0, -9.80665);
  for (int i = 0; i < 6; ++i) load.wrench_B[i] = 0.5 * unit(rng);
  const int disturbed = std::uniform_int_distribution<int>(0, 3)(rng);
  for (int d = 0; d < disturbed; ++d) load.disturbance[std::uniform_int_distribution<int>(0, 5)(rng)] = 0.3 * low(rng);
  m.load = load;
  std::vector<int> rows;
  for (int r = 0; r < 6; ++r)
    if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) rows.push_back(r);
  if (rows.empty()) rows.push_back(std::uniform_int_distribution<int>(0, 5)(rng));
  if (rows.size() > 3) rows.resize(3);
  m.task_required = rows;
  m.task_rates.resize(static_cast<Eigen::Index>(rows.size()));
  for (Eigen::Index k = 0; k < m.task_rates.size(); ++k) m.task_rates[k] = 0.5 * low(rng);
}

json Case(const std::string& name, const Mechanism& m, const FaultSet& faults) {
  const FaultedState state = ApplyFaults(m, faults);
  Options dense_options;
  dense_options.method = Method::kDense;
  const Kinematics k = SolveDense(m, state, dense_options);
  const Analysis dense = Analyze(m, faults, dense_options), fast = Analyze(m, faults, {});
  if (dense.ill_conditioned || fast.ill_conditioned || !dense.capacity || !fast.capacity) return nullptr;
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  const SetFigures e = analyzer.Evaluate(state, ref);
  std::vector<ActuatorSlot> slots;
  ActuatorSlots(m, state, slots);
  const CapacityProblem p = MakeCapacityProblem(m);
  json c;
  c["name"] = name;
  c["stable"] = k.stable;
  c["task_available"] = dense.task.available;
  c["redundant"] = k.redundant_constraints;
  c["J_T"] = Matrix(MatrixXd(k.J_T));
  c["J_C"] = Matrix(MatrixXd(k.J_C));
  c["active"] = k.active_ids;
  c["passive"] = k.passive_ids;
  json stuck = json::array(), force = json::array(), velocity = json::array();
  for (const ActuatorSlot& s : slots) {
    stuck.push_back(s.stuck);
    force.push_back({s.force.min, s.force.max});
    velocity.push_back({s.velocity.min, s.velocity.max});
  }
  c["stuck"] = stuck;
  c["force_limits"] = force;
  c["velocity_limits"] = velocity;
  c["f"] = Vector(p.f);
  c["f_half_width"] = Vector(p.f_half_width);
  c["task_rows"] = m.task_required;
  c["rates"] = Vector(p.rate_half_width);
  // The linear programme's route (GaugeRoute), whatever the actuator count.
  const Kinematics& kd = fast.dimensionless;
  const CapacityFigures lp = EvaluateCapacity(kd.T, kd.Jbar, kd.unactuated_task_motion, slots.data(), p, ref.rows,
                                              fast.task.available && ref.given, GaugeRoute::kLinearProgramme);
  c["actuators"] = slots.size();
  c["load_utilization"] = {Utilization(dense.capacity->load_utilization), Utilization(fast.capacity->load_utilization),
                           Utilization(e.load_utilization), Utilization(lp.load_utilization)};
  c["rate_utilization"] = {Utilization(dense.capacity->rate_utilization), Utilization(fast.capacity->rate_utilization),
                           Utilization(e.rate_utilization), Utilization(lp.rate_utilization)};
  // The worst vertices, dimensionless: f of the load vertex, ẋ of the rate vertex.
  const double L = m.characteristic_length;
  Vector6d D_V;
  D_V << 1, 1, 1, L, L, L;
  c["worst_f"] = Vector(-D_V.cwiseProduct(fast.capacity->worst_load_vertex));
  VectorXd rate = fast.capacity->worst_rate_vertex;
  for (Eigen::Index i = 0; i < rate.size(); ++i)
    if (m.task_required[i] >= 3) rate[i] /= L;
  c["worst_rate"] = Vector(rate);
  // The rate-set slice (plot --capacity) by the plane of the first two task rows, in
  // file units (rad/s, length unit/s) along a few directions, not all unit.
  if (m.task_required.size() >= 2) {
    const std::array<int, 2> rows{m.task_required[0], m.task_required[1]};
    std::vector<Eigen::Vector2d> directions;
    for (int i = 0; i < 5; ++i) directions.emplace_back(std::cos(0.9 + 1.3 * i), 0.5 * std::sin(0.9 + 1.3 * i));
    json slice;
    slice["rows"] = rows;
    json d = json::array();
    for (const Eigen::Vector2d& v : directions) d.push_back({v.x(), v.y()});
    slice["directions"] = d;
    slice["radii"] = RateSliceRadii(m, faults, fast.dimensionless, fast.task.available, rows, directions);
    c["rate_slice"] = slice;
  }
  c["L"] = L;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 400;
  const int large_count = argc > 2 ? std::atoi(argv[2]) : count / 40;
  std::mt19937 rng(20261215);
  json cases = json::array();
  for (int trial = 0; static_cast<int>(cases.size()) < count && trial < 20 * count; ++trial) {
    Mechanism m;
    if (trial % 2 == 0) {
      m = test::RandomMechanism(rng);
    } else {
      const int struts = std::uniform_int_distribution<int>(6, 10)(rng);
      const HexapodSpec spec = test::RandomPlatform(struts, rng);
      m = BuildHexapod(spec, spec.home, "platform");
    }
    Requirements(m, rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    const json c = Case("trial " + std::to_string(trial), m, faults);
    if (!c.is_null()) cases.push_back(c);
  }
  // Platforms of 30–60 struts: beyond the facets' reach (> 48 actuators) or
  // past their limit, so the route by linear programme answers every figure.
  for (int trial = 0, large = 0; large < large_count && trial < count; ++trial) {
    const int struts = std::uniform_int_distribution<int>(30, 60)(rng);
    const HexapodSpec spec = test::RandomPlatform(struts, rng);
    Mechanism m = BuildHexapod(spec, spec.home, "platform");
    Requirements(m, rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    const json c = Case("large trial " + std::to_string(trial), m, faults);
    if (!c.is_null()) {
      cases.push_back(c);
      ++large;
    }
  }
  std::cout << cases.dump() << "\n";
  return 0;
}
