#pragma once
/// The certified fault-tolerant workspace (docs/certification.md): a
/// box of hexapod poses split until every sub-box is proven tolerant for every
/// fault set of the universe, holds a failing pose, or is too small to decide.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ocmb/faults/scan.hpp"
#include "ocmb/model/hexapod.hpp"
#include "ocmb/numerics/interval.hpp"

namespace ocmb {

/// Offsets from the file's pose along the six pose coordinates, in task
/// coordinate order (rx ry rz in rad, x y z in the length unit).
using PoseBox = std::array<Interval, 6>;

/// The pose moved by `offset` along each of the six coordinates (the map's rule).
Pose OffsetPose(const Pose& centre, const std::array<double, 6>& offset);

// --- The bound (certify_bound.cpp) ------------------------------------------

/// What each strut is after a fault set, as the strut-line conditions see it.
enum class StrutState { kNormal, kStuck, kFree, kLost };

/// A fault set in strut terms: every fault is on an actuator (stuck, torque) or
/// a whole strut (lost); `unbounded` names a fault the bound cannot handle yet
/// (a passive end joint's), empty otherwise.
struct StrutFaults {
  std::vector<StrutState> state;
  std::string unbounded;
};
StrutFaults ToStrutFaults(const Mechanism& mechanism, const FaultSet& faults);

/// Why the bound cannot decide a file at all (empty: it can): struts that are
/// not S-P-S or U-P-S, a manipulability threshold, a load or task rates.
std::string UnboundedCriterion(const Mechanism& mechanism);

/// The relative margin every strut-line condition must clear: σ_min ≥ margin ×
/// σ_max over the box. rank_tol × kIllConditionedBand × kCertifyBridge: the
/// ill-conditioned band's edge, times a factor for the dense path's own
/// matrices (their scales are products of strut-line and chain norms; see
/// docs/certification.md for what is proven and what is tested).
inline constexpr double kCertifyBridge = 1e3;
double CertifyMargin(double rank_tol);

/// The strut lines ℓ_i = [(R p_i / L) × d_i; d_i] (paper eq. 29, dimensionless,
/// about the payload origin) and lengths, enclosed over a box of poses.
struct StrutLineBounds {
  std::vector<std::array<Interval, 6>> lines;
  std::vector<Interval> lengths;
};
/// `box`: offsets from `centre`. `spec` the hexapod, `L` the characteristic length.
StrutLineBounds BoundStrutLines(const HexapodSpec& spec, const Pose& centre, const PoseBox& box, double L);
/// The same lines evaluated at one pose in double (the box's centre matrix).
std::vector<std::array<double, 6>> StrutLinesAt(const HexapodSpec& spec, const Pose& pose, double L);

/// Lower bound on σ_min and upper bound on σ_max of every matrix A(x) whose
/// entries lie in `entries` (rows × 6, rows ≤ 6), from Weyl's inequality about
/// the double matrix `centre` (each entry inside its interval): σ_min(A(x)) ≥
/// σ_min(A_c) − ‖A(x) − A_c‖_F, the eigensolver's own error allowed for.
inline constexpr int kMaxBoundRows = 64;  ///< struts of a platform the bound handles
struct SigmaBounds {
  double min_lower = 0, max_upper = 0;
};
SigmaBounds BoundSingularValues(const std::vector<std::array<Interval, 6>>& entries,
                                const std::vector<std::array<double, 6>>& centre);

/// The strut-line conditions of one fault set over a box, each with σ_min ≥
/// margin × σ_max: stable (the lines of the struts that still transmit a force
/// span the twists) and task available ([stuck lines; task rows] has full row
/// rank). False for a set with an unbounded fault.
bool StabilityProven(const StrutFaults& faults, const StrutLineBounds& bounds,
                     const std::vector<std::array<double, 6>>& centre, double margin);
bool TaskProven(const StrutFaults& faults, const std::vector<int>& task_rows, const StrutLineBounds& bounds,
                const std::vector<std::array<double, 6>>& centre, double margin);
/// Both.
bool ConditionsProven(const StrutFaults& faults, const std::vector<int>& task_rows, const StrutLineBounds& bounds,
                      const std::vector<std::array<double, 6>>& centre, double margin);

/// Every strut with a stroke within it at every pose of the box (its length interval
/// minus its home length inside [min, max]).
bool StrokesProven(const Mechanism& mechanism, const StrutLineBounds& bounds);

// --- The search (certify.cpp) -----------------------------------------------

enum class BoxStatus { kCertified, kFailing, kUndecided };
/// "certified", "failing", "undecided".
std::string ToString(BoxStatus status);

struct CertifyOptions {
  PoseBox box;              ///< offsets (zero width: the axis is fixed at the file's pose)
  ScanOptions scan;         ///< max_faults, kinds, only, threads, analysis options
  double resolution = 1.0 / 16;  ///< undecided when no side is wider than this, relative to the box's
  double time_limit = 0;    ///< seconds; 0: none
  /// Tests only: the bound is taken over the box shrunk by this factor about its
  /// centre, and the margin scaled by it (1: sound; 0 asks only that the centre's
  /// matrices have full rank, so that the soundness test can fail).
  double loosen = 1;
  bool IsValid(std::string* error) const;
};

/// A pose where a fault set is not tolerated (or is indeterminate), re-checked by
/// Analyze on the dense path.
struct Witness {
  std::array<double, 6> offset{};
  Pose pose;
  std::vector<std::string> faults;  ///< canonical names; empty: the nominal set
  VerdictStatus status = VerdictStatus::kNotTolerated;
};

struct CertifiedBox {
  PoseBox bounds;
  BoxStatus status = BoxStatus::kUndecided;
  std::string cause;   ///< undecided: why; failing: the witness's faults
  int witness = -1;    ///< failing: index into witnesses
};

struct Certification {
  CertifyOptions options;
  Pose centre;                         ///< the file's pose
  std::vector<std::string> universe;   ///< fault names
  std::uint64_t fault_sets = 0;        ///< sets of the universe analysed per box (contradictions skipped)
  std::vector<CertifiedBox> boxes;     ///< sorted by bounds
  std::vector<Witness> witnesses;
  double certified = 0, failing = 0, undecided = 0;  ///< volume fractions of the box
  std::vector<std::string> undecided_causes;          ///< distinct, sorted
  double seconds = 0;
  bool timed_out = false;
};

/// Certifies `mechanism` (a hexapod built from `spec`) over `options.box`
/// around `pose`, the platform rebuilt at each pose as `map` does. Threads take
/// boxes from one queue; `progress` gets (decided volume fraction ×1e6, 1e6).
/// Throws InputError for bad options or an empty universe.
Certification Certify(const Mechanism& mechanism, const HexapodSpec& spec, const Pose& pose,
                      const CertifyOptions& options,
                      const std::function<void(std::uint64_t, std::uint64_t)>& progress = nullptr);

}  // namespace ocmb
