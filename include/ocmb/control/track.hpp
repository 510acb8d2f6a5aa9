#pragma once
/// Control after a fault, in the task plane: the 2-D task ellipses of `ocmb
/// plot` (paper Fig. 2), the maps a controller needs (`ocmb analyze
/// --export-controller`) and the kinematic simulation of tracking a spiral
/// with and without the corrected Jacobian (`ocmb track`, paper Fig. 3).
/// Eigen only, no I/O.
#include <Eigen/Dense>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb {

// --- task rows and units -----------------------------------------------------

/// The rows `coordinates` (task coordinate indices) of J̄, in physical units
/// when the rows are all rotations or all translations and the actuators all
/// prismatic or all revolute, else on the dimensionless problem (V = [ω; v/L],
/// prismatic rates / L). `rank` is decided on the dimensionless rows as the
/// analysis decides rank S J̄: the number of σ_i > rank_tol · ‖J‖.
struct TaskRows {
  std::vector<int> coordinates;
  MatrixXd SJbar;            ///< |coordinates| × n̄
  bool physical = false;
  std::string unit;          ///< velocity per unit actuator rate, e.g. "rad/in"; "1" when dimensionless
  int rank = 0;
};
TaskRows SelectTaskRows(const Analysis& analysis, const std::vector<int>& coordinates);

/// The unit of task force per unit actuator force (or torque) that belongs to
/// the velocity unit `velocity_unit` ("rad/in" → "in", "in/in" → "in/in",
/// "rad/rad" → "1", "in/rad" → "1/in", "1" → "1").
std::string ForceUnit(const std::string& velocity_unit);

/// The file's task coordinates when it requires exactly two, else rx, ry.
std::array<int, 2> DefaultCoordinatePair(const Mechanism& mechanism);

// --- 2-D task ellipses (paper Fig. 2) -------------------------------------------

enum class EllipseKind { kVelocity, kForce };
std::string ToString(EllipseKind kind);
bool StringToEllipseKind(const std::string& text, EllipseKind* kind);

/// An ellipse in a plane of two task coordinates, A = S J̄ (2 × n̄) with SVD
/// A = U Σ Wᵀ:
/// - velocity: {A q : |q| = 1} (the projection of the velocity ellipsoid onto
///   the two coordinates), semi-axes σ_i along u_i; a dropped σ_i is 0 (the
///   ellipse degenerates to a segment, or a point);
/// - force: {f₂ : Aᵀ f₂ = τ̄, |τ̄| = 1} (the force ellipse of the two-row task
///   map: task forces in the plane, the other components of f zero, that unit
///   actuator torque balances), semi-axes 1/σ_i along u_i; a dropped σ_i makes
///   that axis unbounded (the structure holds it with no actuator torque).
struct PlaneEllipse {
  EllipseKind kind = EllipseKind::kVelocity;
  int rank = 0;                          ///< numeric rank of A (0, 1 or 2)
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Zero();  ///< +inf for an unbounded force axis
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();   ///< columns u_1, u_2 (signs fixed)
  bool Bounded(int i) const { return semi_axes[i] < std::numeric_limits<double>::infinity(); }
};
/// `rows` must have exactly two coordinates.
PlaneEllipse TaskPlaneEllipse(const TaskRows& rows, EllipseKind kind);

// --- what a controller needs after a fault ---------------------------------------

/// All in the file's units (angles in rad), for the task coordinates of the
/// analysis (`analysis.task.required`):
/// - θ_a = T_file θ̄ honours the constraints, V = J̄_file θ̄;
/// - command_map = T (S J̄)⁺: actuator rates for a task velocity ẋ (n_a × |S|);
/// - task_null_motions: orthonormal basis of T·N(S J̄), the feasible actuator
///   motions that leave the task coordinates unchanged (n_a × (n̄ − rank)).
struct ControllerMaps {
  std::vector<int> coordinates;
  MatrixXd S;                 ///< |S| × 6 selection
  MatrixXd T_file, T_projector, Jbar_file, SJbar_file;
  MatrixXd command_map;
  MatrixXd task_null_motions;
  int task_rank = 0;
};
ControllerMaps ControllerFor(const Analysis& analysis);

