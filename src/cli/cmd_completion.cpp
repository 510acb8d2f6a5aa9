// ocmb completion bash|zsh|fish: a completion script for the shell, written from
// the command line's own tree (command_tree.hpp), so it offers every command and
// every option the parser knows, and the values of every option that has a fixed set.
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_tree.hpp"
#include "cli/commands.hpp"
#include "ocmb/version.hpp"

namespace ocmb::cli {

namespace {

std::string Joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// A case pattern of bash: -o|--output.
std::string Alternatives(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

std::vector<std::string> AllNames(const std::vector<ArgumentInfo>& options) {
  std::vector<std::string> names;
  for (const ArgumentInfo& o : options) names.insert(names.end(), o.names.begin(), o.names.end());
  return names;
}

// Single quotes for sh-like shells: 'it'\''s'.
std::string ShQuoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void WriteBash(const CommandTree& tree, std::ostream& out) {
  std::vector<std::string> commands;
  for (const CommandInfo& c : tree.commands) commands.push_back(c.name);
  out << "# bash completion for ocmb " << kVersion << ", written by 'ocmb completion bash' from its command line.\n"
      << "_ocmb() {\n"
      << "    local cur prev cmd i\n"
      << "    COMPREPLY=()\n"
      << "    cur=${COMP_WORDS[COMP_CWORD]}\n"
      << "    prev=${COMP_WORDS[COMP_CWORD-1]}\n"
      << "    # --option=value: bash splits the word at '=' (COMP_WORDBREAKS)\n"
      << "    if [[ $cur == = ]]; then cur=\"\"; elif [[ $prev == = ]]; then prev=${COMP_WORDS[COMP_CWORD-2]}; fi\n"
      << "    cmd=\"\"\n"
      << "    for ((i = 1; i < COMP_CWORD; i++)); do\n"
      << "        case ${COMP_WORDS[i]} in -*) ;; *) cmd=${COMP_WORDS[i]}; break ;; esac\n"
      << "    done\n"
      << "    case $cmd in\n"
      << "    \"\")\n"
      << "        if [[ $cur == -* ]]; then\n"
      << "            COMPREPLY=($(compgen -W " << ShQuoted(Joined(AllNames(tree.options))) << " -- \"$cur\"))\n"
      << "        else\n"
      << "            COMPREPLY=($(compgen -W " << ShQuoted(Joined(commands)) << " -- \"$cur\"))\n"
      << "        fi\n"
      << "        return 0 ;;\n";
  for (const CommandInfo& c : tree.commands) {
    out << "    " << c.name << ")\n        case $prev in\n";
    std::vector<std::string> takes_value;
    for (const ArgumentInfo& o : c.options) {
      if (o.value.empty()) continue;
      if (!o.choices.empty())
        out << "        " << Alternatives(o.names) << ") COMPREPLY=($(compgen -W " << ShQuoted(Joined(o.choices))
            << " -- \"$cur\")); return 0 ;;\n";
      else
        takes_value.insert(takes_value.end(), o.names.begin(), o.names.end());
    }
    if (!takes_value.empty())
      out << "        " << Alternatives(takes_value) << ") return 0 ;;  # a value: the shell's default (file names)\n";
    out << "        esac\n"
        << "        if [[ $cur == -* ]]; then\n"
        << "            COMPREPLY=($(compgen -W " << ShQuoted(Joined(AllNames(c.options))) << " -- \"$cur\"))\n";
    for (const ArgumentInfo& p : c.positionals)
      if (!p.choices.empty()) {
        out << "        else\n"
            << "            COMPREPLY=($(compgen -W " << ShQuoted(Joined(p.choices)) << " -- \"$cur\"))\n";
        break;
      }
    out << "        fi\n        return 0 ;;\n";
  }
  out << "    esac\n"
      << "}\n"
      << "complete -o default -F _ocmb ocmb\n";
}

// zsh's _arguments: brackets and colons in an explanation are escaped.
std::string ZshExplanation(const std::string& s) {
  std::string e;
  for (const char c : s) {
    if (c == '[' || c == ']' || c == ':' || c == '\\') e += '\\';
    e += c;
  }
  return e;
}

std::string ZshAction(const ArgumentInfo& a) {
  if (!a.choices.empty()) return "(" + Joined(a.choices) + ")";
  return "_files";
}

void WriteZsh(const CommandTree& tree, std::ostream& out) {
  out << "#compdef ocmb\n"
      << "# zsh completion for ocmb " << kVersion << ", written by 'ocmb completion zsh' from its command line.\n"
      << "_ocmb() {\n"
      << "    local curcontext=\"$curcontext\" state line\n"
      << "    typeset -A opt_args\n"
      << "    local -a commands\n"
      << "    commands=(\n";
  for (const CommandInfo& c : tree.commands) out << "        " << ShQuoted(c.name + ":" + c.description) << "\n";
  out << "    )\n    _arguments -C \\\n";
  for (const ArgumentInfo& o : tree.options)
    for (const std::string& n : o.names)
      out << "        " << ShQuoted("(- *)" + n + "[" + ZshExplanation(o.description) + "]") << " \\\n";
  out << "        '1: :->command' \\\n"
      << "        '*:: :->arguments' && return 0\n"
      << "    case $state in\n"
      << "    command) _describe -t commands 'ocmb command' commands ;;\n"
      << "    arguments)\n"
      << "        case $words[1] in\n";
  for (const CommandInfo& c : tree.commands) {
    out << "        " << c.name << ")\n            _arguments \\\n";
    for (const ArgumentInfo& o : c.options)
      for (const std::string& n : o.names) {
        std::string spec = (o.repeatable ? "*" : "") + n;
        if (!o.value.empty()) spec += n.size() == 2 ? "+" : "=";
        spec += "[" + ZshExplanation(o.description) + "]";
        if (!o.value.empty()) spec += ":" + o.value + ":" + ZshAction(o);
        out << "                " << ShQuoted(spec) << " \\\n";
      }
    int position = 1;
    for (const ArgumentInfo& p : c.positionals) {
      const std::string where = p.repeatable ? "*" : std::to_string(position++);
      out << "                " << ShQuoted(where + ":" + p.names[0] + ":" + ZshAction(p)) << " \\\n";
    }
    out << "                && return 0 ;;\n";
  }
  out << "        esac ;;\n"
      << "    esac\n"
      << "}\n"
      << "if [[ ${zsh_eval_context[-1]} == loadautofunc ]]; then _ocmb \"$@\"; else compdef _ocmb ocmb; fi\n";
}

// fish's single quotes: \' and \\ inside.
std::string FishQuoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'' || c == '\\') q += '\\';
    q += c;
  }
  return q + "'";
}

