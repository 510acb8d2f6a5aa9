// The slices of the available wrench set and of the reachable task rates by a
// plane of two task rows (docs/capacity.md, `ocmb plot
// --capacity`): the gauges of EvaluateCapacity along each direction of the
// plane, the boundary at 1 / t*.
#include <algorithm>
#include <cmath>
#include <string>
#include <limits>

#include "ocmb/capacity/capacity.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

namespace {

// The active joints of `faults` (T's rows); each that still acts must have its
// `limit` on both sides of 0, else InputError(`missing`).
std::vector<ActuatorSlot> LimitedSlots(const Mechanism& m, const FaultSet& faults, const Kinematics& k,
                                       Range ActuatorSlot::*limit, const char* missing) {
  std::vector<ActuatorSlot> slots;
  ActuatorSlots(m, ApplyFaults(m, faults), slots);
  OCMB_DEMAND(slots.size() == static_cast<size_t>(k.T.rows()));
  for (const ActuatorSlot& s : slots)
    if (!s.stuck && !((s.*limit).min < 0 && (s.*limit).max > 0)) throw InputError(missing);
  return slots;
}

}  // namespace

std::vector<double> WrenchSliceRadii(const Mechanism& m, const FaultSet& faults, const Kinematics& k,
                                     const std::array<int, 2>& rows, const std::vector<Eigen::Vector2d>& directions) {
  const std::vector<ActuatorSlot> slots =
      LimitedSlots(m, faults, k, &ActuatorSlot::force,
                   "the available wrench set needs a force limit on every active joint: add 'limits: {force: …}' "
                   "(see the manual, docs/capacity.md)");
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

std::vector<double> RateSliceRadii(const Mechanism& m, const FaultSet& faults, const Kinematics& k, bool task_available,
                                   const std::array<int, 2>& rows, const std::vector<Eigen::Vector2d>& directions) {
  const std::vector<int>& task = m.task_required;
  if (task.empty())
    throw InputError("the reachable task rates are defined on the task's rows, and the file gives no task: add "
                     "'task: {required: [rx, ry]}' (see the manual, docs/capacity.md)");
  std::array<Eigen::Index, 2> at{};
  for (int i = 0; i < 2; ++i) {
    const auto found = std::find(task.begin(), task.end(), rows[i]);
    if (found == task.end()) {
      std::string names;
      for (int r : task) names += (names.empty() ? "" : ", ") + std::string(kTaskCoordinateNames[r]);
      throw InputError(std::string("the reachable task rates are defined on the task's rows, and ") +
                       kTaskCoordinateNames[rows[i]] + " is not one (task.required: " + names +
                       "); choose two of them with --coords, or add " + kTaskCoordinateNames[rows[i]] +
                       " to task.required");
    }
    at[i] = found - task.begin();
  }
  OCMB_DEMAND(at[0] != at[1]);
  const std::vector<ActuatorSlot> slots =
      LimitedSlots(m, faults, k, &ActuatorSlot::velocity,
                   "the reachable task rates need a velocity limit on every active joint: add "
                   "'limits: {velocity: …}' (see the manual, docs/capacity.md)");
  const double L = m.characteristic_length;
  CapacityProblem p;
  p.rates = true;
  p.rate_half_width.setZero(static_cast<Eigen::Index>(task.size()));  // a point: the box's centre
  p.rate_centre.setZero(static_cast<Eigen::Index>(task.size()));
  std::vector<double> radii;
  for (const Eigen::Vector2d& d : directions) {
    // The dimensionless problem: translation rates / L.
    p.rate_centre[at[0]] = rows[0] < 3 ? d.x() : d.x() / L;
    p.rate_centre[at[1]] = rows[1] < 3 ? d.y() : d.y() / L;
    const double t = EvaluateCapacity(k.T, k.Jbar, k.unactuated_task_motion, slots.data(), p, task, task_available)
                         .rate_utilization;
    radii.push_back(t > 0 ? 1 / t : std::numeric_limits<double>::infinity());
  }
  return radii;
}

}  // namespace ocmb
