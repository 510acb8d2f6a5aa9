#pragma once
// Shared by the subcommands: exit codes, faults from the command line, output files.
#include <CLI/CLI.hpp>

#include <array>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ocmb/io/load/load.hpp"
#include "ocmb/kinematics/kinematics.hpp"

namespace ocmb::cli {

enum ExitCode { kOk = 0, kCheckFailed = 1, kBadInput = 2, kInternal = 3, kInterrupted = 130 };

/// The fault set of `--scenario` names then `--fail` items (each may be comma
/// separated), duplicates dropped. Errors name the offending option value.
FaultSet CommandLineFaults(const io::LoadedMechanism& loaded, const std::vector<std::string>& scenarios,
                           const std::vector<std::string>& fails);

/// Standard output, or the file `path` (throws InputError when it cannot be written).
class Output {
 public:
  explicit Output(const std::string& path);
  std::ostream& stream() { return file_ ? *file_ : std::cout; }
  void Close();

 private:
  std::string path_;
  std::unique_ptr<std::ofstream> file_;
};

/// `--fail` and `--scenario`, shared by the commands that take a fault set.
void AddFaultOptions(CLI::App* cmd, std::vector<std::string>& fails, std::vector<std::string>& scenarios);

/// `--rank-tol` and `--method`, shared by the commands that analyse.
struct AnalysisArgs {
  double rank_tol = kDefaultRankTol;
  std::string method = "fast";
  Options ToOptions() const;
};
void AddAnalysisOptions(CLI::App* cmd, AnalysisArgs& args);

/// After CLI11 found arguments it did not expect: for a word where a command
/// belongs, "'ocmb' has no command 'analyse'; did you mean 'analyze'? …"; else for
/// the first that looks like an option, "'ocmb analyze' has no option '--faults';
/// did you mean '--fail'? valid options: …" (the question only when one is close); else "".
std::string UnknownOptionMessage(const CLI::App& app);

/// `--shard I/N` (scan, reliability) into index and count; InputError unless it reads
/// as two integers (their range is the options' IsValid).
void ParseShard(const std::string& text, int& index, int& count);

/// The plane of `ocmb plot`: the file's first two task coordinates, in its
/// order, when it lists two or more (said on stderr, as "COMMAND: …", when it
/// lists more), else rx, ry.
std::array<int, 2> PlotCoordinates(const io::LoadedMechanism& loaded, const std::string& command);

/// Prints the loader's warnings to stderr.
void PrintWarnings(const io::LoadedMechanism& loaded);

void RegisterAnalyze(CLI::App& app, int& exit_code);
void RegisterValidate(CLI::App& app, int& exit_code);
void RegisterScan(CLI::App& app, int& exit_code);
void RegisterReliability(CLI::App& app, int& exit_code);
void RegisterMerge(CLI::App& app, int& exit_code);
void RegisterPlot(CLI::App& app, int& exit_code);
void RegisterTrack(CLI::App& app, int& exit_code);
void RegisterDiff(CLI::App& app, int& exit_code);
void RegisterDraw(CLI::App& app, int& exit_code);
void RegisterMap(CLI::App& app, int& exit_code);
void RegisterCertify(CLI::App& app, int& exit_code);
void RegisterReport(CLI::App& app, int& exit_code);
void RegisterOptimize(CLI::App& app, int& exit_code);
void RegisterImport(CLI::App& app, int& exit_code);
/// `ocmb completion SHELL` and the hidden `ocmb man`: shell completion and the man page
/// from the command tree (command_tree.hpp). After every other command is registered.
void RegisterCompletion(CLI::App& app, int& exit_code);
void RegisterMan(CLI::App& app, int& exit_code);
/// Lets every command's loader read .sdf and .xml (when the importer is built),
/// and gives every command with a FILE the options of a model file (--model,
/// --ground, --payload, --actuated, --task). After every command is registered.
void RegisterImporter(CLI::App& app);

}  // namespace ocmb::cli
