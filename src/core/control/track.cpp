#include "ocmb/control/track.hpp"

#include "ocmb/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/number_text.hpp"
#include "ocmb/error.hpp"
#include "ocmb/units.hpp"

namespace ocmb {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Vector6d = Eigen::Matrix<double, 6, 1>;

bool IsRotation(int coordinate) { return coordinate < 3; }

MatrixXd Rows(const MatrixXd& A, const std::vector<int>& rows) {
  MatrixXd out(rows.size(), A.cols());
  for (size_t r = 0; r < rows.size(); ++r) out.row(static_cast<Eigen::Index>(r)) = A.row(rows[r]);
  return out;
}

std::string Format(double value) { return Significant(value, 4); }

}  // namespace

// --- task rows and units -----------------------------------------------------

TaskRows SelectTaskRows(const Analysis& analysis, const std::vector<int>& coordinates) {
  const Kinematics& k = analysis.dimensionless;
  TaskRows t;
  t.coordinates = coordinates;
  const MatrixXd SJbar_dimensionless = Rows(k.Jbar, coordinates);
  const VectorXd s = FullSvd(SJbar_dimensionless).s;
  const double threshold = analysis.rank_tol * k.scale_J;  // the product rule, as EvaluateTask
  while (t.rank < s.size() && s[t.rank] > threshold) ++t.rank;

  t.unit = TaskRateUnit(coordinates, k.active_is_prismatic, analysis.length_unit);
  t.physical = !t.unit.empty();
  if (t.physical) {
    t.SJbar = Rows(analysis.Jbar_file, coordinates);
  } else {
    t.SJbar = SJbar_dimensionless;
    t.unit = "1";
  }
  return t;
}

std::array<int, 2> DefaultCoordinatePair(const Mechanism& m) {
  if (m.task_required.size() == 2) return {m.task_required[0], m.task_required[1]};
  return {0, 1};
}

std::string ForceUnit(const std::string& velocity_unit) {
  const size_t slash = velocity_unit.find('/');
  if (slash == std::string::npos) return velocity_unit;
  const std::string numerator = velocity_unit.substr(0, slash), denominator = velocity_unit.substr(slash + 1);
  // τ̄ = J̄ᵀ f: task force per actuator force is the inverse unit; rad is 1
  // (a torque per unit force is a length).
  if (numerator == "rad" && denominator == "rad") return "1";
  if (denominator == "rad") return "1/" + numerator;
  if (numerator == "rad") return denominator;
  return denominator + "/" + numerator;
}

// --- 2-D task ellipses ----------------------------------------------------------

std::string ToString(EllipseKind kind) { return kind == EllipseKind::kVelocity ? "velocity" : "force"; }

bool StringToEllipseKind(const std::string& text, EllipseKind* kind) {
  if (text == "velocity") *kind = EllipseKind::kVelocity;
  else if (text == "force") *kind = EllipseKind::kForce;
  else return false;
  return true;
}

PlaneEllipse TaskPlaneEllipse(const TaskRows& rows, EllipseKind kind) {
  OCMB_DEMAND(rows.SJbar.rows() == 2);
  PlaneEllipse e;
  e.kind = kind;
  e.rank = std::min(rows.rank, 2);
  if (rows.SJbar.cols() > 0) {
    const Svd svd = FullSvd(rows.SJbar);
    e.axes = svd.U;
    for (int i = 0; i < 2; ++i) {
      const double sigma = i < e.rank ? svd.s[i] : 0.0;
      e.semi_axes[i] = kind == EllipseKind::kVelocity ? sigma : (i < e.rank ? 1.0 / sigma : kInf);
    }
  } else {
    e.semi_axes = kind == EllipseKind::kVelocity ? Eigen::Vector2d::Zero() : Eigen::Vector2d::Constant(kInf);
  }
  MatrixXd axes = e.axes;
  FixSigns(axes);
  e.axes = axes;
  return e;
}

