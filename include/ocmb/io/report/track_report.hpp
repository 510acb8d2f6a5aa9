#pragma once
/// Writers for `ocmb track` (text, CSV, JSON schema `ocmb-track` v1) and for
/// `ocmb analyze --export-controller` (JSON schema `ocmb-controller` v1).
/// Numbers as in the reports: 12 significant digits, |x| < 1e-13 written as 0,
/// non-finite as null.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/control/track.hpp"

namespace ocmb::io {

/// Keys: format, version, mechanism, units, faults[], coordinates[], task_unit,
/// length_scale, spiral {turns, amplitude, samples, duration}, integrator,
/// cases {nominal|uncorrected|corrected: {rms_error, max_error,
/// relative_rms_error, internal_fight, internal_fight_max,
/// internal_fight_relative, max_strut_displacement, stroke_use, within_stroke,
/// final_pose {position, rpy}, path[[x, y]…]}}, time[], desired[[x, y]…].
nlohmann::ordered_json TrackTree(const Tracking& result, const Mechanism& mechanism);
void WriteTrackJson(const Tracking& result, const Mechanism& mechanism, std::ostream& out);
/// One row per case: case, rms_error, max_error, relative_rms_error,
/// internal_fight, internal_fight_max, internal_fight_relative,
/// max_strut_displacement, stroke_use, within_stroke.
void WriteTrackCsv(const Tracking& result, std::ostream& out);
void WriteTrackText(const Tracking& result, const Mechanism& mechanism, std::ostream& out);

/// What a controller needs after the analysed faults (see ControllerFor): T,
/// T Tᵀ, J̄, the task selection S, S J̄, the command map T (S J̄)⁺ and a basis
/// of the feasible actuator motions that leave the task unchanged, T·N(S J̄);
/// for hexapods the inverse Jacobian M. File units, angles in rad.
nlohmann::ordered_json ControllerTree(const Analysis& analysis);
void WriteControllerJson(const Analysis& analysis, std::ostream& out);

}  // namespace ocmb::io
