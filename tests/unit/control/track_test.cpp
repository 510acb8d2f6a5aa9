// The math behind `ocmb plot`, `ocmb track` and `--export-controller`, checked
// against independent computations: the rebuilt hexapod against the loaded one,
// the 2-D ellipses against their defining sets, the controller maps against
// their defining equations, and the simulation against the holonomic
// constraint of the stuck joint (strut 4 keeps its direction in the payload).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "ocmb/control/track.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/load.hpp"
#include "test_paths.hpp"
#include "cli/track_args.hpp"
#include "test_util.hpp"

using namespace ocmb;
using ocmb::cli::ParseCoordinatePair;
using ocmb::cli::ParseSpiral;

namespace {

constexpr double kRound = 1e-12;  // exact up to rounding

io::LoadedMechanism Uw() { return io::LoadMechanismFile(std::string(ocmb::test::kSourceDir) + "/mechanisms/uw_hexapod.yaml"); }

TrackOptions Quick(int samples = 48, double turns = 2) {
  TrackOptions o;
  o.spiral.samples = samples;
  o.spiral.turns = turns;
  return o;
}

// Direction of strut `i` in the payload frame at `pose`.
Vector3d StrutInPayload(const Mechanism& original, const HexapodSpec& spec, const Pose& pose, size_t i) {
  const Mechanism m = RebuildHexapod(original, spec, pose);
  const StrutGeometry& g = m.hexapod->struts[i];
  return m.R_BP.transpose() * (g.p_BT_B - g.p_BB_B).normalized();
}

}  // namespace

TEST_CASE("RpyFromRotation inverts RotationFromRpy", "[track]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int i = 0; i < 50; ++i) {
    const Vector3d rpy(angle(rng), angle(rng), 2 * angle(rng));
    CHECK((RpyFromRotation(RotationFromRpy(rpy)) - rpy).norm() < kRound);
  }
}

TEST_CASE("a hexapod rebuilt from its Mechanism at its pose is the same mechanism", "[track]") {
  for (JointType base : {JointType::kSpherical, JointType::kUniversal}) {
    for (JointType top : {JointType::kSpherical, JointType::kUniversal}) {
      HexapodSpec spec = MakeCubicHexapod(100, 0.1, base, top);
      Pose pose = spec.home;
      pose.p_BP_B += Vector3d(1, -2, 3);
      pose.rpy = Vector3d(0.02, -0.01, 0.03);
      Mechanism m = BuildHexapod(spec, pose, "cubic");
      m.characteristic_length = 42;
      const Mechanism again = RebuildHexapod(m, HexapodSpecOf(m), pose);
      CHECK(again.characteristic_length == 42);
      REQUIRE(again.chains.size() == m.chains.size());
      for (size_t c = 0; c < m.chains.size(); ++c) {
        REQUIRE(again.chains[c].joints.size() == m.chains[c].joints.size());
        for (size_t j = 0; j < m.chains[c].joints.size(); ++j) {
          const Joint& a = m.chains[c].joints[j];
          const Joint& b = again.chains[c].joints[j];
          CHECK(a.type == b.type);
          for (size_t x = 0; x < a.axes.size(); ++x) {
            CHECK((a.axes[x].u_B - b.axes[x].u_B).norm() < kRound);
            CHECK((a.axes[x].p_BQ_B - b.axes[x].p_BQ_B).norm() < 1e-10);
          }
        }
        CHECK(again.hexapod->struts[c].home_length == Approx(m.hexapod->struts[c].home_length));
      }
    }
  }
}

TEST_CASE("track and the controller export need a hexapod where they need one", "[track]") {
  const Mechanism grasp = io::LoadMechanismFile(std::string(ocmb::test::kSourceDir) + "/mechanisms/planar_five_bar.yaml").mechanism;
  CHECK_THROWS_AS(Track(grasp, {}, Quick()), InputError);
  CHECK_THROWS_WITH(HexapodSpecOf(grasp), Catch::Contains("hexapod"));
  // The controller maps work for any mechanism.
  const ControllerMaps c = ControllerFor(Analyze(grasp, {}));
  CHECK((c.SJbar_file * c.T_file.transpose() * c.command_map - MatrixXd::Identity(c.task_rank, c.task_rank)).norm() < 1e-9);
}