// --- controller maps ------------------------------------------------------------

ControllerMaps ControllerFor(const Analysis& analysis) {
  ControllerMaps c;
  c.coordinates = analysis.task.required;
  c.S = MatrixXd::Zero(static_cast<Eigen::Index>(c.coordinates.size()), 6);
  for (size_t r = 0; r < c.coordinates.size(); ++r) c.S(static_cast<Eigen::Index>(r), c.coordinates[r]) = 1;
  c.T_file = analysis.T_file;
  c.T_projector = analysis.T_projector;
  c.Jbar_file = analysis.Jbar_file;
  c.SJbar_file = c.S * c.Jbar_file;
  c.task_rank = analysis.task.rank.rank;
  const Svd svd = FullSvd(c.SJbar_file);
  c.command_map = c.T_file * PseudoInverse(svd, c.task_rank);
  c.task_null_motions = c.T_file * RightAnnihilator(svd, c.task_rank);
  FixSigns(c.task_null_motions);
  return c;
}

// --- hexapod rebuilt along a path -------------------------------------------------

// --- tracking ---------------------------------------------------------------------

std::string ToString(TrackCaseKind kind) {
  switch (kind) {
    case TrackCaseKind::kNominal: return "nominal";
    case TrackCaseKind::kUncorrected: return "uncorrected";
    case TrackCaseKind::kCorrected: return "corrected";
  }
  return "?";
}

