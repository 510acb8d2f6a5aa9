#include "design/design_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/number_text.hpp"
#include "ocmb/analysis/analysis.hpp"
#include "ocmb/error.hpp"
#include "ocmb/units.hpp"

namespace ocmb::design {

namespace {

struct NamedObjective {
  Objective objective;
  const char* name;
};
constexpr NamedObjective kObjectives[] = {
    {Objective::kR2Spread, "r2-spread"},
    {Objective::kWorstForceRatio, "worst-force-ratio"},
    {Objective::kWorstVelocityRatio, "worst-velocity-ratio"},
    {Objective::kOrder, "order"},
    {Objective::kWorstLoadUtilization, "worst-load-utilization"},
    {Objective::kTolerantWorkspace, "tolerant-workspace"},
};

}  // namespace

std::string ToString(Objective objective) {
  for (const NamedObjective& o : kObjectives)
    if (o.objective == objective) return o.name;
  return "?";
}

bool StringToObjective(const std::string& text, Objective* objective) {
  for (const NamedObjective& o : kObjectives)
    if (text == o.name) {
      *objective = o.objective;
      return true;
    }
  return false;
}

std::string ObjectiveNames() {
  std::string out;
  for (const NamedObjective& o : kObjectives) out += (out.empty() ? "" : ", ") + std::string(o.name);
  return out;
}

bool Maximised(Objective objective) {
  return objective == Objective::kWorstForceRatio || objective == Objective::kWorstVelocityRatio ||
         objective == Objective::kOrder || objective == Objective::kTolerantWorkspace;
}

// What the search sees of an unbounded utilization: finite, above every bounded one.
constexpr double kUnboundedUtilization = 1e6;

double Reported(Objective objective, double value) {
  if (objective == Objective::kWorstLoadUtilization && value >= kUnboundedUtilization)
    return std::numeric_limits<double>::infinity();  // unbounded, in words for the user
  return Maximised(objective) ? 0.0 - value : value;
}

namespace {
// The angle from a to b in the x-y plane, in (−π, π].
double AngleBetween(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
}
}  // namespace

Variables Variables::Symmetric(const HexapodSpec& spec, double pose_z) {
  Variables v;
  v.kind = Kind::kSymmetric;
  v.start = spec;
  const size_t n = spec.struts.size();
  double R_b = 0, R_t = 0, z_b = 0, z_t = 0;
  for (const StrutSpec& s : spec.struts) {
    R_b += s.p_BB_B.head<2>().norm() / static_cast<double>(n);
    R_t += s.p_PT_P.head<2>().norm() / static_cast<double>(n);
    z_b += s.p_BB_B.z() / static_cast<double>(n);
    z_t += s.p_PT_P.z() / static_cast<double>(n);
  }
  const StrutSpec &s0 = spec.struts[0], &s1 = spec.struts[1], &s2 = spec.struts[2 % n];
  const Vector3d mid = s0.p_BB_B + s1.p_BB_B;
  v.theta0 = std::atan2(mid.y(), mid.x());
  v.top_z = z_t;
  v.pose_z = pose_z;
  const double beta = std::abs(AngleBetween(s0.p_BB_B, s1.p_BB_B)), tau = std::abs(AngleBetween(s1.p_PT_P, s2.p_PT_P));
  v.symmetric_start = {R_b, R_t, beta, tau, pose_z + z_t - z_b};
  return v;
}

std::vector<double> Variables::Start() const {
  if (kind == Kind::kSymmetric) return symmetric_start;
  std::vector<double> x;
  const int per_point = kind == Kind::kPlanarPoints ? 2 : 3;
  for (const StrutSpec& s : start.struts)
    for (const Vector3d* p : {&s.p_BB_B, &s.p_PT_P}) x.insert(x.end(), p->data(), p->data() + per_point);
  return x;
}

std::vector<double> Variables::Lower() const {
  std::vector<double> x = Start();
  if (kind != Kind::kSymmetric) {
    for (double& v : x) v -= half_width;
    return x;
  }
  return {0.5 * x[0], 0.5 * x[1], 0.0, 0.0, 0.5 * x[4]};
}

std::vector<double> Variables::Upper() const {
  std::vector<double> x = Start();
  if (kind != Kind::kSymmetric) {
    for (double& v : x) v += half_width;
    return x;
  }
  const double pair = 2 * kPi / static_cast<double>(start.struts.size() / 2);  // a pair's share of the circle
  return {1.5 * x[0], 1.5 * x[1], pair, pair, 1.5 * x[4]};
}

HexapodSpec DesignOf(const Problem& problem, const std::vector<double>& x) {
  HexapodSpec spec = problem.variables.ToSpec(x);
  // 1 / step, an exact power of ten: round(v · inverse) / inverse is the double nearest the decimal.
  const double inverse = std::pow(10.0, -std::floor(std::log10(1e-9 * problem.file.characteristic_length)));
  const auto round = [&](Vector3d& p) {
    for (int i = 0; i < 3; ++i) p[i] = std::round(p[i] * inverse) / inverse;
  };
  for (StrutSpec& s : spec.struts) {
    round(s.p_BB_B);
    round(s.p_PT_P);
  }
  return spec;
}

HexapodSpec Variables::ToSpec(const std::vector<double>& x) const {
  HexapodSpec spec = start;
  if (kind != Kind::kSymmetric) {
    size_t i = 0;
    for (StrutSpec& s : spec.struts)
      for (Vector3d* p : {&s.p_BB_B, &s.p_PT_P}) {
        const bool planar = kind == Kind::kPlanarPoints;
        *p = Vector3d(x[i], x[i + 1], planar ? p->z() : x[i + 2]);  // planar: the start's z
        i += planar ? 2 : 3;
      }
    return spec;
  }
  const double R_b = x[0], R_t = x[1], beta = x[2], tau = x[3], h = x[4];
  const int m = static_cast<int>(spec.struts.size() / 2);
  const double z_b = pose_z + top_z - h;
  for (int i = 0; i < 2 * m; ++i) {
    const double theta = theta0 + 2 * kPi * (i / 2) / m, side = i % 2 ? 1.0 : -1.0;
    const double base = theta + side * beta / 2, top = theta + side * (kPi / m - tau / 2);
    spec.struts[i].p_BB_B = Vector3d(R_b * std::cos(base), R_b * std::sin(base), z_b);
    spec.struts[i].p_PT_P = Vector3d(R_t * std::cos(top), R_t * std::sin(top), top_z);
  }
  return spec;
}

Mechanism Candidate(const Problem& problem, const HexapodSpec& spec, const Pose& pose) {
  // The file's extras without its geometry, so that the home lengths are the candidate's.
  Mechanism extras = problem.file;
  extras.chains.clear();
  extras.hexapod.reset();
  return RebuildHexapod(extras, spec, pose);
}

namespace {

// Strut lengths no shorter than a tenth of L and within stroke at `pose`; adds the violations.
void CheckStruts(const Problem& problem, const Mechanism& m, const std::string& where, Figures& f) {
  const double L = problem.file.characteristic_length;
  const Eigen::VectorXd lengths = StrutLengths(*m.hexapod);
  for (size_t i = 0; i < m.hexapod->struts.size(); ++i) {
    const StrutGeometry& s = m.hexapod->struts[i];
    const double length = lengths[static_cast<Eigen::Index>(i)];
    if (length < problem.min_strut_length) {
      f.violation += (problem.min_strut_length - length) / L;
      f.violations.push_back(s.chain + " shorter than L/10 " + where);
    }
    if (!s.stroke) continue;
    const double d = length - s.home_length, lo = (*s.stroke)[0], hi = (*s.stroke)[1];
    if (d < lo || d > hi) {
      f.violation += std::max(lo - d, d - hi) / L;
      f.violations.push_back(s.chain + " out of stroke " + where);
    }
  }
}

// Σ_k of the squared coefficient of variation of r² over the k-sets (0: every k-set's r² equal).
std::vector<double> R2Variation(const std::vector<std::vector<double>>& r2_by_k) {
  std::vector<double> cv2;
  for (const std::vector<double>& r2 : r2_by_k) {
    if (r2.empty()) {
      cv2.push_back(0);
      continue;
    }
    double mean = 0;
    for (double x : r2) mean += x;
    mean /= static_cast<double>(r2.size());
    double v = 0;
    for (double x : r2) v += mean > 0 ? (x / mean - 1) * (x / mean - 1) : 0;
    cv2.push_back(v / static_cast<double>(r2.size()));
  }
  return cv2;
}

double ObjectiveValue(const Problem& problem, const Figures& f) {
  const std::vector<SizeResult>& sizes = f.scan.by_size;
  double least_force = std::numeric_limits<double>::infinity(), least_velocity = least_force,
         worst_load = 0;
  for (const SizeResult& z : sizes) {
    if (z.force_ratio.count > 0) least_force = std::min(least_force, z.force_ratio.min);
    if (z.velocity_ratio.count > 0) least_velocity = std::min(least_velocity, z.velocity_ratio.min);
    if (z.worst_load.found()) worst_load = std::max(worst_load, z.worst_load.value);
  }
  switch (problem.objective) {
    case Objective::kR2Spread: {
      double sum = 0;
      for (double c : f.r2_cv2) sum += c;
      return sum;
    }
    case Objective::kWorstForceRatio: return -least_force;
    case Objective::kWorstVelocityRatio: return -least_velocity;
    // The order first; within an order, the worst force ratio among the sets of that size (it moves
    // for every kind, where the task ratio of lost or free struts often does not), or for order 0
    // the tolerated share of the single faults. (w / (1 + w) keeps it below the next order.)
    case Objective::kOrder: {
      const int order = std::max(0, f.scan.fault_tolerance_order);
      double w = 0;
      if (order > 0 && sizes[static_cast<size_t>(order - 1)].force_ratio.count > 0)
        w = sizes[static_cast<size_t>(order - 1)].force_ratio.min;
      else if (order == 0 && !sizes.empty() && sizes[0].sets > sizes[0].skipped)
        w = static_cast<double>(sizes[0].tolerated) / static_cast<double>(sizes[0].sets - sizes[0].skipped);
      return -(order + w / (1 + w));
    }
    // An unbounded utilization (a load no finite multiple of the limits holds) ranks last but finite.
    case Objective::kWorstLoadUtilization:
      return std::isfinite(worst_load) ? std::min(worst_load, kUnboundedUtilization) : kUnboundedUtilization;
    case Objective::kTolerantWorkspace: return -f.tolerant_fraction;
  }
  return 0;
}

}  // namespace

Figures Evaluate(const Problem& problem, const HexapodSpec& spec) {
  Figures f;
  Mechanism m;
  std::vector<Mechanism> at_poses;
  try {
    m = Candidate(problem, spec, problem.pose);
    CheckStruts(problem, m, "at the pose", f);
    for (const Pose& p : problem.workspace) {
      at_poses.push_back(Candidate(problem, spec, p));
      CheckStruts(problem, at_poses.back(), "in the workspace", f);
    }
  } catch (const InputError& e) {  // a geometry the model rejects (a zero-length strut, a universal axis along it)
    f.violation += 1;
    f.violations.push_back(e.message());
    f.objective = std::numeric_limits<double>::infinity();
    return f;
  }
  const Kinematics nominal = Solve(m, ApplyFaults(m, {}), problem.scan.analysis);
  if (!nominal.stable || nominal.dof != problem.nominal_dof) {
    f.violation += 1;
    f.violations.push_back("the nominal mechanism is unstable or lost DOF");
  }
  if (f.violation > 0) {
    f.objective = std::numeric_limits<double>::infinity();
    return f;
  }
  std::vector<std::vector<double>> r2_by_k(static_cast<size_t>(problem.scan.max_faults));
  f.scan = Scan(m, problem.scan, [&](const SetResult& r) {
    if (!r.skipped) r2_by_k[r.faults.size() - 1].push_back(r.force_ratio * r.force_ratio);
  });
  f.r2_cv2 = R2Variation(r2_by_k);
  f.r2_cv2.resize(f.scan.by_size.size());
  if (problem.objective == Objective::kTolerantWorkspace && !at_poses.empty()) {
    int tolerant = 0;
    for (const Mechanism& at : at_poses)
      tolerant += Scan(at, problem.scan).fault_tolerance_order >= problem.scan.max_faults ? 1 : 0;
    f.tolerant_fraction = static_cast<double>(tolerant) / static_cast<double>(at_poses.size());
  }
  f.objective = ObjectiveValue(problem, f);
  return f;
}

namespace {

constexpr double kDefaultHalfWidth = 0.2;  // × L: `--vary points`
constexpr double kMinStrutLength = 0.1;    // × L

std::string Figure(double x) { return Significant(x, 6); }

// `points`, `planar-points` or either with `:D` (D in file length units, default 20 % of L):
// the half-width of the box.
double HalfWidth(const std::string& vary, double L) {
  const std::string name = vary.substr(0, vary.find(':'));
  if (vary == name) return kDefaultHalfWidth * L;
  {
    const std::string text = vary.substr(name.size() + 1);
    char* end = nullptr;
    const double D = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(D))
      throw InputError("--vary '" + vary + "': D must be a number (file length units), e.g. --vary points:0.05",
                       "command line");
    if (!(D > 0))
      throw InputError("--vary '" + vary + "': the bounds ±D exclude every point but the start; give D > 0",
                       "command line");
    return D;
  }
}

// The start must lie in the box (the symmetric fit of a platform that is not in pairs may not).
void CheckBoxHoldsStart(const Variables& v, const std::string& vary, const std::string& file) {
  const std::vector<double> x0 = v.Start(), lower = v.Lower(), upper = v.Upper();
  static const char* const kSymmetricNames[] = {"R_b", "R_t", "beta", "tau", "h"};
  const bool symmetric = v.kind == Variables::Kind::kSymmetric;
  for (size_t i = 0; i < x0.size(); ++i)
    if (!(lower[i] <= x0[i] && x0[i] <= upper[i]))
      throw InputError("--vary " + vary + ": the bounds exclude the start: " +
                           (symmetric ? std::string(kSymmetricNames[i]) : "variable " + std::to_string(i + 1)) +
                           " = " + Figure(x0[i]) + " is outside [" + Figure(lower[i]) + ", " + Figure(upper[i]) +
                           "]" +
                           (symmetric ? " (the struts are not in base and top pairs: strut 2j and 2j+1 share a base pair)"
                                      : ""),
                       file);
}

}  // namespace