TEST_CASE("option parsing: coordinates and spiral", "[track]") {
  CHECK(ParseCoordinatePair("rx,ry") == std::array<int, 2>{0, 1});
  CHECK(ParseCoordinatePair(" z , rx ") == std::array<int, 2>{5, 0});
  CHECK_THROWS_WITH(ParseCoordinatePair("rx"), Catch::Contains("exactly two"));
  CHECK_THROWS_WITH(ParseCoordinatePair("rx,rw"), Catch::Contains("'rw' is not a task coordinate"));
  CHECK_THROWS_WITH(ParseCoordinatePair("rx,rx"), Catch::Contains("twice"));
  const Spiral s = ParseSpiral("turns=2.5,samples=64");
  CHECK(s.turns == 2.5);
  CHECK(s.samples == 64);
  CHECK(s.amplitude == 0);
  CHECK_THROWS_WITH(ParseSpiral("turn=2"), Catch::Contains("turns"));
  CHECK_THROWS_WITH(ParseSpiral("samples=1.5"), Catch::Contains("whole number"));
  CHECK_THROWS_WITH(ParseSpiral("amplitude=nan"), Catch::Contains("finite"));
  TrackOptions o = Quick();
  o.spiral.samples = 2;
  CHECK_THROWS_WITH(Track(Uw().mechanism, {}, o), Catch::Contains("samples"));
}

TEST_CASE("2-D ellipses: the velocity ellipse is {S J̄ q}, the force ellipse its polar, degenerate cases", "[track]") {
  const io::LoadedMechanism uw = Uw();
  const Analysis a = Analyze(uw.mechanism, ParseFaultList(uw.mechanism, "strut4-top"));
  const TaskRows rows = SelectTaskRows(a, {0, 1});
  CHECK(rows.physical);
  CHECK(rows.unit == "rad/in");
  CHECK(ForceUnit(rows.unit) == "in");
  CHECK(ForceUnit("in/in") == "in/in");
  CHECK(ForceUnit("in/rad") == "1/in");
  REQUIRE(rows.rank == 2);
  // Same semi-axes as the analysis reports for its task rx, ry (physical units).
  const PlaneEllipse v = TaskPlaneEllipse(rows, EllipseKind::kVelocity);
  CHECK(v.semi_axes[0] == Approx(a.task.semi_axes_physical[0]).epsilon(1e-9));
  CHECK(v.semi_axes[1] == Approx(a.task.semi_axes_physical[1]).epsilon(1e-9));
  // Every point S J̄ q, |q| = 1, lies inside the ellipse, and the semi-axis tips are reached.
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  const Eigen::Matrix2d E = v.axes * v.semi_axes.asDiagonal();  // ellipse = E · unit circle
  for (int i = 0; i < 200; ++i) {
    VectorXd q(rows.SJbar.cols());
    for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = g(rng);
    q.normalize();
    CHECK((E.inverse() * (rows.SJbar * q)).norm() <= 1 + 1e-12);
  }
  // Force: f on the ellipse ⇔ |(S J̄)ᵀ f| = 1.
  const PlaneEllipse f = TaskPlaneEllipse(rows, EllipseKind::kForce);
  for (int i = 0; i < 2; ++i)
    CHECK((rows.SJbar.transpose() * (f.semi_axes[i] * f.axes.col(i))).norm() == Approx(1).epsilon(1e-12));

  // The planar five-bar cannot rotate about x or y: rank 0, a point and an unbounded force ellipse.
  const Mechanism five_bar = io::LoadMechanismFile(std::string(ocmb::test::kSourceDir) + "/mechanisms/planar_five_bar.yaml").mechanism;
  const Analysis p = Analyze(five_bar, {});
  const TaskRows flat = SelectTaskRows(p, {0, 1});
  CHECK(flat.rank == 0);
  const PlaneEllipse point = TaskPlaneEllipse(flat, EllipseKind::kVelocity);
  CHECK(point.semi_axes.norm() == 0);
  const PlaneEllipse open = TaskPlaneEllipse(flat, EllipseKind::kForce);
  CHECK(!open.Bounded(0));
  CHECK(!open.Bounded(1));
  // x and rx: rank 1, mixed rows, so dimensionless.
  const TaskRows mixed = SelectTaskRows(p, {3, 0});
  CHECK(!mixed.physical);
  CHECK(mixed.rank == 1);
  const PlaneEllipse segment = TaskPlaneEllipse(mixed, EllipseKind::kVelocity);
  CHECK(segment.semi_axes[0] > 0);
  CHECK(segment.semi_axes[1] == 0);
  const PlaneEllipse strip = TaskPlaneEllipse(mixed, EllipseKind::kForce);
  CHECK(strip.Bounded(0));
  CHECK(!strip.Bounded(1));
  CHECK(std::isfinite(strip.semi_axes[0]));
}

