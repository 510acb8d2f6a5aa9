#pragma once
/// Capacity after faults (docs/capacity.md): do the remaining
/// actuators hold the load and reach the required task rates within their
/// limits, with the redundancy used at its best?
///
/// Load (paper eq. 17–19): actuator forces τ balance the payload force f iff
/// Tᵀτ = J̄ᵀf (the τ_η part is free), so the available set {J̄ᵀf} is the
/// zonotope {Tᵀτ : τ ∈ Box} and the load utilization
///   t* = min{t : Tᵀτ = J̄ᵀf, τ ∈ t·Box}
/// is its gauge. Rates: t* = min{t : S J̄ q̄ = ẋ, T q̄ ∈ t·VBox} is the gauge of
/// [ẋ; 0] in the zonotope {[S J̄ Tᵀ; Nᵀ] θ̇ : θ̇ ∈ VBox}, N spanning range(T)^⊥.
/// Both gauges come from the zonotopes' facets (hyperplane shifting), and the
/// worst vertex of a load or rate box falls out of each facet in closed form.
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb {

/// The requirements on the dimensionless problem of Kinematics (lengths / L):
/// f' = [torque; force·L], task translation rates / L.
struct CapacityProblem {
  bool load = false;                         ///< a load to hold
  Vector6d f = Vector6d::Zero();             ///< −(gravity + wrench): what the mechanism applies
  Vector6d f_half_width = Vector6d::Zero();  ///< the disturbance box around it
  bool rates = false;                        ///< task rates to reach
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> rate_half_width;  ///< ± per task row (the reference's rows)
  /// The centre of the rate box, per task row; empty: 0 (the file's ± rates).
  /// A point ẋ is the centre with zero half-widths (RateSliceRadii).
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> rate_centre;
};

/// The mechanism's load (at its pose) and rates on the dimensionless problem.
CapacityProblem MakeCapacityProblem(const Mechanism& mechanism);

/// The load wrench w = [torque; force] at the payload origin, base frame, file
/// units, that gravity (m·g at the centre of mass) and `wrench` apply at the pose.
Vector6d LoadWrench(const Mechanism& mechanism);

/// One active joint (a row of T) on the dimensionless problem: prismatic forces
/// × L, prismatic rates / L. A stuck actuator holds through its jam: no limit.
struct ActuatorSlot {
  Range force, velocity;
  bool stuck = false;
};
/// The active joints of `state` in T's row order (present chains, axis order).
/// Empty ranges where the mechanism gives no limit.
void ActuatorSlots(const Mechanism& mechanism, const FaultedState& state, std::vector<ActuatorSlot>& slots);

/// Held by the structure (docs/capacity.md): a load f whose part
/// that reaches the actuators, J̄ᵀ f (eq. 19), is within the ill-conditioned band
/// of zero relative to the most a load of its size could put there, ‖J̄‖ |f|
/// (kResolvable, kinematics.hpp). The structure then holds it: no actuator
/// force, a utilization of 0, an unbounded capacity along it. The one rule for
/// the verdict, the figures and every picture (dimensionless problem).
inline constexpr double kHeldByStructure = kResolvable;
bool HeldByStructure(const Eigen::Ref<const Eigen::MatrixXd>& Jbar, const Vector6d& f);

struct CapacityFigures {
  /// t* at the worst vertex of the load box; +inf when no finite t holds it.
  double load_utilization = 0;
  bool load_along_unactuated_motion = false;  ///< unstable, and the load pushes along the free motion (eq. 13)
  Vector6d worst_load_sign = Vector6d::Ones();  ///< the worst vertex: w + sign ∘ half-width
  std::uint64_t at_max = 0, at_min = 0;  ///< slots (bits, first 64) at their force limit at the worst vertex
  /// t* at the worst vertex of the rate box; +inf when the task is not available
  /// or the set is unstable (its task motion is then not all actuated).
  double rate_utilization = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> worst_rate_sign;  ///< ẋ = sign ∘ rates
  std::uint64_t rate_at_max = 0, rate_at_min = 0;  ///< slots at their rate limit at the worst vertex
};

/// How a gauge is computed: from the zonotope's facets (exact, no heap, cost
/// C(n, d − 1) candidate facets for n free actuators in R^d) or by a linear
/// programme (COIN-OR CLP; cost polynomial in n, one solve per box vertex).
enum class GaugeRoute { kAuto, kFacets, kLinearProgramme };
/// The one rule for kAuto: the facets while their estimated cost, C(generators,
/// dimension − 1) candidates at kFacetMicros each, is at most the programme's,
/// `vertices` solves (the box's 2^m corners) at kVertexMicros + generators ·
/// kVertexMicrosPerGenerator each, and generators ≤ 48; the programme beyond.
/// The constants are measured (docs/capacity.md; random
/// platforms of 6–48 struts, bench capacity_us_*).
inline constexpr double kFacetMicros = 0.6, kVertexMicros = 50, kVertexMicrosPerGenerator = 8;
GaugeRoute ChooseGaugeRoute(Eigen::Index generators, Eigen::Index dimension, int vertices);

/// The figures of one fault state from its dimensionless T (n_a × n̄, orthonormal
/// columns), J̄ (6 × n̄), unactuated motion (6 × u, orthonormal) and `slots`
/// (n_a of them, T's rows). `task_rows` and `task_available` come from the
/// verdict's rank decision. The facet route allocates nothing on the heap; the
/// programme's does.
CapacityFigures EvaluateCapacity(const Eigen::Ref<const Eigen::MatrixXd>& T,
                                 const Eigen::Ref<const Eigen::MatrixXd>& Jbar,
                                 const Eigen::Ref<const Eigen::MatrixXd>& unactuated, const ActuatorSlot* slots,
                                 const CapacityProblem& problem, const std::vector<int>& task_rows,
                                 bool task_available, GaugeRoute route = GaugeRoute::kAuto);

/// The slice of the available wrench set by the plane of the task rows `rows`
/// (e.g. rx, ry: the moments m_x, m_y; the other four components zero),
/// through the origin: for each unit direction d of `directions` (file units,
/// [torque; force] components along rows[0], rows[1]) the largest s with
/// s·d held within the force limits, s = 1 / t*(d) (the gauge above, eq.
/// 17–19); +inf where d is held by the structure (t* = 0), 0 where no finite
/// t holds it. `dimensionless` is the Kinematics of `faults` (Analysis::dimensionless).
/// Throws InputError when an actuator that still acts has no force limit.
std::vector<double> WrenchSliceRadii(const Mechanism& mechanism, const FaultSet& faults, const Kinematics& dimensionless,
                                     const std::array<int, 2>& rows, const std::vector<Eigen::Vector2d>& directions);

/// The slice of the set of reachable task rates {S J̄ q̄ : T q̄ within the
/// velocity limits} by the plane of the task rows `rows` (e.g. rx, ry), the
/// task's other rows 0 and the coordinates outside the task free: for each
/// direction d of `directions` (rad/s and length unit/s along rows[0],
/// rows[1]; not necessarily unit) the largest s with s·d reached within the
/// velocity limits, s = 1 / t*(d) (the rate gauge above). 0 where no rate is
/// reached: the task is not available (`task_available`, the verdict's rank
/// decision, Analysis::task.available) or the set is unstable (its task motion
/// is then not all actuated). `dimensionless` is the Kinematics of `faults`.
/// Throws InputError when the mechanism has no task, a row of `rows` is not
/// a task row, or an actuator that still acts has no velocity limit.
std::vector<double> RateSliceRadii(const Mechanism& mechanism, const FaultSet& faults, const Kinematics& dimensionless,
                                   bool task_available, const std::array<int, 2>& rows,
                                   const std::vector<Eigen::Vector2d>& directions);

/// t* ≤ 1: held, reached.
inline bool WithinLimits(double utilization) { return utilization <= 1; }

}  // namespace ocmb