Problem MakeProblem(const Mechanism& file_mechanism, const HexapodSpec& spec, const Pose& pose, const Request& request,
                    const std::string& file) {
  Problem p;
  p.file = file_mechanism;
  p.pose = pose;
  const double L = file_mechanism.characteristic_length;
  if (request.vary == "symmetric") {
    if (spec.struts.size() % 2 != 0)
      throw InputError("--vary symmetric pairs the struts: it needs an even number of them, not " +
                           std::to_string(spec.struts.size()),
                       file);
    p.variables = Variables::Symmetric(spec, file_mechanism.p_BO_B.z());
  } else {
    const std::string name = request.vary.substr(0, request.vary.find(':'));
    if (name != "points" && name != "planar-points")
      throw InputError("--vary '" + request.vary + "': unknown variable set; valid: points, points:D, planar-points, "
                       "planar-points:D, symmetric",
                       "command line");
    p.variables.kind = name == "planar-points" ? Variables::Kind::kPlanarPoints : Variables::Kind::kPoints;
    p.variables.start = spec;
    p.variables.half_width = HalfWidth(request.vary, L);
  }
  CheckBoxHoldsStart(p.variables, request.vary, file);
  p.objective = request.objective;
  p.scan = request.scan;
  p.scan.threads = 1;  // the optimiser calls the scan many times
  RequireValid(p.scan, "command line");
  if (p.scan.max_faults < 1)  // every objective is over the fault sets
    throw InputError("--max-faults 0 leaves nothing to design for: give K ≥ 1", "command line");
  p.min_strut_length = kMinStrutLength * L;
  if (request.workspace > 0) p.workspace = SampleWorkspace(spec, request.workspace, request.seed);
  if (p.objective == Objective::kTolerantWorkspace && p.workspace.empty())
    throw InputError("--objective tolerant-workspace needs the poses: add --workspace N", "command line");
  return p;
}

Figures CheckStart(Problem& p, const std::string& file) {
  const Analysis nominal = Analyze(p.file, {}, p.scan.analysis);
  p.nominal_dof = nominal.dof();
  if (!nominal.stable()) throw InputError("the start is unstable: optimize needs a stable mechanism to start from", file);
  const Figures f = Evaluate(p, p.variables.ToSpec(p.variables.Start()));
  if (p.objective == Objective::kWorstLoadUtilization && !f.scan.load)
    throw InputError("--objective worst-load-utilization needs a load and actuator force limits in the file "
                     "(load: {mass: …}, limits: {force: …}; see the manual, docs/capacity.md)",
                     file);
  if (f.violation > 0) {
    std::string why;
    for (const std::string& v : f.violations) why += (why.empty() ? "" : "; ") + v;
    throw InputError("the start violates the constraints (" + why + "); optimize starts from a feasible design", file);
  }
  return f;
}

}  // namespace ocmb::design
