// ocmb: analysis of over-constrained rigid multibody systems. main() is the one
// place that turns exceptions into exit codes (docs/command-line.md "Exit codes").
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "ocmb/error.hpp"
#include "ocmb/version.hpp"

int main(int argc, char** argv) {
  using namespace ocmb;
  CLI::App app{std::string("ocmb ") + kVersion +
               ": differential kinematics, static forces and fault tolerance of over-constrained "
               "rigid multibody systems"};
  app.set_version_flag("--version", std::string("ocmb ") + kVersion);
  app.require_subcommand(1);
  int exit_code = cli::kOk;
  cli::RegisterAnalyze(app, exit_code);
  cli::RegisterValidate(app, exit_code);
  cli::RegisterScan(app, exit_code);
  cli::RegisterReliability(app, exit_code);
  cli::RegisterMerge(app, exit_code);
  cli::RegisterPlot(app, exit_code);
  cli::RegisterTrack(app, exit_code);
  cli::RegisterDiff(app, exit_code);
  cli::RegisterDraw(app, exit_code);
  cli::RegisterMap(app, exit_code);
  cli::RegisterCertify(app, exit_code);
  cli::RegisterReport(app, exit_code);
  cli::RegisterOptimize(app, exit_code);
  cli::RegisterImport(app, exit_code);
  cli::RegisterImporter(app);
  cli::RegisterCompletion(app, exit_code);
  cli::RegisterMan(app, exit_code);
  try {
    app.parse(argc, argv);
    return exit_code;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    const std::string unknown = cli::UnknownOptionMessage(app);
    std::cerr << "command line: error: " << (unknown.empty() ? e.what() : unknown)
              << "\n       run 'ocmb --help' or 'ocmb COMMAND --help'\n";
    return cli::kBadInput;
  } catch (const CLI::ParseError& e) {
    const std::string unknown = cli::UnknownOptionMessage(app);  // a misspelt command is not a missing one
    std::cerr << "command line: error: " << (unknown.empty() ? e.what() : unknown) << "\n       run 'ocmb --help' or 'ocmb COMMAND --help'\n";
    return cli::kBadInput;
  } catch (const InputError& e) {
    std::cerr << e.Formatted() << "\n";
    return cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n  this is a bug in ocmb; please report it with the input file\n";
    return cli::kInternal;
  }
}
