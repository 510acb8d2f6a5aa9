// ocmb.analyze and the classes of its result: Analysis with its Manipulability,
// Ellipsoid, Task, Hexapod, Capacity, CountingEstimate, RankDecision and
// Verdict (matrices as read-only numpy views, to_dict() the JSON report).
#include <cmath>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "common/number_text.hpp"
#include "ocmb/analysis/analysis.hpp"
#include "ocmb/io/report/report.hpp"

namespace ocmb::python {

namespace {

/// The verdict with its reasons in words (the report's).
struct PyVerdict {
  Verdict verdict;                   ///< the decision and its reason codes
  std::vector<std::string> reasons;  ///< the codes in words
};

Analysis AnalyzeFaults(const PyMechanism& m, const py::object& faults, const py::object& scenarios, double rank_tol,
                       const std::string& method) {
  const std::string where = "ocmb.analyze";
  const FaultSet set = Faults(m.loaded, faults, scenarios, where);
  const Options options = AnalysisOptions(rank_tol, method, where);
  py::gil_scoped_release release;
  return Analyze(m.loaded.mechanism, set, options);
}

void BindEllipsoids(py::module_& m) {
  py::class_<ManipulabilityRatios> mr(m, "Manipulability",
                                      "Products of the ellipsoids' semi-axes over nominal; 0 when unstable or the DOF drops.");
  mr.def_readonly("velocity_ratio", &ManipulabilityRatios::velocity_ratio, "Velocity ellipsoid over nominal.");
  mr.def_readonly("force_ratio", &ManipulabilityRatios::force_ratio,
                  "Force ellipsoid over nominal (1 / velocity_ratio); r of Ukidve, McInroy & Jafari for lost struts.");
  py::class_<Ellipsoid> e(m, "Ellipsoid",
                          "Semi-axes (descending) and principal directions (columns, dimensionless twists "
                          "[w; v/L]) of a velocity or force ellipsoid.");
  Vector(e, "semi_axes", &Ellipsoid::semi_axes, "Semi-axes, descending (dimensionless).");
  Matrix(e, "axes", &Ellipsoid::axes, "Principal directions, one column per semi-axis (6 x n).");
  Matrix(e, "unbounded_axes", &Ellipsoid::unbounded_axes,
         "Force ellipsoid: directions outside range(Jbar), held by the structure (6 x u).");
}

void BindTask(py::module_& m) {
  py::class_<TaskResult> t(m, "Task", "The required task coordinates after the faults: rank of S Jbar, "
                                      "availability, semi-axes.");
  t.def_property_readonly("required", [](const TaskResult& r) { return CoordinateNames(r.required); },
                          "Required task coordinates (all six when the file gives no task).");
  t.def_readonly("given", &TaskResult::given, "True when the file names a task.");
  t.def_property_readonly("rank", [](const TaskResult& r) { return r.rank.rank; }, "rank S Jbar.");
  t.def_readonly("available", &TaskResult::available, "rank S Jbar = |required| (or the nominal DOF kept).");
  Vector(t, "semi_axes", &TaskResult::semi_axes, "Singular values of S Jbar (dimensionless).");
  Vector(t, "nominal_semi_axes", &TaskResult::nominal_semi_axes, "The same without faults.");
  Matrix(t, "axes", &TaskResult::axes, "Directions of the semi-axes in task coordinates (columns).");
  Vector(t, "semi_axes_physical", &TaskResult::semi_axes_physical,
         "Semi-axes in physical_unit (empty when rows or actuators mix units).");
  Vector(t, "nominal_semi_axes_physical", &TaskResult::nominal_semi_axes_physical, "The same without faults.");
  t.def_readonly("physical_unit", &TaskResult::physical_unit, "e.g. 'rad/in'; '' when not homogeneous.");
  t.def_readonly("manipulability", &TaskResult::manipulability, "Product of the semi-axes (dimensionless).");
  t.def_readonly("manipulability_ratio", &TaskResult::manipulability_ratio, "Over the nominal mechanism's.");
}

void BindHexapod(py::module_& m) {
  py::class_<HexapodResult> h(m, "Hexapod", "Stewart-platform figures: inverse Jacobian M, ||M Jbar - T|| "
                                            "(paper eq. 32), strut lengths and stroke.");
  Matrix(h, "M", &HexapodResult::M, "Inverse Jacobian rows (eq. 29) of the still-actuated struts, file units.");
  h.def_readonly("residual_M_Jbar_minus_T", &HexapodResult::residual_M_Jbar_minus_T, "||M Jbar - T||_2 (eq. 32).");
  Vector(h, "strut_lengths", &HexapodResult::strut_lengths, "Strut lengths at the pose, length unit.");
  h.def_readonly("struts", &HexapodResult::strut_names, "Strut names, the entries of strut_lengths.");
  h.def_property_readonly(
      "within_stroke",
      [](const HexapodResult& r) -> py::object { return r.has_stroke ? py::object(py::bool_(r.within_stroke)) : py::object(py::none()); },
      "Every strut within its stroke at the pose; None when the file gives no stroke.");
}

void BindCapacity(py::module_& m) {
  py::class_<CapacityResult> cap(m, "Capacity", "Capacity after faults (docs/capacity.md), file "
                                                "units; a utilization no finite multiple reaches is inf.");
  cap.def("__repr__", [](const CapacityResult& c) {
    std::string s = "<ocmb.Capacity";
    if (c.load) s += " load " + PercentText(c.load_utilization) + (c.load_holds ? " (held)" : " (NOT held)");
    if (c.rates) s += std::string(c.load ? "," : "") + " rates " + PercentText(c.rate_utilization) +
                      (c.rates_reached ? " (reached)" : " (NOT reached)");
    return s + ">";
  });
  cap.def_readonly("load", &CapacityResult::load, "The file gives a load (the load_* figures mean something).");
  cap.def_readonly("rates", &CapacityResult::rates, "The file gives task rates (the rate_* figures mean something).");
  cap.def_readonly("actuators", &CapacityResult::actuators, "Every nominal active joint: the forces' entries.");
  Vector(cap, "actuator_forces", &CapacityResult::actuator_forces,
         "tau = T Jbar^T f for the load (NaN: free or lost actuator, 0: stuck).");
  Vector(cap, "nominal_actuator_forces", &CapacityResult::nominal_actuator_forces, "The same without faults.");
  cap.def_readonly("load_utilization", &CapacityResult::load_utilization, "t* at the worst load vertex.");
  cap.def_readonly("nominal_load_utilization", &CapacityResult::nominal_load_utilization, "The same without faults.");
  cap.def_readonly("load_holds", &CapacityResult::load_holds, "t* <= 1 at every load vertex.");
  cap.def_readonly("load_along_unactuated_motion", &CapacityResult::load_along_unactuated_motion,
                   "Unstable and the load pushes along the free motion (eq. 13).");
  cap.def_property_readonly("worst_load_vertex", [](const CapacityResult& r) { return Eigen::VectorXd(r.worst_load_vertex); },
                            "The load w = [torque; force] at the worst vertex.");
  cap.def_readonly("limiting", &CapacityResult::limiting, "Actuators at their force limit there, 'NAME (max)'.");
  cap.def_readonly("rate_utilization", &CapacityResult::rate_utilization, "t* at the worst rate vertex.");
  cap.def_readonly("nominal_rate_utilization", &CapacityResult::nominal_rate_utilization, "The same without faults.");
  cap.def_readonly("rates_reached", &CapacityResult::rates_reached, "t* <= 1 at every rate vertex.");
  Vector(cap, "worst_rate_vertex", &CapacityResult::worst_rate_vertex, "Task rates at the worst vertex.");
  cap.def_readonly("rate_limiting", &CapacityResult::rate_limiting, "Actuators at their rate limit there.");
}

// The counting estimate, the rank decisions and the verdict they lead to.
void BindDecisions(py::module_& m) {
  py::class_<CountingEstimate> ce(m, "CountingEstimate", "The paper's section 3.3 counting estimate: stable when n >= m1 + m2.");
  ce.def_readonly("n", &CountingEstimate::n, "Redundant constraints with only the position failures applied.");
  ce.def_readonly("m1", &CountingEstimate::m1, "Active joints lost to torque failures and lost chains.");
  ce.def_readonly("m2", &CountingEstimate::m2, "Independent constraints the lost chains imposed.");
  ce.def_readonly("stable", &CountingEstimate::stable, "n >= m1 + m2.");

  py::class_<RankDecision> rd(m, "RankDecision", "One rank decision and its margin (relative singular values).");
  rd.def_readonly("what", &RankDecision::what, "What is decided, e.g. 'stability'.");
  rd.def_readonly("matrix", &RankDecision::matrix, "On which matrix, e.g. 'J_Tp*R(J_Cp)'.");
  rd.def_readonly("rank", &RankDecision::rank, "The decided rank.");
  rd.def_readonly("smallest_kept", &RankDecision::smallest_kept, "Relative; inf when the rank is 0.");
  rd.def_readonly("largest_dropped", &RankDecision::largest_dropped, "Relative; 0 at full rank.");
  static const std::string kBandDoc = "Within " + PowerOfTen(kIllConditionedBand) + " x rank_tol of the threshold.";
  rd.def_readonly("ill_conditioned", &RankDecision::ill_conditioned, kBandDoc.c_str());
  rd.def("__repr__", [](const RankDecision& d) { return "<ocmb.RankDecision " + d.matrix + ": rank " + std::to_string(d.rank) + ">"; });

  py::class_<PyVerdict> v(m, "Verdict", "The fault-tolerance verdict with its reasons in words.");
  v.def_property_readonly("status", [](const PyVerdict& x) { return ToString(x.verdict.status); },
                          "'tolerated', 'not_tolerated' or 'indeterminate'.");
  v.def_property_readonly("tolerated", [](const PyVerdict& x) { return x.verdict.tolerated(); },
                          "True only when status is 'tolerated'.");
  v.def_readonly("reasons", &PyVerdict::reasons, "One sentence per criterion checked, as the report lists them.");
  v.def("__repr__", [](const PyVerdict& x) { return "<ocmb.Verdict " + ToString(x.verdict.status) + ">"; });
}

// What was analysed and the counts: joints, constraints, DOF, case.
void BindAnalysisSummary(py::class_<Analysis>& a) {
  a.def_readonly("mechanism", &Analysis::mechanism, "The mechanism's name.");
  a.def_readonly("length_unit", &Analysis::length_unit, "The file's length unit.");
  a.def_readonly("force_unit", &Analysis::force_unit, "The file's force unit.");
  a.def_readonly("faults", &Analysis::faults, "The fault set, canonical names.");
  a.def_readonly("characteristic_length", &Analysis::characteristic_length, "L, length unit.");
  a.def_readonly("rank_tol", &Analysis::rank_tol, "The relative tolerance of every rank decision.");
  a.def_readonly("method", &Analysis::method, "'fast' or 'dense'.");
  a.def_property_readonly("joints", &Analysis::joints, "One-axis joints of the present chains.");
  a.def_property_readonly("active", &Analysis::active, "Active one-axis joints (stuck actuators included).");
  a.def_property_readonly("passive", &Analysis::passive, "Passive one-axis joints.");
  a.def_property_readonly("constraints", &Analysis::constraints, "Rows of J_C.");
  a.def_property_readonly("stable", &Analysis::stable, "No task motion with the actuators locked.");
  a.def_property_readonly("dof", &Analysis::dof, "rank Jbar: the actuated degrees of freedom.");
  a.def_readonly("nominal_dof", &Analysis::nominal_dof, "The DOF without faults.");
  a.def_property_readonly("redundant_constraints", &Analysis::redundant_constraints, "Active joints minus columns of T.");
  a.def_property_readonly("case_number", &Analysis::case_number, "1: the actuators are unconstrained (T = I), 2: otherwise.");
  a.def_readonly("active_joints", &Analysis::active_names, "The rows of T.");
}

// T, Jbar, the ellipsoids, the motion left free and the internal forces.
void BindAnalysisMaps(py::class_<Analysis>& a) {
  Matrix(a, "T", &Analysis::T_file, "theta_a = T theta_bar (n_a x n_bar, orthonormal columns), file units.");
  Matrix(a, "T_projector", &Analysis::T_projector, "T T^T: basis-free.");
  Matrix(a, "Jbar", &Analysis::Jbar_file, "V = Jbar theta_bar (6 x n_bar; rows rx ry rz in rad, x y z in length).");
  a.def_readonly("velocity_ellipsoid", &Analysis::velocity, "Velocity ellipsoid {Jbar q : |q| = 1}, dimensionless.");
  a.def_readonly("force_ellipsoid", &Analysis::force, "Force ellipsoid, dimensionless.");
  a.def_readonly("manipulability", &Analysis::manipulability,
                 "The whole ellipsoids over nominal (Manipulability; see the manual, docs/optimize.md).");
  a.def_property_readonly(
      "unactuated_task_motion", [](const Analysis& x) -> const Eigen::MatrixXd& { return x.dimensionless.unactuated_task_motion; },
      py::return_value_policy::reference_internal,
      "Orthonormal dimensionless twists that move with the actuators locked (6 x r; empty when stable).");
  Matrix(a, "lost_motion", &Analysis::lost_motion, "Nominal mobility the faults took away (dimensionless twists, columns).");
  a.def_property_readonly("internal_redundant_dimension", &Analysis::internal_redundant_dimension,
                 "Redundant internal force directions.");
  a.def_property_readonly("internal_dependent_dimension", &Analysis::internal_dependent_dimension, "dim N(J_C^T).");
  Matrix(a, "actuator_null_directions", &Analysis::actuator_null_directions,
         "tau_eta directions (n_a x redundant), file units: torques that only make the chains fight.");
  a.def_property_readonly("internal_force_resolvable", &Analysis::internal_force_resolvable, "N(J_C^T) = {0}.");
}

// The task, hexapod and capacity figures, the rank margins, the verdict and the report.
void BindAnalysisFigures(py::class_<Analysis>& a) {
  a.def_readonly("task", &Analysis::task, "The task figures (Task).");
  a.def_property_readonly(
      "hexapod", [](const Analysis& x) -> const HexapodResult* { return x.hexapod ? &*x.hexapod : nullptr; },
      py::return_value_policy::reference_internal, "Hexapod figures (Hexapod), None for general chains.");
  a.def_property_readonly(
      "M", [](const Analysis& x) -> py::object {
        if (!x.hexapod) return py::none();
        return py::cast(x.hexapod->M);
      },
      "Hexapods: the inverse Jacobian (hexapod.M), None otherwise.");
  a.def_readonly("rank_margins", &Analysis::rank_margins, "Every rank decision with its margin (RankDecision).");
  a.def_readonly("ill_conditioned", &Analysis::ill_conditioned, "A decision behind the verdict is fragile.");
  a.def_property_readonly(
      "capacity", [](const Analysis& x) -> const CapacityResult* { return x.capacity ? &*x.capacity : nullptr; },
      py::return_value_policy::reference_internal,
      "Capacity figures (Capacity) when the file gives a load or task rates, else None.");
  a.def_readonly("counting_estimate", &Analysis::counting, "The paper's counting estimate (CountingEstimate).");
  a.def_property_readonly(
      "verdict",
      [](const Analysis& x) { return PyVerdict{x.verdict, io::VerdictReasons(x)}; },
      "The verdict (Verdict): status, tolerated, reasons in words.");
  a.def("to_dict", [](const Analysis& x) { return ToPython(io::ReportTree(x)); },
        "The JSON report (`ocmb analyze … --format json`) as a dict, equal to json.loads of it.");
  a.def("__repr__", [](const Analysis& x) {
    std::string faults;
    for (const std::string& f : x.faults) faults += (faults.empty() ? "" : ", ") + f;
    return "<ocmb.Analysis '" + x.mechanism + "' faults=[" + faults + "] dof=" + std::to_string(x.dof()) +
           " verdict=" + ToString(x.verdict.status) + ">";
  });
}

}  // namespace

void ExposeAnalysis(py::module_& m) {
  BindEllipsoids(m);
  BindTask(m);
  BindHexapod(m);
  BindCapacity(m);
  BindDecisions(m);

  py::class_<Analysis> a(m, "Analysis",
                         "One mechanism and fault set analysed (ocmb.analyze): DOF, T, Jbar, ellipsoids, internal "
                         "force, task, hexapod figures, rank margins, verdict. Matrices are read-only numpy arrays; "
                         "T and Jbar are in file units (angles in rad), ellipsoids dimensionless. to_dict() is the "
                         "JSON report.");
  BindAnalysisSummary(a);
  BindAnalysisMaps(a);
  BindAnalysisFigures(a);

  m.def("analyze", &AnalyzeFaults, py::arg("mechanism"), py::arg("faults") = py::none(), py::kw_only(),
        py::arg("scenarios") = py::none(), py::arg("rank_tol") = kDefaultRankTol, py::arg("method") = "fast",
        "Analyses the mechanism with the faults (a list of fault strings, e.g. ['strut4-top', 'strut2-actuator:torque'], "
        "or one comma-separated string) and the named scenarios of its file, as `ocmb analyze --fail … --scenario …`. "
        "method: 'fast' or 'dense'. Raises InputError for an unknown or contradictory fault.");
}

}  // namespace ocmb::python
