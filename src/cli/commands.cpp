#include "cli/commands.hpp"

#include <cstdio>
#include <iostream>

#include "common/names.hpp"
#include "common/number_text.hpp"
#include "ocmb/error.hpp"

namespace ocmb::cli {

FaultSet CommandLineFaults(const io::LoadedMechanism& loaded, const std::vector<std::string>& scenarios,
                           const std::vector<std::string>& fails) {
  return io::AssembleFaultSet(loaded, scenarios, fails, "command line", "--scenario", "--fail");
}

Output::Output(const std::string& path) : path_(path) {
  if (path.empty() || path == "-") return;
  file_ = std::make_unique<std::ofstream>(path);
  if (!*file_) throw InputError("cannot write '" + path + "': check that its folder exists and is writable", "command line");
}

void Output::Close() {
  if (!file_) {
    std::cout.flush();
    return;
  }
  file_->close();
  if (!*file_) throw InputError("writing '" + path_ + "' failed (disk full?)", "command line");
}

std::string UnknownOptionMessage(const CLI::App& app) {
  const auto used = app.get_subcommands();
  const CLI::App& cmd = used.empty() ? app : *used.back();
  if (used.empty()) {  // a misspelt command: 'ocmb analyse'
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands({}))
      if (!sub->get_group().empty()) commands.push_back(sub->get_name());  // hidden ones (ocmb man) left out
    for (const std::string& arg : app.remaining())
      if (!arg.empty() && arg[0] != '-')
        return "'ocmb' has no command '" + arg + "'" + Suggest(arg, NearestNames(arg, commands), "commands");
  }
  for (const std::string& arg : cmd.remaining()) {
    if (arg.size() < 2 || arg[0] != '-' || (arg[1] >= '0' && arg[1] <= '9') || arg[1] == '.') continue;
    const std::string name = arg.substr(0, arg.find('='));
    std::vector<std::string> options;
    for (const CLI::Option* o : cmd.get_options()) {
      if (o == cmd.get_help_ptr()) continue;
      for (const std::string& l : o->get_lnames()) options.push_back("--" + l);
      for (const std::string& s : o->get_snames()) options.push_back("-" + s);
    }
    const std::string command = used.empty() ? "'ocmb'" : "'ocmb " + cmd.get_name() + "'";
    return command + " has no option '" + name + "'" + Suggest(name, NearestNames(name, options), "options");
  }
  return "";
}

std::array<int, 2> PlotCoordinates(const io::LoadedMechanism& loaded, const std::string& command) {
  const std::vector<int>& task = loaded.task_in_file_order;
  if (task.size() < 2) return {0, 1};
  if (task.size() > 2) {
    std::string all;
    for (int c : task) all += std::string(all.empty() ? "" : ", ") + kTaskCoordinateNames[c];
    std::cerr << command << ": the task has " << task.size() << " coordinates (" << all << "); plotting the first two, "
              << kTaskCoordinateNames[task[0]] << ", " << kTaskCoordinateNames[task[1]]
              << " (choose others with --coords)\n";
  }
  return {task[0], task[1]};
}

void PrintWarnings(const io::LoadedMechanism& loaded) {
  for (const std::string& w : loaded.warnings) std::cerr << w << "\n";
}

Options AnalysisArgs::ToOptions() const {
  Options options;
  options.rank_tol = rank_tol;
  StringToMethod(method, &options.method);
  RequireValid(options, "command line");
  return options;
}

void AddFaultOptions(CLI::App* cmd, std::vector<std::string>& fails, std::vector<std::string>& scenarios) {
  cmd->add_option("--fail", fails,
                  "fault(s): CHAIN-JOINT[.AXIS][:stuck|:torque] or CHAIN:lost; repeatable or "
                  "comma-separated, e.g. --fail strut4-top")
      ->allow_extra_args(false);
  cmd->add_option("--scenario", scenarios, "a named fault set from the file's 'scenarios'; repeatable")
      ->allow_extra_args(false);
}

void AddAnalysisOptions(CLI::App* cmd, AnalysisArgs& args) {
  cmd->add_option("--rank-tol", args.rank_tol, "relative tolerance of every rank decision (default " + PowerOfTen(kDefaultRankTol) + ")");
  cmd->add_option("--method", args.method,
                  "fast (per-chain reciprocal wrenches, default) or dense (the paper's stacked J_C form)")
      ->check(CLI::IsMember({"fast", "dense"}));
}

void ParseShard(const std::string& text, int& index, int& count) {
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &extra) != 2)
    throw InputError("--shard '" + text + "': write I/N with 0 ≤ I < N, e.g. --shard 0/4", "command line");
}

}  // namespace ocmb::cli
