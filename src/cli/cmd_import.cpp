// ocmb import MODEL.sdf|MODEL.xml [-o OUT.yaml] [--model NAME] [--ground LINK]
//             [--payload LINK] [--actuated NAMES]… [--task COORDS]
// (docs/import.md); and the importer every command's loader uses.
#include <iostream>

#include "cli/commands.hpp"
#include "ocmb/error.hpp"
#ifdef OCMB_HAVE_IMPORT
#include "ocmb/import/import.hpp"
#endif

namespace ocmb::cli {

namespace {

const char* const kHowToGet =
    "this ocmb was built without its importer: run scripts/setup --import (it installs libsdformat-dev and "
    "libmujoco-dev and rebuilds)";

struct ImportArgs {
  std::string file, output;
};

// What a model file does not say, from the command line of whichever command
// reads one (one command runs per process).
struct ModelArgs {
  std::string model, ground, payload;
  std::vector<std::string> actuated, task;
};
ModelArgs model_args;

// "a,b" "c" -> a, b, c
std::vector<std::string> Items(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& v : values) {
    size_t start = 0;
    while (start <= v.size()) {
      const size_t comma = std::min(v.find(',', start), v.size());
      if (comma > start) out.push_back(v.substr(start, comma - start));
      start = comma + 1;
    }
  }
  return out;
}

void AddModelOptions(CLI::App* cmd) {
  const char* group = "Model files (.sdf SDFormat, .xml MJCF)";
  cmd->add_option("--model", model_args.model, "which model of an SDFormat world with several")->group(group);
  cmd->add_option("--ground", model_args.ground, "a link (body) fixed to the ground besides the world")->group(group);
  cmd->add_option("--payload", model_args.payload, "the payload link (body); default: where the chains from the ground meet")
      ->group(group);
  cmd->add_option("--actuated", model_args.actuated,
                  "active joints, names or globs (repeatable or comma-separated); default: MJCF's actuators, "
                  "or every prismatic joint of an SDFormat model")
      ->group(group);
  cmd->add_option("--task", model_args.task, "required task coordinates (comma-separated: rx,ry,rz,x,y,z); default: none")
      ->group(group);
}

#ifdef OCMB_HAVE_IMPORT
import::ImportOptions ModelImportOptions() {
  import::ImportOptions options;
  options.model = model_args.model;
  options.ground = model_args.ground;
  options.payload = model_args.payload;
  options.actuated = Items(model_args.actuated);
  options.task = Items(model_args.task);
  return options;
}

std::string ImportForLoader(const std::string& path, std::vector<std::string>* notes) {
  import::Imported imported = import::ImportModelFile(path, ModelImportOptions());
  if (notes) *notes = imported.notes;
  return imported.yaml;
}
#endif

}  // namespace

void RegisterImporter(CLI::App& app) {
#ifdef OCMB_HAVE_IMPORT
  io::SetModelImporter(&ImportForLoader);
#endif
  for (CLI::App* cmd : app.get_subcommands([](CLI::App* c) { return c->get_option_no_throw("FILE") != nullptr; }))
    AddModelOptions(cmd);
}

void RegisterImport(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand("import", "Write an ocmb file (general chains) from a simulator's model: "
                                               "SDFormat (.sdf) or MJCF (.xml)");
  cmd->add_option("MODEL", args->file, "the model file: .sdf (SDFormat) or .xml (MJCF)")->required();
  cmd->add_option("-o,--output", args->output, "write the ocmb file here instead of standard output");
  AddModelOptions(cmd);
  cmd->callback([args, &exit_code] {
#ifdef OCMB_HAVE_IMPORT
    const import::Imported imported = import::ImportModelFile(args->file, ModelImportOptions());
    // The written file must load: the same loader every command uses checks it.
    const io::LoadedMechanism loaded = io::LoadMechanismText(imported.yaml, args->file + " (imported)", false);
    for (const std::string& n : imported.notes) std::cerr << n << "\n";
    PrintWarnings(loaded);
    Output out(args->output);
    out.stream() << imported.yaml;
    out.Close();
    if (!args->output.empty())
      std::cerr << "import: wrote " << args->output << ": " << loaded.mechanism.chains.size() << " chains, "
                << [&] {
                     int n = 0;
                     for (const Chain& c : loaded.mechanism.chains) n += c.AxisCount();
                     return n;
                   }()
                << " joint axes\n";
    exit_code = kOk;
#else
    throw InputError(std::string("ocmb import: ") + kHowToGet, args->file);
#endif
  });
}

}  // namespace ocmb::cli
