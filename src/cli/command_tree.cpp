#include "cli/command_tree.hpp"

namespace ocmb::cli {

namespace {

// CLI11's type name with its checks' descriptions: "TEXT:{text,json,yaml}",
// "INT:INT in [1 - 100000]"; the value's kind, and an IsMember check's values.
void ReadTypeName(const std::string& type_name, ArgumentInfo& a) {
  const size_t colon = type_name.find(':');
  a.value = type_name.substr(0, colon);
  if (colon == std::string::npos) return;
  const std::string checks = type_name.substr(colon + 1);
  const size_t open = checks.find('{'), close = checks.find('}');
  if (open != 0 || close == std::string::npos) return;
  std::string item;
  for (const char c : checks.substr(1, close - 1) + ",") {
    if (c != ',') {
      item += c;
    } else if (!item.empty()) {
      a.choices.push_back(item);
      item.clear();
    }
  }
}

ArgumentInfo Describe(const CLI::Option& o) {
  ArgumentInfo a;
  if (o.get_positional() && !o.nonpositional()) {
    a.names.push_back(o.get_name(true));
  } else {
    for (const std::string& s : o.get_snames()) a.names.push_back("-" + s);
    for (const std::string& l : o.get_lnames()) a.names.push_back("--" + l);
  }
  if (o.get_type_size_max() > 0) ReadTypeName(o.get_type_name(), a);
  a.description = o.get_description();
  a.group = o.get_group();
  a.repeatable = o.get_items_expected_max() > 1 || o.get_expected_max() > 1;
  a.required = o.get_required();
  return a;
}

void DescribeOptions(const CLI::App& app, std::vector<ArgumentInfo>& options, std::vector<ArgumentInfo>* positionals) {
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_group().empty()) continue;  // hidden
    const bool positional = o->get_positional() && !o->nonpositional();
    if (positional && positionals) positionals->push_back(Describe(*o));
    else if (!positional) options.push_back(Describe(*o));
  }
}

}  // namespace

CommandTree DescribeCommands(const CLI::App& app) {
  CommandTree tree;
  tree.program = "ocmb";  // not argv[0], which CLI11 takes as the name once it parsed
  tree.description = app.get_description();
  DescribeOptions(app, tree.options, nullptr);
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_group().empty()) continue;  // a hidden command (ocmb man)
    CommandInfo c;
    c.name = sub->get_name();
    c.description = sub->get_description();
    DescribeOptions(*sub, c.options, &c.positionals);
    tree.commands.push_back(std::move(c));
  }
  return tree;
}

}  // namespace ocmb::cli
