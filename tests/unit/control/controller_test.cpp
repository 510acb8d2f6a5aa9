// The per-cycle API (model apart from data) against a mechanism rebuilt from
// scratch at every pose and analysed by Analyze (dense and fast): the moved
// joints, T, J̄, the command map and M agree, basis-free; and M J̄ = T (eq. 32).
#include "ocmb/control/controller.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;

namespace {

// T Tᵀ, J̄ Tᵀ and the command map do not depend on T's basis.
void CheckSameMaps(const CycleMaps& c, const Analysis& a, const std::vector<int>& rows) {
  REQUIRE(c.stable == a.stable());
  REQUIRE(c.dof == a.dof());
  REQUIRE(c.T_file.rows() == a.T_file.rows());
  REQUIRE(c.T_file.cols() == a.T_file.cols());
  CHECK((c.T_file * c.T_file.transpose() - a.T_projector).norm() < 1e-9);
  CHECK((c.Jbar_file * c.T_file.transpose() - a.Jbar_file * a.T_file.transpose()).norm() < 1e-9 * (1 + a.Jbar_file.norm()));
  MatrixXd SJbar(rows.size(), a.Jbar_file.cols());
  for (size_t k = 0; k < rows.size(); ++k) SJbar.row(static_cast<Eigen::Index>(k)) = a.Jbar_file.row(rows[k]);
  const Svd svd = FullSvd(SJbar);
  const MatrixXd K = a.T_file * PseudoInverse(svd, a.task.rank.rank);
  CHECK((c.command_map - K).norm() < 1e-8 * (1 + K.norm()));
  if (a.hexapod) CHECK((c.M - a.hexapod->M).norm() < 1e-9 * (1 + c.M.norm()));
}

}  // namespace

TEST_CASE("controller: moved in place = rebuilt and analysed, along a path, with faults", "[controller]") {
  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kUniversal, JointType::kSpherical);
  Mechanism m = BuildHexapod(spec, spec.home, "cubic");
  m.task_required = {0, 1};
  int checked = 0;
  for (const char* faults : {"", "strut4-top", "strut2-actuator", "strut1-base.1,strut5-actuator"}) {
    INFO(faults);
    const FaultSet f = ParseFaultList(m, faults);
    Controller controller(m, f, {1, 0});  // ry, rx: the command map's columns in that order
    for (int step = 0; step < 5; ++step) {
      Pose pose = spec.home;
      pose.p_BP_B += Vector3d(0.4 * step, -0.3 * step, 0.2 * step);
      pose.rpy = Vector3d(0.004 * step, -0.003 * step, 0.005 * step);
      controller.SetPose(pose);
      const CycleMaps& c = controller.Evaluate();
      Mechanism rebuilt = RebuildHexapod(m, spec, pose);
      for (Method method : {Method::kFast, Method::kDense}) {
        const Analysis a = Analyze(rebuilt, f, Options{1e-9, method});
        CheckSameMaps(c, a, {1, 0});
      }
      // Eq. (32), independently of the analysis.
      CHECK((c.M * c.Jbar_file - c.T_file).norm() < 1e-9 * (1 + c.M.norm()));
      // The task rows: S J̄ is J̄'s rows ry, rx.
      CHECK((c.SJbar_file.row(0) - c.Jbar_file.row(1)).norm() == 0);
      ++checked;
    }
  }
  CHECK(checked == 20);
}

TEST_CASE("controller: a general mechanism moved by editing its axes, then Refresh", "[controller]") {
  std::mt19937 rng(99);
  Mechanism m = test::RandomMechanism(rng);
  m.task_required = {3, 4, 5};
  Controller controller(m, {}, {3, 4, 5});
  // Turn every axis and point by a small rotation about z, and move the payload origin with it.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.05, Vector3d::UnitZ()).toRotationMatrix();
  Mechanism moved = m;
  for (Mechanism* target : {&moved, &controller.configuration()}) {
    target->p_BO_B = R * target->p_BO_B;
    for (Chain& c : target->chains)
      for (Joint& j : c.joints)
        for (Axis& a : j.axes) {
          a.u_B = R * a.u_B;
          a.p_BQ_B = R * a.p_BQ_B;
        }
  }
  controller.Refresh();
  const CycleMaps& c = controller.Evaluate();
  CheckSameMaps(c, Analyze(moved, {}), {3, 4, 5});
}

TEST_CASE("controller status is Analyze's verdict at every pose: the stroke, the load and the rates", "[controller]") {
  HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kUniversal, JointType::kSpherical);
  test::LimitStruts(spec, 1.5);
  Mechanism m = BuildHexapod(spec, spec.home, "cubic");
  m.task_required = {0, 1};
  test::AddLoadAndRates(m);
  int out_of_stroke = 0, tolerated = 0, rejected_in_stroke = 0;
  for (const char* faults : {"", "strut4-top", "strut2-actuator:torque"}) {
    INFO(faults);
    const FaultSet f = ParseFaultList(m, faults);
    Controller controller(m, f);  // the file's task: the rates are judged too
    for (int step = 0; step < 6; ++step) {
      Pose pose = spec.home;
      pose.p_BP_B += Vector3d(0.5 * step, -0.25 * step, 0.1 * step);
      controller.SetPose(pose);
      const CycleMaps& c = controller.Evaluate();
      const Analysis a = Analyze(RebuildHexapod(m, spec, pose), f);
      INFO("step " << step);
      CHECK(c.status == a.verdict.status);
      REQUIRE(c.within_stroke.has_value());
      CHECK(*c.within_stroke == a.hexapod->within_stroke);
      REQUIRE(a.capacity);
      CHECK(c.load_utilization == Approx(a.capacity->load_utilization).epsilon(1e-9));
      CHECK(c.rate_utilization == Approx(a.capacity->rate_utilization).epsilon(1e-9));
      out_of_stroke += !*c.within_stroke;
      tolerated += c.status == VerdictStatus::kTolerated;
      rejected_in_stroke += *c.within_stroke && c.status == VerdictStatus::kNotTolerated;
    }
  }
  // Every criterion was met and missed somewhere along the path.
  CHECK(out_of_stroke > 0);
  CHECK(tolerated > 0);
  CHECK(rejected_in_stroke > 0);
}
