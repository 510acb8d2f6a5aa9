// The slice of the available wrench set by a plane of two task rows (README
// "Capacity after faults", `ocmb plot --capacity`): the gauge of EvaluateCapacity
// along each direction of the plane, its boundary at 1 / t*.
#include <cmath>
#include <limits>

#include "ocmb/capacity.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

std::vector<double> WrenchSliceRadii(const Mechanism& m, const FaultSet& faults, const Kinematics& k,
                                     const std::array<int, 2>& rows, const std::vector<Eigen::Vector2d>& directions) {
  std::vector<ActuatorSlot> slots;
  ActuatorSlots(m, ApplyFaults(m, faults), slots);
  OCMB_DEMAND(slots.size() == static_cast<size_t>(k.T.rows()));
  for (const ActuatorSlot& s : slots)
    if (!s.stuck && !(s.force.min < 0 && s.force.max > 0))
      throw InputError("the available wrench set needs a force limit on every active joint: add 'limits: {force: …}' "
                       "(README \"Capacity after faults\")");
  const double L = m.characteristic_length;
  CapacityProblem p;
  p.load = true;
  std::vector<double> radii;
  for (const Eigen::Vector2d& d : directions) {
    Vector6d f = Vector6d::Zero();  // file units [torque; force]
    f[rows[0]] = d.x();
    f[rows[1]] = d.y();
    for (int i = 3; i < 6; ++i) f[i] *= L;  // the dimensionless problem: f' = [torque; force·L]
    p.f = f;
    const double t = EvaluateCapacity(k.T, k.Jbar, k.unactuated_task_motion, slots.data(), p, {}, false).load_utilization;
    radii.push_back(t > 0 ? 1 / t : std::numeric_limits<double>::infinity());
  }
  return radii;
}

}  // namespace ocmb
