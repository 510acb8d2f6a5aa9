#include "ocmb/io/report/track_report.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/number_text.hpp"
#include "io/report/json_values.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

ordered_json Path(const std::vector<Eigen::Vector2d>& points) {
  ordered_json out = ordered_json::array();
  for (const Eigen::Vector2d& p : points) out.push_back({Number(p.x()), Number(p.y())});
  return out;
}

// A table entry: "-" where the figure is not finite.
std::string Entry(double x, int digits = 4) { return std::isfinite(x) ? Significant(x, digits) : "-"; }

std::string Csv(double x) { return std::isfinite(x) ? Significant(x, kReportedDigits) : ""; }

std::string CoordinateNames(const std::array<int, 2>& c) {
  return std::string(kTaskCoordinateNames[c[0]]) + ", " + kTaskCoordinateNames[c[1]];
}

double Relative(const Tracking& r, double error) {
  return r.spiral.amplitude > 0 ? error / r.spiral.amplitude : std::nan("");
}

}  // namespace

// --- ocmb track -------------------------------------------------------------------

ordered_json TrackTree(const Tracking& r, const Mechanism& m) {
  ordered_json t;
  t["format"] = "ocmb-track";
  t["version"] = 1;
  t["mechanism"] = m.name;
  t["units"] = {{"length", m.length_unit}, {"angle", "rad"}, {"time", "normalised: the spiral takes 1"}};
  t["faults"] = r.faults;
  t["coordinates"] = Names(std::vector<int>(r.coordinates.begin(), r.coordinates.end()));
  t["task_unit"] = r.unit;
  t["length_scale"] = Number(r.length_scale);
  t["spiral"] = {{"turns", Number(r.spiral.turns)},
                 {"amplitude", Number(r.spiral.amplitude)},
                 {"samples", r.spiral.samples},
                 {"duration", 1}};
  t["integrator"] = "RKMK4 on SO(3) x R^3; mechanism rebuilt at each stage pose and re-analysed with the faults";
  t["traced"] = "integral of the task rows of V = Jbar thetabar_dot (translations: displacement; "
                "rotations: integrated angular velocity about the base axes)";
  ordered_json cases;
  for (const TrackCase& c : r.cases) {
    ordered_json k;
    k["rms_error"] = Number(c.rms_error);
    k["max_error"] = Number(c.max_error);
    k["relative_rms_error"] = Number(Relative(r, c.rms_error));
    k["internal_fight"] = Number(c.internal_fight);
    k["internal_fight_max"] = Number(c.internal_fight_max);
    k["internal_fight_relative"] = Number(c.internal_fight_relative);
    k["max_strut_displacement"] = Number(c.max_strut_displacement);
    k["stroke_use"] = Number(c.stroke_use);
    k["within_stroke"] = std::isfinite(c.stroke_use) ? ordered_json(c.within_stroke) : ordered_json(nullptr);
    const Pose& end = c.poses.back();
    k["final_pose"] = {{"position", Vector(end.p_BP_B)}, {"rpy", Vector(end.rpy)}};
    k["path"] = Path(c.path);
    cases[ToString(c.kind)] = k;
  }
  t["cases"] = cases;
  ordered_json time = ordered_json::array();
  for (double x : r.time) time.push_back(Number(x));
  t["time"] = time;
  t["desired"] = Path(r.desired);
  return t;
}

void WriteTrackJson(const Tracking& r, const Mechanism& m, std::ostream& out) {
  out << TrackTree(r, m).dump(2) << "\n";
}

void WriteTrackCsv(const Tracking& r, std::ostream& out) {
  out << "case,rms_error,max_error,relative_rms_error,internal_fight,internal_fight_max,"
         "internal_fight_relative,max_strut_displacement,stroke_use,within_stroke\n";
  for (const TrackCase& c : r.cases)
    out << ToString(c.kind) << "," << Csv(c.rms_error) << "," << Csv(c.max_error) << ","
        << Csv(Relative(r, c.rms_error)) << "," << Csv(c.internal_fight) << "," << Csv(c.internal_fight_max) << ","
        << Csv(c.internal_fight_relative) << "," << Csv(c.max_strut_displacement) << "," << Csv(c.stroke_use)
        << "," << (std::isfinite(c.stroke_use) ? (c.within_stroke ? "true" : "false") : "") << "\n";
}

