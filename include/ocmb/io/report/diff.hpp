#pragma once
/// `ocmb diff` (docs/diff-merge.md "Golden reports": reports are basis-independent): compares two
/// analysis reports (JSON, schema `ocmb-report` v1) by what the mathematics
/// fixes. T and J̄ are unique only up to T → T·Q, J̄ → J̄·Q with Q orthogonal,
/// and a direction only up to its sign, so the comparison uses
///   - T Tᵀ (T's range projector) and J̄ Tᵀ (J̄ in the actuator rates), and the
///     projector onto range(J̄) of dimension `dof`;
///   - for each ellipsoid (velocity, force, task), the semi-axes, and the
///     projector onto the span of each group of equal semi-axes' axes;
///   - projectors onto unactuated_task_motion, force_ellipsoid.unbounded_axes
///     and internal_force.actuator_null_directions;
///   - ‖M J̄ − T‖: both below `residual_bound` counts as the same;
///   - `faults` as a set;
///   - `rank_margins` in full when both reports come from one `method`; across
///     methods (which decide on different matrices, by design) only the rank
///     of each decision whose `matrix` names agree; `method` itself is not
///     compared. `strict_margins` compares both as plain values.
/// Every other key, known or not (e.g. the keys of future report kinds), is
/// compared as a plain JSON value: numbers within rtol/atol, integers, strings,
/// booleans and null exactly, objects key by key, arrays entry by entry.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ocmb::io {

struct DiffOptions {
  double rtol = 1e-8;            ///< numbers a, b agree when |a − b| ≤ atol + rtol·max(|a|, |b|)
  double atol = 1e-10;           ///< in the report's own units
  double residual_bound = 1e-9;  ///< ‖M J̄ − T‖ values both at or below this are equal
  bool strict_margins = false;   ///< compare `method` and every rank margin as plain values
};

/// One difference, printed `path: a vs b (note)`; `path` is the report key
/// (`velocity_ellipsoid.semi_axes[1]`, `Jbar.range_projector[3][4]`).
struct Difference {
  std::string path, a, b, note;
  std::string ToString() const;
};

/// Reads a report ("-" reads standard input) and checks that it is one: an
/// object with "format" "ocmb-report" (or "ocmb-scan") and "version": 1.
/// Throws InputError with file:line:column for unreadable files, directories,
/// bad JSON and other formats.
nlohmann::ordered_json ReadReportFile(const std::string& path);
/// The same from text; `display_name` is what error messages call the file.
nlohmann::ordered_json ReadReportText(const std::string& text, const std::string& display_name);

/// The differences between reports `a` and `b` (empty when they are the same),
/// in a's key order, then keys only b has.
std::vector<Difference> DiffReports(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b,
                                    const DiffOptions& options = {});

}  // namespace ocmb::io
