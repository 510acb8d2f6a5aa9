// ocmb man [-o FILE]: the man page ocmb.1 in roff, written from the command
// line's own tree (command_tree.hpp): a section per command with its usage and
// every option, as --help lists them. The build runs it (cmake/manual.cmake);
// hidden from --help and from completion.
#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_tree.hpp"
#include "cli/commands.hpp"
#include "ocmb/version.hpp"

namespace ocmb::cli {

namespace {

// Text for roff: backslashes and hyphens escaped, a line never starting with a
// control character, and anything beyond ASCII as \[uXXXX] (no input encoding to guess).
std::string Roff(const std::string& text) {
  std::string r;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c == '\\') r += "\\e";
      else if (c == '-') r += "\\-";
      else r += static_cast<char>(c);
      ++i;
      continue;
    }
    const int length = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : 2;
    unsigned code = c & (length == 4 ? 0x07u : length == 3 ? 0x0fu : 0x1fu);
    for (int k = 1; k < length && i + k < text.size(); ++k) code = (code << 6) | (text[i + k] & 0x3fu);
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "\\[u%04X]", code);
    r += buffer;
    i += static_cast<size_t>(length);
  }
  if (!r.empty() && (r[0] == '.' || r[0] == '\'')) r = "\\&" + r;
  return r;
}

// "differential kinematics, …" as a sentence: "Differential kinematics, …".
std::string Sentence(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

void WriteArgument(const ArgumentInfo& a, std::ostream& out) {
  out << ".TP\n";
  std::string names;
  for (const std::string& n : a.names) names += (names.empty() ? "" : ", ") + ("\\fB" + Roff(n) + "\\fR");
  out << names;
  if (!a.choices.empty()) {
    std::string choices;
    for (const std::string& c : a.choices) choices += (choices.empty() ? "" : "|") + Roff(c);
    out << " \\fI" << choices << "\\fR";
  } else if (!a.value.empty() && a.names[0][0] == '-') {
    out << " \\fI" << Roff(a.value) << "\\fR";
  }
  if (a.repeatable) out << " ...";
  const bool positional = a.names.size() == 1 && a.names[0][0] != '-';  // the usage line says it is required
  out << "\n" << Roff(a.description) << (a.required && !positional ? " (required)" : "") << "\n";
}

void WriteManPage(const CommandTree& tree, std::ostream& out) {
  out << ".\\\" The man page of ocmb " << kVersion << ", written by 'ocmb man' from its command line.\n"
      << ".TH OCMB 1 \"\" \"ocmb " << kVersion << "\" \"User Commands\"\n"
      << ".SH NAME\nocmb \\- over\\-constrained multibody analysis and fault tolerance\n"
      << ".SH SYNOPSIS\n.B ocmb\n.I COMMAND\n[\\fIOPTIONS\\fR] [\\fIARGUMENTS\\fR]\n.br\n"
      << ".B ocmb\n.I COMMAND\n.B \\-\\-help\n.br\n.B ocmb \\-\\-version\n"
      << ".SH DESCRIPTION\n" << Roff(Sentence(tree.description.substr(tree.description.find(": ") + 2))) << ".\n"
      << ".PP\nEach command has a section below, with every option its \\fB\\-\\-help\\fR lists. "
         "The manual (the Markdown pages of docs/, installed in share/doc/ocmb, or the site scripts/docs builds "
         "from them) "
         "has a page per command, the concepts, the file format and the report keys.\n"
      << ".SH COMMANDS\n";
  for (const CommandInfo& c : tree.commands) out << ".TP\n.B " << c.name << "\n" << Roff(c.description) << "\n";
  out << ".SH OPTIONS\n";
  for (const ArgumentInfo& o : tree.options) WriteArgument(o, out);
  for (const CommandInfo& c : tree.commands) {
    out << ".SH \"OCMB " << Upper(c.name) << "\"\n.B ocmb " << c.name << "\n[\\fIOPTIONS\\fR]";
    for (const ArgumentInfo& p : c.positionals)
      out << " " << (p.required ? "" : "[") << "\\fI" << Roff(p.names[0]) << "\\fR" << (p.repeatable ? " ..." : "")
          << (p.required ? "" : "]");
    out << "\n.PP\n" << Roff(c.description) << ".\n";
    for (const ArgumentInfo& p : c.positionals) WriteArgument(p, out);
    std::string group;
    for (const ArgumentInfo& o : c.options) {
      if (o.group != group && o.group != "Options") out << ".PP\n" << Roff(o.group) << ":\n";
      group = o.group;
      WriteArgument(o, out);
    }
  }
  out << ".SH \"EXIT STATUS\"\n"
      << ".TP\n.B " << kOk << "\nran (whatever the verdict, unless a check was asked for)\n"
      << ".TP\n.B " << kCheckFailed
      << "\na requested check failed: \\-\\-require\\-tolerated, diff's reports differ, "
         "certify \\-\\-require\\-certified\n"
      << ".TP\n.B " << kBadInput
      << "\nbad input or usage: \\fIfile\\fR:\\fIline\\fR:\\fIcolumn\\fR: error: ... on standard error\n"
      << ".TP\n.B " << kInternal << "\ninternal error (a bug in ocmb)\n"
      << ".TP\n.B " << kInterrupted << "\nscan interrupted by Ctrl\\-C: the sets analysed so far, marked partial\n"
      << ".SH \"SEE ALSO\"\n"
      << "The manual: docs/index.md in the source tree, installed as share/doc/ocmb/docs/index.md "
         "(docs/command\\-line.md, docs/file\\-format.md, docs/report\\-keys.md, ...; ocmb's messages name its "
         "pages so); \\fBocmb completion\\fR \\fIbash\\fR|\\fIzsh\\fR|\\fIfish\\fR for shell completion.\n";
}

}  // namespace

void RegisterMan(CLI::App& app, int& exit_code) {
  auto output = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("man", "Print the man page ocmb.1 (roff) from the command line's definitions");
  cmd->group("");  // hidden: the build runs it
  cmd->add_option("-o,--output", *output, "write it to this file instead of standard output");
  cmd->callback([&app, output, &exit_code] {
    std::ostringstream page;
    WriteManPage(DescribeCommands(app), page);
    Output out(*output);
    out.stream() << page.str();
    out.Close();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
