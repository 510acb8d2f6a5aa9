// ocmb draw FILE [--fail F]… [--scenario NAME]… -o OUT.svg
// The mechanism at its pose in four views, with the faults marked (docs/draw.md).
#include "cli/commands.hpp"
#include "ocmb/io/pictures/mechanism_svg.hpp"

namespace ocmb::cli {

void RegisterDraw(CLI::App& app, int& exit_code) {
  struct DrawArgs {
    std::string file, output;
    std::vector<std::string> fails, scenarios;
  };
  auto args = std::make_shared<DrawArgs>();
  CLI::App* cmd = app.add_subcommand("draw", "SVG of the mechanism at its pose: isometric, front, side and top "
                                             "views, joints by type, faults marked");
  cmd->add_option("FILE", args->file, "mechanism file (.yaml, .yml or .json); '-' reads standard input")->required();
  AddFaultOptions(cmd, args->fails, args->scenarios);
  cmd->add_option("-o,--output", args->output, "write the SVG to this file (default: standard output)");
  cmd->callback([args, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(args->file);
    PrintWarnings(loaded);
    const FaultSet faults = CommandLineFaults(loaded, args->scenarios, args->fails);
    Output out(args->output);
    io::WriteMechanismSvg(loaded.mechanism, faults, out.stream());
    out.Close();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
