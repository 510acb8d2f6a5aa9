// ocmb validate FILE…: load each file (and its scenarios) and report what it holds.
#include <iostream>

#include "common.hpp"
#include "ocmb/error.hpp"

namespace ocmb::cli {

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
                  << " scenario(s)\n";
      } catch (const InputError& e) {
        std::cerr << e.Formatted() << "\n";
        exit_code = kBadInput;
      }
    }
  });
}

}  // namespace ocmb::cli