TEST_CASE("controller maps: T (S J̄)⁺ realises the task, T·N(S J̄) is feasible and task-neutral", "[track]") {
  const io::LoadedMechanism uw = Uw();
  const Analysis a = Analyze(uw.mechanism, ParseFaultList(uw.mechanism, "strut4-top"));
  const ControllerMaps c = ControllerFor(a);
  REQUIRE(c.coordinates == std::vector<int>{0, 1});
  CHECK(c.task_rank == 2);
  const MatrixXd I_na = MatrixXd::Identity(c.T_file.rows(), c.T_file.rows());
  // The command is feasible and produces exactly the task velocity.
  CHECK(((I_na - c.T_projector) * c.command_map).norm() < 1e-12);
  CHECK((c.SJbar_file * c.T_file.transpose() * c.command_map - Eigen::Matrix2d::Identity()).norm() < 1e-9);
  // Null motions: 4 DOF − 2 task = 2, orthonormal, feasible, no task motion.
  REQUIRE(c.task_null_motions.cols() == 2);
  CHECK((c.task_null_motions.transpose() * c.task_null_motions - Eigen::Matrix2d::Identity()).norm() < 1e-12);
  CHECK(((I_na - c.T_projector) * c.task_null_motions).norm() < 1e-12);
  CHECK((c.SJbar_file * c.T_file.transpose() * c.task_null_motions).norm() < 1e-12);
  // Through the independent inverse Jacobian: M V = θ̇ for the realised twist (eq. 32).
  const VectorXd theta = c.command_map * Eigen::Vector2d(0.3, -0.7);
  const VectorXd V = c.Jbar_file * c.T_file.transpose() * theta;
  CHECK((a.hexapod->M * V - theta).norm() < 1e-9);
  CHECK((c.S * V - Eigen::Vector2d(0.3, -0.7)).norm() < 1e-9);
}