void WriteFishOption(const ArgumentInfo& o, const std::string& condition, std::ostream& out) {
  out << "complete -c ocmb -n " << FishQuoted(condition);
  for (const std::string& n : o.names) out << (n.size() == 2 ? " -s " + n.substr(1) : " -l " + n.substr(2));
  if (!o.choices.empty()) out << " -x -a " << FishQuoted(Joined(o.choices));
  else if (!o.value.empty()) out << " -r";
  out << " -d " << FishQuoted(o.description) << "\n";
}

void WriteFish(const CommandTree& tree, std::ostream& out) {
  out << "# fish completion for ocmb " << kVersion << ", written by 'ocmb completion fish' from its command line.\n"
      << "complete -c ocmb -n __fish_use_subcommand -f\n";
  for (const ArgumentInfo& o : tree.options) WriteFishOption(o, "__fish_use_subcommand", out);
  for (const CommandInfo& c : tree.commands)
    out << "complete -c ocmb -n __fish_use_subcommand -a " << c.name << " -d " << FishQuoted(c.description) << "\n";
  for (const CommandInfo& c : tree.commands) {
    const std::string condition = "__fish_seen_subcommand_from " + c.name;
    for (const ArgumentInfo& o : c.options) WriteFishOption(o, condition, out);
    for (const ArgumentInfo& p : c.positionals)
      if (!p.choices.empty())
        out << "complete -c ocmb -n " << FishQuoted(condition) << " -f -a " << FishQuoted(Joined(p.choices)) << "\n";
  }
}

}  // namespace

void RegisterCompletion(CLI::App& app, int& exit_code) {
  auto shell = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("completion", "Print a completion script for bash, zsh or fish, from the "
                                                   "command line's own definitions");
  cmd->add_option("SHELL", *shell, "bash, zsh or fish; e.g. source <(ocmb completion bash)")
      ->required()
      ->check(CLI::IsMember({"bash", "zsh", "fish"}));
  cmd->callback([&app, shell, &exit_code] {
    const CommandTree tree = DescribeCommands(app);
    std::ostringstream script;
    if (*shell == "bash") WriteBash(tree, script);
    else if (*shell == "zsh") WriteZsh(tree, script);
    else WriteFish(tree, script);
    std::cout << script.str();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
