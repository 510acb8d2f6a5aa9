#include <cmath>
#include <cstdio>

#include "ocmb/io/report.hpp"

#include "json_values.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

ordered_json ReportTree(const Analysis& a) {
  ordered_json r;
  r["format"] = "ocmb-report";
  r["version"] = 1;
  r["mechanism"] = a.mechanism;
  r["units"] = {{"length", a.length_unit}, {"angle", "rad"}};
  r["faults"] = a.faults;
  r["characteristic_length"] = Number(a.characteristic_length);
  r["rank_tol"] = a.rank_tol;
  r["method"] = a.method;
  r["counts"] = {{"joints", a.joints}, {"active", a.active}, {"passive", a.passive},
                 {"constraints", a.constraints}};
  r["stable"] = a.stable;
  r["unactuated_task_motion"] = Directions(a.kinematics.unactuated_task_motion);
  r["dof"] = a.dof;
  r["nominal_dof"] = a.nominal_dof;
  r["redundant_constraints"] = a.redundant_constraints;
  r["case"] = a.case_number;
  r["active_joints"] = a.active_names;
  r["T"] = Rows(a.T);
  r["T_projector"] = Rows(a.T_projector);
  r["Jbar"] = Rows(a.Jbar);
  r["ellipsoid_units"] = "dimensionless: V = [w; v/L], prismatic rates / L, L = characteristic_length";
  r["velocity_ellipsoid"] = {{"semi_axes", Vector(a.velocity.semi_axes)},
                             {"axes", Directions(a.velocity.axes)}};
  r["force_ellipsoid"] = {{"semi_axes", Vector(a.force.semi_axes)},
                          {"axes", Directions(a.force.axes)},
                          {"unbounded_axes", Directions(a.force.unbounded_axes)}};
  r["internal_force"] = {{"redundant_dimension", a.internal_redundant_dimension},
                         {"dependent_dimension", a.internal_dependent_dimension},
                         {"actuator_null_directions", Directions(a.actuator_null_directions)},
                         {"resolvable", a.internal_force_resolvable}};
  ordered_json task;
  task["given"] = a.task.given;
  task["required"] = Names(a.task.required);
  task["rank"] = a.task.rank.rank;
  task["available"] = a.task.available;
  task["semi_axes"] = Vector(a.task.semi_axes);
  task["axes"] = Directions(a.task.axes);
  task["nominal_semi_axes"] = Vector(a.task.nominal_semi_axes);
  if (!a.task.physical_unit.empty()) {
    task["semi_axes_physical"] = Vector(a.task.semi_axes_physical);
    task["nominal_semi_axes_physical"] = Vector(a.task.nominal_semi_axes_physical);
    task["physical_unit"] = a.task.physical_unit;
  }
  task["manipulability_ratio"] = Number(a.task.manipulability_ratio);
  r["task"] = task;
  if (a.hexapod) {
    const HexapodResult& h = *a.hexapod;
    r["hexapod"] = {{"inverse_jacobian", Rows(h.M)},
                    {"residual_M_Jbar_minus_T", Number(h.residual_M_Jbar_minus_T)},
                    {"struts", h.strut_names},
                    {"strut_lengths", Vector(h.strut_lengths)},
                    {"within_stroke", h.has_stroke ? ordered_json(h.within_stroke) : ordered_json(nullptr)}};
  }
  ordered_json margins;
  for (const RankDecision& d : a.rank_margins)
    margins[d.what] = {{"matrix", d.matrix}, {"rank", d.rank}, {"smallest_kept", Number(d.smallest_kept)},
                       {"largest_dropped", Number(d.largest_dropped)},
                       {"ill_conditioned", d.ill_conditioned}};
  r["rank_margins"] = margins;
  r["ill_conditioned"] = a.ill_conditioned;
  r["counting_estimate"] = {{"n", a.counting.n}, {"m1", a.counting.m1}, {"m2", a.counting.m2},
                            {"stable", a.counting.stable}};
  r["verdict"] = {{"tolerated", a.verdict.tolerated}, {"reasons", a.verdict.reasons}};
  return r;
}

void WriteJsonReport(const Analysis& analysis, std::ostream& out) {
  out << ReportTree(analysis).dump(2) << "\n";
}

}  // namespace ocmb::io
