#pragma once
// `ocmb optimize` (docs/optimize.md): what a candidate
// geometry is worth. The variables (strut points), the constraints (strut
// lengths, strokes, nominal stability and DOF) and the objectives, evaluated
// with the same scans that `ocmb scan` reports.
#include <string>
#include <vector>

#include "ocmb/faults/scan.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb::design {

enum class Objective { kR2Spread, kWorstForceRatio, kWorstVelocityRatio, kOrder, kWorstLoadUtilization,
                       kTolerantWorkspace };
std::string ToString(Objective objective);
bool StringToObjective(const std::string& text, Objective* objective);
/// "r2-spread, worst-force-ratio, …" for messages.
std::string ObjectiveNames();
/// True for the figures that are maximised (the search minimises their negatives).
bool Maximised(Objective objective);
/// The figure as people read it: `value` (what the search minimises) negated back when maximised.
double Reported(Objective objective, double value);

/// The variables. `points`: every strut point coordinate, base then top, strut
/// by strut, within ±D of the start. `symmetric` (an even number n = 2m of
/// struts): [R_b, R_t, β, τ, h], base points in pairs at angles θ_j ∓ β/2 on
/// radius R_b, top points in pairs at θ_j + π/m ± τ/2 on radius R_t (strut 2j
/// and 2j+1 leave base pair j for top pairs j−1 and j), θ_j = θ_0 + 2πj/m, and
/// h the height of the top points' plane over the base points' at the pose.
struct Variables {
  /// kPoints: every coordinate; kPlanarPoints: x and y only, each point in its
  /// plane (base points stay on the base plane, top points on the top's).
  enum class Kind { kPoints, kPlanarPoints, kSymmetric };
  Kind kind = Kind::kPoints;
  HexapodSpec start;
  double half_width = 0;  ///< points: ±D around the start, file length unit
  double theta0 = 0, top_z = 0, pose_z = 0;  ///< symmetric: fixed from the start
  std::vector<double> symmetric_start;       ///< symmetric: fitted to the start
  /// `symmetric`: fits the parameters to `spec` (mean radii, the first pairs' angles, mean heights).
  static Variables Symmetric(const HexapodSpec& spec, double pose_z);
  std::vector<double> Start() const;
  std::vector<double> Lower() const;
  std::vector<double> Upper() const;
  HexapodSpec ToSpec(const std::vector<double>& x) const;
};

struct Problem {
  Mechanism file;              ///< the loaded mechanism: units, task, load, L
  Pose pose;                   ///< the analysed pose
  Variables variables;
  Objective objective = Objective::kR2Spread;
  ScanOptions scan;            ///< kinds, K; one thread (the optimiser calls it many times)
  std::vector<Pose> workspace; ///< `--workspace N`: poses that must stay within stroke, and tolerant-workspace's
  double min_strut_length = 0; ///< L / 10
  int nominal_dof = 6;         ///< of the start: the design must keep it
};

/// The design a file gets for the variables `x`: ToSpec(x) with every
/// coordinate rounded to the largest power of ten ≤ 1e-9 L, so that the file
/// carries no digits below what the analysis resolves.
HexapodSpec DesignOf(const Problem& problem, const std::vector<double>& x);

struct Figures {
  double objective = 0;  ///< to minimise (maximised figures negated); +inf when infeasible
  double violation = 0;  ///< Σ of the constraints' violations (lengths / L; 1 for instability); 0: feasible
  std::vector<std::string> violations;  ///< in words
  FaultScan scan;      ///< at the pose
  std::vector<double> r2_cv2;  ///< per k: the squared coefficient of variation of r² over the k-sets
  double tolerant_fraction = 0;  ///< tolerant-workspace: of the workspace poses, those of order ≥ K
};

/// What a user asks of the optimiser (the command line's --vary, --objective,
/// --kinds, --max-faults, --workspace, --seed).
struct Request {
  std::string vary = "points";  ///< points (±20 % of L), points:D, or symmetric
  Objective objective = Objective::kR2Spread;
  ScanOptions scan;             ///< kinds, K, analysis options (threads: the optimiser's own, one)
  int workspace = 0;            ///< poses to sample within the strokes (0: none)
  unsigned seed = 1;            ///< of the sampled poses
};

/// The design rules of docs/optimize.md: the variables
/// and their box (points ±D, default 0.2 L; or the symmetric parametrisation of
/// an even number of struts, the box containing the start), struts no shorter
/// than L/10, the workspace poses. Throws InputError (at `file` for what the
/// file decides, at the command line for the request) when the request cannot be met.
Problem MakeProblem(const Mechanism& file_mechanism, const HexapodSpec& spec, const Pose& pose,
                    const Request& request, const std::string& file);

/// The start's figures, after the checks that need them: a stable start (its
/// DOF kept by every candidate), the data the objective needs, a feasible start.
Figures CheckStart(Problem& problem, const std::string& file);

/// The mechanism of a candidate at `pose`: the file's extras, the candidate's points and home lengths.
Mechanism Candidate(const Problem& problem, const HexapodSpec& spec, const Pose& pose);

/// Constraints then objective of the candidate `spec`.
Figures Evaluate(const Problem& problem, const HexapodSpec& spec);

}  // namespace ocmb::design
