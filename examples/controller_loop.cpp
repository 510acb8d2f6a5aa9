// A controller's loop after a fault, on the per-cycle API (docs/library.md):
// the UW hexapod with strut 4's top joint stuck points along a small circle in
// rx, ry. Each cycle: move the model to the measured pose, evaluate, command
// the actuators with θ̇_a = T (S J̄)⁺ ẋ; the payload then moves with V = J̄ Tᵀ θ̇_a.
// Usage: controller_loop [mechanisms/uw_hexapod.yaml]
#include <ocmb/control/controller.hpp>
#include <ocmb/io/load/load.hpp>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
  const char* file = argc > 1 ? argv[1] : "mechanisms/uw_hexapod.yaml";
  const ocmb::io::LoadedMechanism loaded = ocmb::io::LoadMechanismFile(file);
  const ocmb::Mechanism& m = loaded.mechanism;
  ocmb::Controller controller(m, ocmb::ParseFaultList(m, "strut4-top"), {0, 1});  // task rows rx, ry

  const double radius = 1e-3, dt = 1e-3;  // rad; s
  const int cycles = 2000;                // one turn per second, two seconds
  ocmb::Pose pose = loaded.pose;          // integrated here; a real loop measures it
  double worst = 0;
  for (int i = 0; i < cycles; ++i) {
    const double t = i * dt, w = 2 * 3.14159265358979323846;
    const Eigen::Vector2d target(radius * std::cos(w * t), radius * std::sin(w * t));
    const Eigen::Vector2d rate = Eigen::Vector2d(-radius * w * std::sin(w * t), radius * w * std::cos(w * t)) +
                                 10 * (target - pose.rpy.head<2>());  // feed-forward and a P term
    controller.SetPose(pose);
    const ocmb::CycleMaps& c = controller.Evaluate();
    if (!c.stable) return 1;
    const Eigen::VectorXd theta_dot = c.command_map * rate;         // actuator rates
    const Eigen::VectorXd V = c.Jbar_file * (c.T_file.transpose() * theta_dot);  // the payload's twist
    pose.rpy += dt * V.head<3>();   // small rotations: rpy ≈ the integrated angular velocity
    pose.p_BP_B += dt * V.tail<3>();
    if (i > cycles / 2) worst = std::max(worst, (target - pose.rpy.head<2>()).norm());
  }
  std::printf("controller_loop: %d cycles of strut4-top, worst pointing error %.3g rad (radius %.3g rad)\n",
              cycles, worst, radius);
  return worst < 0.05 * radius ? 0 : 1;
}