// --- tracking a spiral (paper Fig. 3) --------------------------------------------


/// The desired path x_d(t) = a t [cos 2πnt, sin 2πnt], t ∈ [0, 1] (time is
/// normalised: the spiral takes one time unit), in the two task coordinates,
/// relative to the start pose. `amplitude` a = 0 picks a default: the largest
/// a for which, to first order at the start pose, no strut of any case's
/// command (M Sᵀ, T (S J̄)⁺) moves more than half its stroke; without strokes
/// 0.05 (rad, or 0.05 L for two translations).
struct Spiral {
  double turns = 3;
  double amplitude = 0;
  int samples = 200;  ///< integration steps; the path has samples + 1 points
};

struct TrackOptions {
  std::array<int, 2> coordinates{0, 1};  ///< task coordinate indices, default rx, ry
  Spiral spiral;
  Options analysis;
};

enum class TrackCaseKind { kNominal, kUncorrected, kCorrected };
std::string ToString(TrackCaseKind kind);

/// One simulated case. Errors and the path are in the task units of
/// Tracking::unit; rates per normalised time unit.
struct TrackCase {
  TrackCaseKind kind = TrackCaseKind::kNominal;
  std::vector<Eigen::Vector2d> path;   ///< ∫ S V dt at each sample
  std::vector<Pose> poses;             ///< payload pose at each sample
  double rms_error = 0, max_error = 0; ///< |path − desired| over the samples
  double internal_fight = 0;           ///< RMS over the steps of ‖(I − T Tᵀ) θ̇_cmd‖, length unit / time
  double internal_fight_max = 0;
  double internal_fight_relative = 0;  ///< max of ‖(I − T Tᵀ) θ̇_cmd‖ / ‖θ̇_cmd‖
  double max_strut_displacement = 0;   ///< max |l − l_home| over the samples and struts, length unit
  double stroke_use = 0;               ///< max fraction of the stroke used; NaN when no strut has a stroke
  bool within_stroke = true;
};

struct Tracking {
  std::array<int, 2> coordinates{0, 1};
  std::string unit;        ///< task unit: "rad", the length unit, or "rad, length/L" when mixed
  double length_scale = 1; ///< translations are divided by this (L when mixed, else 1)
  Spiral spiral;           ///< as used (amplitude filled in)
  std::vector<double> time;
  std::vector<Eigen::Vector2d> desired;
  std::vector<std::string> faults;
  std::array<TrackCase, 3> cases;  ///< nominal, uncorrected, corrected
};

/// Simulates tracking the spiral with the hexapod `mechanism` (at its pose)
/// in three cases, each integrating the payload pose with V = J̄ θ̄̇ (RKMK4
/// on SO(3) × R³, the mechanism rebuilt and re-analysed at every stage):
/// - nominal: no faults, θ̇_cmd = M Sᵀ ẋ_d (the nominal inverse Jacobian, the
///   other task coordinates zero);
/// - uncorrected: `faults`, the same θ̇_cmd, realised as the nearest feasible
///   motion θ̄̇ = Tᵀ θ̇_cmd (θ̇ = T Tᵀ θ̇_cmd);
/// - corrected: `faults`, θ̇_cmd = T (S J̄)⁺ ẋ_d.
/// The traced path is ∫ S V dt (translations: the displacement; rotations: the
/// integrated angular velocity about the base axes, the rotation angles to
/// second order). Throws InputError when the mechanism is not a hexapod, the
/// options are out of range, or the mechanism is unstable along the way.
Tracking Track(const Mechanism& mechanism, const FaultSet& faults, const TrackOptions& options = {});

}  // namespace ocmb
