// `ocmb certify` reports (include/ocmb/io/report/certify_report.hpp): the JSON tree and the text summary.
#include "ocmb/io/report/certify_report.hpp"

#include "common/number_text.hpp"
#include "ocmb/units.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

bool Named(const PoseBox& whole, int k) { return whole[static_cast<size_t>(k)].hi > whole[static_cast<size_t>(k)].lo; }

}  // namespace

ordered_json CertifyBoundsTree(const PoseBox& box, const PoseBox& whole, const ReportUnits& units) {
  ordered_json b = ordered_json::object();
  for (int k = 0; k < 6; ++k) {
    if (!Named(whole, k)) continue;
    const double f = ToFile(k, units);
    b[kTaskCoordinateNames[static_cast<size_t>(k)]] = {RoundedToReported(box[static_cast<size_t>(k)].lo * f),
                                                        RoundedToReported(box[static_cast<size_t>(k)].hi * f)};
  }
  return b;
}

ordered_json CertifyReportTree(const Certification& c, const std::string& mechanism, const ReportUnits& units) {
  const PoseBox& whole = c.options.box;
  ordered_json r;
  r["format"] = "ocmb-certify";
  r["version"] = 1;
  r["mechanism"] = mechanism;
  r["units"] = {{"length", units.length}, {"angle", units.angle}, {"force", units.force}};
  r["pose"] = PoseTree(c.centre, units);
  r["box"] = CertifyBoundsTree(whole, whole, units);
  r["max_faults"] = c.options.scan.max_faults;
  ordered_json options = ScanOptionsTree(c.options.scan);
  options["resolution"] = c.options.resolution;
  options["time_limit"] = c.options.time_limit;
  options["margin"] = CertifyMargin(c.options.scan.analysis.rank_tol);
  r["options"] = options;
  r["universe"] = c.universe;
  r["fault_sets"] = c.fault_sets;
  r["fractions"] = {{"certified", RoundedToReported(c.certified)},
                    {"failing", RoundedToReported(c.failing)},
                    {"undecided", RoundedToReported(c.undecided)}};
  ordered_json boxes = ordered_json::array();
  for (const CertifiedBox& b : c.boxes) {
    ordered_json e;
    e["bounds"] = CertifyBoundsTree(b.bounds, whole, units);
    e["status"] = ToString(b.status);
    e["cause"] = b.cause.empty() ? ordered_json(nullptr) : ordered_json(b.cause);
    if (b.witness >= 0) e["witness"] = b.witness;
    boxes.push_back(e);
  }
  r["boxes"] = boxes;
  ordered_json witnesses = ordered_json::array();
  for (const Witness& w : c.witnesses) {
    ordered_json offset = ordered_json::object();
    for (int k = 0; k < 6; ++k)
      if (Named(whole, k))
        offset[kTaskCoordinateNames[static_cast<size_t>(k)]] =
            RoundedToReported(w.offset[static_cast<size_t>(k)] * ToFile(k, units));
    witnesses.push_back({{"offset", offset}, {"pose", PoseTree(w.pose, units)}, {"faults", w.faults},
                         {"status", ToString(w.status)}});
  }
  r["witnesses"] = witnesses;
  r["undecided_causes"] = c.undecided_causes;
  r["timed_out"] = c.timed_out;
  r["seconds"] = RoundedToReported(c.seconds);
  return r;
}

namespace {

std::string Percent(double fraction) { return Fixed(100 * fraction, 4) + " %"; }

std::string BoundsText(const ordered_json& bounds, const ordered_json& units) {
  std::string out;
  for (const auto& [axis, range] : bounds.items()) {
    const std::string unit = units[axis[0] == 'r' ? "angle" : "length"];
    out += (out.empty() ? "" : ", ") + axis + " " + Significant(range[0].get<double>(), 6) + " to " +
           Significant(range[1].get<double>(), 6) + " " + unit;
  }
  return out;
}

}  // namespace

void WriteCertifyText(const ordered_json& r, std::ostream& out) {
  const int K = r["max_faults"];
  out << "Certified workspace of " << r["mechanism"].get<std::string>() << "\n";
  out << "  box (offsets from the file's pose): " << BoundsText(r["box"], r["units"]) << "\n";
  out << "  universe: " << r["universe"].size() << " faults, " << r["fault_sets"].get<std::uint64_t>()
      << " sets of up to " << K << " (kinds " << r["options"]["kinds"].dump() << ")\n";
  out << "  margin: sigma_min >= " << Significant(r["options"]["margin"].get<double>(), 3)
      << " x sigma_max on every strut-line condition\n";
  int counts[3] = {0, 0, 0};
  for (const auto& b : r["boxes"]) {
    const std::string s = b["status"];
    ++counts[s == "certified" ? 0 : s == "failing" ? 1 : 2];
  }
  out << "\n";
  out << "  certified  " << Percent(r["fractions"]["certified"].get<double>()) << " of the volume (" << counts[0]
      << " boxes): every set of <= " << K << " faults tolerated at every pose, every strut within its stroke\n";
  out << "  failing    " << Percent(r["fractions"]["failing"].get<double>()) << " (" << counts[1]
      << " boxes): each holds a witness, re-checked on the dense path\n";
  out << "  undecided  " << Percent(r["fractions"]["undecided"].get<double>()) << " (" << counts[2] << " boxes)\n";
  if (!r["undecided_causes"].empty()) {
    out << "\nUndecided causes:\n";
    for (const auto& c : r["undecided_causes"]) out << "  " << c.get<std::string>() << "\n";
  }
  const auto& w = r["witnesses"];
  if (!w.empty()) {
    out << "\nWitnesses (" << w.size() << (w.size() > 5 ? ", the first 5" : "") << "):\n";
    for (size_t i = 0; i < w.size() && i < 5; ++i) {
      std::string where;
      for (const auto& [axis, value] : w[i]["offset"].items())
        where += (where.empty() ? "" : ", ") + axis + " " + Significant(value.get<double>(), 6);
      std::string faults;
      for (const auto& f : w[i]["faults"]) faults += (faults.empty() ? "" : ", ") + f.get<std::string>();
      out << "  at " << where << ": " << (faults.empty() ? std::string("no faults") : faults) << " "
          << w[i]["status"].get<std::string>() << "\n";
    }
  }
  out << "\n" << (r["timed_out"].get<bool>() ? "Stopped at the time limit after " : "Time: ")
      << Fixed(r["seconds"].get<double>(), 2) << " s\n";
}

}  // namespace ocmb::io
