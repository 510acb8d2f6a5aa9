#include <cmath>
#include <cstdio>
#include <iomanip>

#include "ocmb/io/report/report.hpp"

#include "io/report/json_values.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

// Actuator forces per nominal actuator: null for a free or lost one.
ordered_json Forces(const VectorXd& tau) {
  ordered_json out = ordered_json::array();
  for (Eigen::Index i = 0; i < tau.size(); ++i) out.push_back(std::isnan(tau[i]) ? ordered_json(nullptr) : Number(tau[i]));
  return out;
}

// Each direction as a screw axis in file units: {direction, point, pitch} (a slide: point and pitch null).
ordered_json Screws(const Analysis& a, const MatrixXd& twists) {
  ordered_json out = ordered_json::array();
  for (Eigen::Index c = 0; c < twists.cols(); ++c) {
    const ScrewAxis s = ScrewOf(twists.col(c), a.characteristic_length, a.payload_origin);
    out.push_back({{"direction", Vector(s.direction)},
                   {"point", s.translation ? ordered_json(nullptr) : Vector(s.point)},
                   {"pitch", s.translation ? ordered_json(nullptr) : Number(s.pitch)}});
  }
  return out;
}

ordered_json CapacityTree(const CapacityResult& c) {
  ordered_json t;
  t["actuators"] = c.actuators;
  if (c.load) {
    t["actuator_forces"] = Forces(c.actuator_forces);
    t["nominal_actuator_forces"] = Forces(c.nominal_actuator_forces);
    t["load_utilization"] = Number(c.load_utilization);
    t["nominal_load_utilization"] = Number(c.nominal_load_utilization);
    t["load_holds"] = c.load_holds;
    t["load_along_unactuated_motion"] = c.load_along_unactuated_motion;
    t["worst_load_vertex"] = Vector(c.worst_load_vertex);
    t["limiting"] = c.limiting;
  }
  if (c.rates) {
    t["rate_utilization"] = Number(c.rate_utilization);
    t["nominal_rate_utilization"] = Number(c.nominal_rate_utilization);
    t["rates_reached"] = c.rates_reached;
    t["worst_rate_vertex"] = Vector(c.worst_rate_vertex);
    t["rate_limiting"] = c.rate_limiting;
  }
  return t;
}

}  // namespace

ordered_json ReportTree(const Analysis& a) {
  ordered_json r;
  r["format"] = "ocmb-report";
  r["version"] = 1;
  r["mechanism"] = a.mechanism;
  r["units"] = {{"length", a.length_unit}, {"angle", "rad"}, {"force", a.force_unit}};
  r["faults"] = a.faults;
  r["characteristic_length"] = Number(a.characteristic_length);
  r["rank_tol"] = a.rank_tol;
  r["method"] = a.method;
  r["counts"] = {{"joints", a.joints()}, {"active", a.active()}, {"passive", a.passive()},
                 {"constraints", a.constraints()}};
  r["stable"] = a.stable();
  r["unactuated_task_motion"] = Directions(a.dimensionless.unactuated_task_motion);
  r["unactuated_screws"] = Screws(a, a.dimensionless.unactuated_task_motion);
  r["lost_motion"] = Directions(a.lost_motion);
  r["lost_screws"] = Screws(a, a.lost_motion);
  r["dof"] = a.dof();
  r["nominal_dof"] = a.nominal_dof;
  r["redundant_constraints"] = a.redundant_constraints();
  r["case"] = a.case_number();
  r["active_joints"] = a.active_names;
  r["T"] = Rows(a.T_file);
  r["T_projector"] = Rows(a.T_projector);
  r["Jbar"] = Rows(a.Jbar_file);
  r["ellipsoid_units"] = "dimensionless: V = [w; v/L], prismatic rates / L, L = characteristic_length";
  r["velocity_ellipsoid"] = {{"semi_axes", Vector(a.velocity.semi_axes)},
                             {"axes", Directions(a.velocity.axes)}};
  r["force_ellipsoid"] = {{"semi_axes", Vector(a.force.semi_axes)},
                          {"axes", Directions(a.force.axes)},
                          {"unbounded_axes", Directions(a.force.unbounded_axes)}};
  r["manipulability"] = {{"velocity_ratio", Number(a.manipulability.velocity_ratio)},
                         {"force_ratio", Number(a.manipulability.force_ratio)}};
  r["internal_force"] = {{"redundant_dimension", a.internal_redundant_dimension()},
                         {"dependent_dimension", a.internal_dependent_dimension()},
                         {"actuator_null_directions", Directions(a.actuator_null_directions)},
                         {"resolvable", a.internal_force_resolvable()}};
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
  if (a.capacity) r["capacity"] = CapacityTree(*a.capacity);
  r["ill_conditioned"] = a.ill_conditioned;
  r["counting_estimate"] = {{"n", a.counting.n}, {"m1", a.counting.m1}, {"m2", a.counting.m2},
                            {"stable", a.counting.stable}};
  std::vector<std::string> codes;
  for (Reason reason : a.verdict.reasons) codes.push_back(ToString(reason));
  // The codes decide (ocmb diff compares them and the numbers elsewhere in the
  // report); the reasons are the same in words, one sentence per code.
  r["verdict"] = {{"status", ToString(a.verdict.status)}, {"tolerated", a.verdict.tolerated()},
                  {"codes", codes}, {"reasons", VerdictReasons(a)}};
  return r;
}

void WriteJsonReport(const Analysis& analysis, std::ostream& out) {
  // Streamed, not dump()ed into one string first: a 2000-strut report is 200 MB of text.
  const std::streamsize width = out.width();
  out << std::setw(2) << ReportTree(analysis) << "\n";
  out.width(width);
}

}  // namespace ocmb::io