namespace {

// The payload pose on SO(3) × R³: Ṙ_BP = [ω]× R_BP, ṗ_BO = v (V = [ω; v], base frame).
struct State {
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
  Vector3d p_BO_B = Vector3d::Zero();
};

// State advanced by the algebra element u = [φ; d]: (exp([φ]×) R, p + d).
State Advance(const State& x, const Vector6d& u) {
  State out;
  const Vector3d phi = u.head<3>();
  const double angle = phi.norm();
  const Eigen::Matrix3d R_step =
      angle > 0 ? Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  out.R_BP = R_step * x.R_BP;
  out.p_BO_B = x.p_BO_B + u.tail<3>();
  return out;
}

// dexp⁻¹_u(k) to the order RKMK4 needs: k − ½[u, k] + 1/12 [u, [u, k]], with the
// bracket acting on the rotation part only (R³ is abelian).
Vector6d DexpInv(const Vector6d& u, const Vector6d& k) {
  Vector6d out = k;
  const Vector3d a = u.head<3>(), w = k.head<3>();
  out.head<3>() = w - 0.5 * a.cross(w) + a.cross(a.cross(w)) / 12.0;
  return out;
}

struct Problem {
  const Mechanism& mechanism;
  FaultSet faults;
  TrackOptions options;
  Eigen::Vector2d weight;  // scaled task coordinate = weight ⊙ physical
};

// The spiral in scaled task coordinates and its time derivative.
Eigen::Vector2d Desired(const Spiral& s, double t) {
  const double w = 2 * kPi * s.turns;
  return s.amplitude * t * Eigen::Vector2d(std::cos(w * t), std::sin(w * t));
}
Eigen::Vector2d DesiredRate(const Spiral& s, double t) {
  const double w = 2 * kPi * s.turns;
  return s.amplitude * Eigen::Vector2d(std::cos(w * t) - w * t * std::sin(w * t),
                                       std::sin(w * t) + w * t * std::cos(w * t));
}

struct Rates {
  Vector6d V = Vector6d::Zero();  // realised payload twist, file units
  double fight = 0;               // ‖(I − T Tᵀ) θ̇_cmd‖
  double command = 0;             // ‖θ̇_cmd‖
};

Pose PoseOf(const State& x) { return Pose{x.p_BO_B, RpyFromRotation(x.R_BP)}; }

// One stage: the case's controller moved to x (SetPose, no rebuild), then its command.
Rates Evaluate(const Problem& p, TrackCaseKind kind, Controller& controller, const State& x, double t) {
  controller.SetPose(PoseOf(x));
  const CycleMaps& c = controller.Evaluate();
  if (!c.stable)
    throw InputError("at t = " + Format(t) + " of the spiral the " + ToString(kind) +
                     " mechanism is unstable (the payload moves with every actuator locked), so the "
                     "actuator commands do not determine its motion; choose faults the mechanism tolerates");
  const std::array<int, 2>& coordinates = p.options.coordinates;
  const Eigen::Vector2d rate = DesiredRate(p.options.spiral, t).cwiseQuotient(p.weight);  // physical task rates
  VectorXd theta_cmd;
  if (kind == TrackCaseKind::kCorrected) {
    theta_cmd = c.command_map * rate;  // T (S J̄)⁺ ẋ_d, the controller's task rows being the spiral's
  } else {
    Vector6d V_d = Vector6d::Zero();  // S⁺ ẋ_d: the other task coordinates zero
    for (int i = 0; i < 2; ++i) V_d[coordinates[i]] = rate[i];
    theta_cmd = c.M * V_d;
  }
  const VectorXd theta_bar = c.T_file.transpose() * theta_cmd;  // the nearest feasible motion
  Rates r;
  r.V = c.Jbar_file * theta_bar;
  r.command = theta_cmd.norm();
  r.fight = (theta_cmd - c.T_file * theta_bar).norm();
  if (r.fight <= 1e-12 * r.command) r.fight = 0;  // rounding of T Tᵀ = I on range(T)
  return r;
}

// Strut displacement and stroke use of the present struts at state x.
void StrokeAt(const Problem& p, TrackCaseKind kind, Controller& controller, const State& x, TrackCase& c,
              bool& has_stroke) {
  controller.SetPose(PoseOf(x));
  const Mechanism& m = controller.configuration();
  const VectorXd lengths = StrutLengths(*m.hexapod);
  for (size_t i = 0; i < m.hexapod->struts.size(); ++i) {
    const StrutGeometry& g = m.hexapod->struts[i];
    bool lost = false;
    if (kind != TrackCaseKind::kNominal)
      for (const Fault& f : p.faults)
        lost = lost || (f.kind == FaultKind::kLost && m.chains[f.chain].name == g.chain);
    if (lost) continue;
    const double d = lengths[static_cast<Eigen::Index>(i)] - g.home_length;
    c.max_strut_displacement = std::max(c.max_strut_displacement, std::abs(d));
    if (!g.stroke) continue;
    has_stroke = true;
    const auto [lo, hi] = *g.stroke;
    double use = 0;
    if (d > 0) use = hi > 0 ? d / hi : kInf;
    else if (d < 0) use = lo < 0 ? d / lo : kInf;
    c.stroke_use = std::max(c.stroke_use, use);
    c.within_stroke = c.within_stroke && WithinStroke(d, *g.stroke, g.home_length);
  }
}

TrackCase Simulate(const Problem& p, TrackCaseKind kind, const std::vector<double>& time,
                   const std::vector<Eigen::Vector2d>& desired) {
  TrackCase c;
  c.kind = kind;
  const std::array<int, 2>& coordinates = p.options.coordinates;
  Controller controller(p.mechanism, kind == TrackCaseKind::kNominal ? FaultSet{} : p.faults,
                        {coordinates[0], coordinates[1]}, p.options.analysis);
  auto task = [&](const Rates& r) -> Eigen::Vector2d {
    return Eigen::Vector2d(r.V[coordinates[0]], r.V[coordinates[1]]).cwiseProduct(p.weight);
  };
  State x;
  x.R_BP = p.mechanism.R_BP;
  x.p_BO_B = p.mechanism.p_BO_B;
  Eigen::Vector2d traced = Eigen::Vector2d::Zero();
  bool has_stroke = false;
  double fight_squares = 0, error_squares = 0;
  const int n = p.options.spiral.samples;
  const double h = 1.0 / n;
  for (int step = 0; step <= n; ++step) {
    c.path.push_back(traced);
    c.poses.push_back(Pose{x.p_BO_B, RpyFromRotation(x.R_BP)});
    const double error = (traced - desired[step]).norm();
    error_squares += error * error;
    c.max_error = std::max(c.max_error, error);
    StrokeAt(p, kind, controller, x, c, has_stroke);
    if (step == n) break;
    // RKMK4 (Munthe-Kaas) on SO(3) × R³; the traced task integral by classical RK4.
    const double t = time[step];
    const Rates r1 = Evaluate(p, kind, controller, x, t);
    const Vector6d k1 = r1.V;
    const Vector6d u2 = 0.5 * h * k1;
    const Rates r2 = Evaluate(p, kind, controller, Advance(x, u2), t + 0.5 * h);
    const Vector6d k2 = DexpInv(u2, r2.V);
    const Vector6d u3 = 0.5 * h * k2;
    const Rates r3 = Evaluate(p, kind, controller, Advance(x, u3), t + 0.5 * h);
    const Vector6d k3 = DexpInv(u3, r3.V);
    const Vector6d u4 = h * k3;
    const Rates r4 = Evaluate(p, kind, controller, Advance(x, u4), t + h);
    const Vector6d k4 = DexpInv(u4, r4.V);
    x = Advance(x, h / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
    traced += h / 6 * (task(r1) + 2 * task(r2) + 2 * task(r3) + task(r4));

    fight_squares += r1.fight * r1.fight;
    c.internal_fight_max = std::max(c.internal_fight_max, r1.fight);
    if (r1.command > 0) c.internal_fight_relative = std::max(c.internal_fight_relative, r1.fight / r1.command);
  }
  c.rms_error = std::sqrt(error_squares / (n + 1));
  c.internal_fight = std::sqrt(fight_squares / n);
  if (!has_stroke) c.stroke_use = std::numeric_limits<double>::quiet_NaN();
  return c;
}

void CheckOptions(const TrackOptions& o) {
  const auto& c = o.coordinates;
  if (c[0] < 0 || c[0] > 5 || c[1] < 0 || c[1] > 5 || c[0] == c[1])
    throw InputError("the spiral needs two different task coordinates of rx, ry, rz, x, y, z");
  const Spiral& s = o.spiral;
  if (!std::isfinite(s.turns) || s.turns <= 0 || s.turns > 1000)
    throw InputError("spiral turns = " + Format(s.turns) + " must be a number in (0, 1000]");
  if (!std::isfinite(s.amplitude) || s.amplitude < 0)
    throw InputError("spiral amplitude = " + Format(s.amplitude) +
                     " must be a positive number (task units), or 0 for the default");
  if (s.samples < 4 || s.samples > 20000)
    throw InputError("spiral samples = " + std::to_string(s.samples) + " must be between 4 and 20000");
}

// The commands per unit (scaled) task velocity at the start pose: M Sᵀ (nominal
// and uncorrected) and T (S J̄)⁺ (corrected), rows = the analyses' active joints.
MatrixXd NominalCommand(const Analysis& a, const std::array<int, 2>& coordinates, const Eigen::Vector2d& weight) {
  MatrixXd S = MatrixXd::Zero(6, 2);
  for (int i = 0; i < 2; ++i) S(coordinates[i], i) = 1.0 / weight[i];
  return a.hexapod->M * S;
}
MatrixXd CorrectedCommand(const Analysis& a, const std::array<int, 2>& coordinates, const Eigen::Vector2d& weight) {
  const std::vector<int> rows(coordinates.begin(), coordinates.end());
  const int rank = SelectTaskRows(a, rows).rank;
  return a.T_file * PseudoInverse(FullSvd(Rows(a.Jbar_file, rows)), rank) * weight.cwiseInverse().asDiagonal();
}

// The largest a for which no commanded strut rate, integrated, exceeds half its
// stroke to first order: strut i moves at most ‖row i‖·a for a path of radius a.
double StrokeLimitedAmplitude(const Mechanism& m, const Analysis& a, const MatrixXd& command) {
  double amplitude = kInf;
  for (size_t i = 0; i < a.active_names.size(); ++i) {
    const std::string strut = a.active_names[i].substr(0, a.active_names[i].find('-'));
    for (const StrutGeometry& g : m.hexapod->struts) {
      if (g.chain != strut || !g.stroke) continue;
      const double gain = command.row(static_cast<Eigen::Index>(i)).norm();
      const double stroke = std::min(-(*g.stroke)[0], (*g.stroke)[1]);
      if (gain > 0 && stroke > 0) amplitude = std::min(amplitude, 0.5 * stroke / gain);
    }
  }
  return amplitude;
}

double DefaultAmplitude(const Mechanism& m, const Analysis& nominal, const Analysis& faulted,
                        const std::array<int, 2>& coordinates, const Eigen::Vector2d& weight) {
  const double amplitude =
      std::min({StrokeLimitedAmplitude(m, nominal, NominalCommand(nominal, coordinates, weight)),
                StrokeLimitedAmplitude(m, faulted, NominalCommand(faulted, coordinates, weight)),
                StrokeLimitedAmplitude(m, faulted, CorrectedCommand(faulted, coordinates, weight))});
  if (std::isfinite(amplitude)) return amplitude;
  const bool translations_only = !IsRotation(coordinates[0]) && !IsRotation(coordinates[1]);
  return translations_only ? 0.05 * m.characteristic_length : 0.05;
}

}  // namespace

Tracking Track(const Mechanism& mechanism, const FaultSet& faults, const TrackOptions& options) {
  CheckOptions(options);
  HexapodSpecOf(mechanism);  // throws for another mechanism: tracking moves a hexapod's payload
  Problem p{mechanism, faults, options, Eigen::Vector2d::Ones()};
  Tracking result;
  result.coordinates = options.coordinates;
  for (const Fault& f : faults) result.faults.push_back(FaultName(mechanism, f));

  const bool r0 = IsRotation(options.coordinates[0]), r1 = IsRotation(options.coordinates[1]);
  if (r0 != r1) {
    result.length_scale = mechanism.characteristic_length;
    // One amplitude for a rotation and a translation: rad, and L times it in length.
    result.unit = "rad (a translation: × L = " + Significant(mechanism.characteristic_length, 4) + " " +
                  mechanism.length_unit + ")";
  } else {
    result.unit = r0 ? "rad" : mechanism.length_unit;
  }
  for (int i = 0; i < 2; ++i)
    p.weight[i] = IsRotation(options.coordinates[i]) ? 1.0 : 1.0 / result.length_scale;

  const Analysis nominal = Analyze(mechanism, {}, options.analysis);
  const Analysis faulted = Analyze(mechanism, faults, options.analysis);
  if (!faulted.stable())
    throw InputError("with these faults the mechanism is unstable (the payload moves with every actuator "
                     "locked), so the actuator commands do not determine its motion; tracking needs a "
                     "stable mechanism (see 'ocmb analyze')");
  if (p.options.spiral.amplitude == 0)
    p.options.spiral.amplitude = DefaultAmplitude(mechanism, nominal, faulted, options.coordinates, p.weight);
  result.spiral = p.options.spiral;

  const int n = result.spiral.samples;
  for (int step = 0; step <= n; ++step) {
    const double t = static_cast<double>(step) / n;
    result.time.push_back(t);
    result.desired.push_back(Desired(result.spiral, t));
  }
  const TrackCaseKind kinds[3] = {TrackCaseKind::kNominal, TrackCaseKind::kUncorrected,
                                  TrackCaseKind::kCorrected};
  for (int i = 0; i < 3; ++i) result.cases[i] = Simulate(p, kinds[i], result.time, result.desired);
  return result;
}

}  // namespace ocmb
