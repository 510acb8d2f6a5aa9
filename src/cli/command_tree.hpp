#pragma once
// The command line's own definitions as data: the commands, their options and
// positionals, read from the CLI11 tree that parses them. `ocmb completion` and
// `ocmb man` write shell completion and the man page from it, so neither can
// lose an option the parser has.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ocmb::cli {

/// One option or positional argument of a command.
struct ArgumentInfo {
  std::vector<std::string> names;    ///< "-o", "--output" (short first); a positional's name, e.g. "FILE"
  std::string value;                 ///< the value's kind ("TEXT", "INT", "FLOAT"); empty for a flag
  std::vector<std::string> choices;  ///< the values an IsMember check allows, e.g. text, json, yaml
  std::string description;
  std::string group;                 ///< the help's heading ("Options", "Model files (…)")
  bool repeatable = false;           ///< may be given more than once, or takes several values
  bool required = false;
};

struct CommandInfo {
  std::string name, description;
  std::vector<ArgumentInfo> options;      ///< in the order of --help, --help first
  std::vector<ArgumentInfo> positionals;  ///< in their order
};

struct CommandTree {
  std::string program, description;
  std::vector<ArgumentInfo> options;  ///< the program's own (--help, --version)
  std::vector<CommandInfo> commands;  ///< visible commands, in registration order (hidden ones left out)
};

/// The tree of `app`: its options and every visible subcommand's.
CommandTree DescribeCommands(const CLI::App& app);

}  // namespace ocmb::cli