TEST_CASE("uw_hexapod strut4-top: corrected tracking matches nominal, uncorrected is far worse", "[track]") {
  const io::LoadedMechanism uw = Uw();
  const FaultSet faults = ParseFaultList(uw.mechanism, "strut4-top");
  const Tracking r = Track(uw.mechanism, faults, Quick());
  const TrackCase& nominal = r.cases[0];
  const TrackCase& uncorrected = r.cases[1];
  const TrackCase& corrected = r.cases[2];
  REQUIRE(r.unit == "rad");
  REQUIRE(r.spiral.amplitude > 0);
  const double a = r.spiral.amplitude;
  INFO("amplitude " << a << " rms nominal " << nominal.rms_error << " uncorrected " << uncorrected.rms_error
                    << " corrected " << corrected.rms_error);
  // Integration-error level (RKMK4, 48 steps, 2 turns): far below the amplitude.
  CHECK(nominal.rms_error < 1e-5 * a);
  CHECK(corrected.rms_error < 1e-5 * a);
  CHECK(std::abs(corrected.rms_error - nominal.rms_error) < 1e-5 * a);
  CHECK(corrected.max_error < 1e-5 * a);
  // The claim: at least 10 times larger without correction (in fact ~10⁵).
  CHECK(uncorrected.rms_error >= 10 * std::max(corrected.rms_error, nominal.rms_error));
  CHECK(uncorrected.max_error >= 10 * std::max(corrected.max_error, nominal.max_error));
  CHECK(uncorrected.rms_error > 0.05 * a);
  // Only the uncorrected command fights the structure.
  CHECK(nominal.internal_fight == 0);
  CHECK(corrected.internal_fight == 0);
  CHECK(uncorrected.internal_fight > 0);
  CHECK(uncorrected.internal_fight_relative > 0.1);
  // The default amplitude keeps every case within stroke.
  CHECK(nominal.within_stroke);
  CHECK(corrected.within_stroke);
  CHECK(corrected.stroke_use > 0);
  CHECK(corrected.stroke_use < 1);

  // Physics check: with its top joint stuck, strut 4 keeps its direction in the
  // payload frame along both faulted paths (it does not in the nominal one).
  const HexapodSpec spec = HexapodSpecOf(uw.mechanism);
  const Vector3d u0 = StrutInPayload(uw.mechanism, spec, corrected.poses.front(), 3);
  double drift_corrected = 0, drift_uncorrected = 0, drift_nominal = 0;
  for (size_t i = 0; i < corrected.poses.size(); ++i) {
    drift_corrected = std::max(drift_corrected, (StrutInPayload(uw.mechanism, spec, corrected.poses[i], 3) - u0).norm());
    drift_uncorrected =
        std::max(drift_uncorrected, (StrutInPayload(uw.mechanism, spec, uncorrected.poses[i], 3) - u0).norm());
    drift_nominal = std::max(drift_nominal, (StrutInPayload(uw.mechanism, spec, nominal.poses[i], 3) - u0).norm());
  }
  CHECK(drift_corrected < 1e-8);
  CHECK(drift_uncorrected < 1e-8);
  CHECK(drift_nominal > 1e-4);
}

TEST_CASE("track: RKMK4 converges at fourth order, mixed coordinates are scaled by L", "[track]") {
  const io::LoadedMechanism uw = Uw();
  const FaultSet faults = ParseFaultList(uw.mechanism, "strut4-top");
  TrackOptions o = Quick(16, 1);
  const double coarse = Track(uw.mechanism, faults, o).cases[2].max_error;
  o.spiral.samples = 32;
  const double fine = Track(uw.mechanism, faults, o).cases[2].max_error;
  CHECK(coarse / fine > 10);  // 16 for a fourth-order method
  CHECK(coarse / fine < 25);

  o.coordinates = {0, 3};  // rx and x
  o.spiral.samples = 16;
  const Tracking mixed = Track(uw.mechanism, faults, o);
  CHECK(mixed.length_scale == Approx(uw.mechanism.characteristic_length));
  CHECK(mixed.unit == "rad (a translation: × L = 4.062 in)");
  CHECK(mixed.cases[2].rms_error < 1e-4 * mixed.spiral.amplitude);
}

TEST_CASE("track: an unstable fault set is refused", "[track]") {
  const io::LoadedMechanism uw = Uw();
  const FaultSet faults = ParseFaultList(uw.mechanism, "strut4-actuator:torque");
  CHECK_THROWS_WITH(Track(uw.mechanism, faults, Quick()), Catch::Contains("unstable"));
}

TEST_CASE("track: the default amplitude keeps every case of the 8-strut octopod within stroke", "[track]") {
  const io::LoadedMechanism octopod = io::LoadMechanismFile(std::string(ocmb::test::kSourceDir) + "/mechanisms/redundant_octopod.yaml");
  const FaultSet faults = io::FindScenario(octopod, "s2-stuck-s5-torque");
  const Tracking r = Track(octopod.mechanism, faults, Quick(16, 1));
  for (const TrackCase& c : r.cases) {
    INFO(ToString(c.kind) << " stroke use " << c.stroke_use);
    CHECK(c.within_stroke);
    CHECK(c.stroke_use > 0.05);
  }
  CHECK(r.cases[1].rms_error >= 10 * r.cases[2].rms_error);
}