void WriteTrackText(const Tracking& r, const Mechanism& m, std::ostream& out) {
  std::string faults;
  for (size_t i = 0; i < r.faults.size(); ++i) faults += (i ? ", " : "") + r.faults[i];
  out << "ocmb track: " << m.name << "\n"
      << "  faults: " << (faults.empty() ? "none" : faults) << "\n"
      << "  spiral in " << CoordinateNames(r.coordinates) << ": amplitude " << Entry(r.spiral.amplitude) << " "
      << r.unit << ", " << Entry(r.spiral.turns) << " turns, " << r.spiral.samples
      << " RKMK4 steps (time normalised to 1)\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-12s %12s %12s %10s %14s %10s %12s\n", "case", "rms error", "max error",
                "rms/ampl.", "internal fight", "fight/cmd", "stroke use");
  out << line;
  for (const TrackCase& c : r.cases) {
    std::snprintf(line, sizeof line, "  %-12s %12s %12s %10s %14s %10s %12s\n", ToString(c.kind).c_str(),
                  Entry(c.rms_error, 3).c_str(), Entry(c.max_error, 3).c_str(), Entry(Relative(r, c.rms_error), 3).c_str(),
                  Entry(c.internal_fight, 3).c_str(), Entry(c.internal_fight_relative, 3).c_str(),
                  std::isfinite(c.stroke_use) ? (Entry(100 * c.stroke_use, 3) + " %").c_str() : "no stroke");
    out << line;
  }
  out << "\n  errors in " << r.unit << "; internal fight = RMS of |(I - T T^T) theta_cmd| in " << m.length_unit
      << " per unit time (fight/cmd: its largest share of |theta_cmd|);\n"
      << "  stroke use: largest |strut displacement from home| / stroke along the path\n";
  const TrackCase& uncorrected = r.cases[1];
  const TrackCase& corrected = r.cases[2];
  if (corrected.rms_error > 0)
    out << "  uncorrected / corrected RMS error: " << Entry(uncorrected.rms_error / corrected.rms_error, 3) << "\n";
}

// --- analyze --export-controller ----------------------------------------------------

ordered_json ControllerTree(const Analysis& a) {
  const ControllerMaps c = ControllerFor(a);
  ordered_json t;
  t["format"] = "ocmb-controller";
  t["version"] = 1;
  t["mechanism"] = a.mechanism;
  t["units"] = {{"length", a.length_unit}, {"angle", "rad"}};
  t["faults"] = a.faults;
  t["dof"] = a.dof();
  t["stable"] = a.stable();
  t["tolerated"] = a.verdict.tolerated();
  t["active_joints"] = a.active_names;
  t["task_coordinates"] = Names(c.coordinates);
  t["task_rank"] = c.task_rank;
  t["T"] = Rows(c.T_file);
  t["T_projector"] = Rows(c.T_projector);
  t["Jbar"] = Rows(c.Jbar_file);
  t["S"] = Rows(c.S);
  t["SJbar"] = Rows(c.SJbar_file);
  t["command_map"] = Rows(c.command_map);
  t["task_null_motions"] = Directions(c.task_null_motions);
  if (a.hexapod) t["inverse_jacobian"] = Rows(a.hexapod->M);
  t["usage"] = {
      {"T", "theta_a_dot = T thetabar_dot: the actuator rates that honour the constraints (rows: active_joints)"},
      {"T_projector", "T T^T: projects any actuator command onto the feasible ones"},
      {"Jbar", "V = Jbar thetabar_dot, V = [w; v] of the payload origin, base frame, rows rx ry rz x y z"},
      {"S", "selects the task coordinates from V"},
      {"command_map", "theta_a_dot = T (S Jbar)^+ x_dot: actuator rates for a task velocity x_dot"},
      {"task_null_motions",
       "basis of T N(S Jbar): feasible actuator motions that leave the task coordinates unchanged"},
      {"inverse_jacobian", "M of paper eq. (29), rows of the still-actuated struts; M Jbar = T (eq. 32)"}};
  return t;
}

void WriteControllerJson(const Analysis& analysis, std::ostream& out) {
  out << ControllerTree(analysis).dump(2) << "\n";
}

}  // namespace ocmb::io
