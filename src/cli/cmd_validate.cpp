// ocmb validate FILE…: load each file (and its scenarios) and report what it holds.
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "common/number_text.hpp"
#include "ocmb/error.hpp"

namespace ocmb::cli {

namespace {

// "; limits on 8 of 8 actuators, load 50 kg, rates for rx, ry" (empty without capacity data).
std::string CapacitySummary(const Mechanism& m) {
  int actuators = 0, limited = 0;
  for (const Chain& c : m.chains)
    for (const Joint& j : c.joints)
      for (const Axis& a : j.axes)
        if (a.active) {
          ++actuators;
          limited += a.force_limit || a.velocity_limit ? 1 : 0;
        }
  std::ostringstream out;
  if (limited > 0) out << "; limits on " << limited << " of " << actuators << " actuators";
  if (m.load) out << "; load " << m.load->mass << " kg";
  if (m.task_rates.size() > 0) {
    out << "; rates for";
    for (int r : m.task_required) out << " " << kTaskCoordinateNames[r];
  }
  return out.str();
}

// "; reliability over 87600 h, 3 overrides" (docs/reliability.md; empty without it).
std::string ReliabilitySummary(const io::LoadedMechanism& loaded) {
  if (!loaded.reliability) return "";
  return "; reliability over " + Significant(loaded.reliability->mission_time, 6) + " h, " +
         std::to_string(loaded.reliability->per.size()) + " override(s)";
}

}  // namespace

void RegisterValidate(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "Check mechanism files without analysing them");
  cmd->add_option("FILE", *files, "mechanism files; '-' reads standard input")->required();
  cmd->callback([files, &exit_code] {
    exit_code = kOk;
    for (const std::string& f : *files) {
      try {
        const io::LoadedMechanism loaded = io::LoadMechanismFile(f);
        PrintWarnings(loaded);
        const Mechanism& m = loaded.mechanism;
        std::cout << (f == "-" ? "<stdin>" : f) << ": ok: '" << m.name << "', " << m.chains.size()
                  << " chains, " << m.AxisCount() << " one-axis joints, " << loaded.scenarios.size()
                  << " scenario(s)" << CapacitySummary(m) << ReliabilitySummary(loaded) << "\n";
      } catch (const InputError& e) {
        std::cerr << e.Formatted() << "\n";
        exit_code = kBadInput;
      }
    }
  });
}

}  // namespace ocmb::cli
