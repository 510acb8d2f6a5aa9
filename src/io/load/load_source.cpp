// Mechanism files, first step: the text and its syntax (size, nesting, tabs,
// strict JSON), parsed into a yaml-cpp tree whose nodes know their line and
// column. The mapping onto a Mechanism is load.cpp's.
#include "io/load/load_source.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <utility>

#include "io/load/line_column.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/file_text.hpp"

namespace ocmb::io::loader {

Source ReadSource(const std::string& path) {
  Source s;
  s.name = DisplayName(path);
  s.text = ReadFileText(path);
  s.json = path.size() > 5 && path.substr(path.size() - 5) == ".json";
  if (path == "-") {
    const size_t first = s.text.find_first_not_of(" \t\r\n");
    s.json = first != std::string::npos && (s.text[first] == '{' || s.text[first] == '[');
  }
  return s;
}

namespace {

// Flow nesting ([ and {) deeper than any mechanism needs: yaml-cpp gives up
// near 500 levels with an unhelpful message, so stop earlier and say where.
void CheckNesting(const std::string& text, const std::string& display_name) {
  constexpr int kMaxDepth = 64;
  int depth = 0;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == '\\' && quote == '"') ++i;
      else if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\n')) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        const auto [line, column] = LineColumn(text, i);
        throw InputError("brackets are nested more than " + std::to_string(kMaxDepth) +
                             " deep here; a mechanism file needs a few levels (check for a runaway '[' or '{')",
                         display_name, line, column);
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
}

// The first tab in the indentation of a block-context line (1-based line and
// column), or {0, 0}. YAML indents with spaces only; yaml-cpp says "illegal map
// value" somewhere after such a tab. Lines inside flow brackets, inside a quoted
// scalar spanning lines or in a block scalar's body (`|`, `>`), and comment
// lines, may start with tabs and are skipped.
std::pair<int, int> IndentationTab(const std::string& text) {
  int depth = 0, line = 0;
  char quote = 0;
  int block_indent = -1;  // indentation of the line that opened a block scalar
  size_t start = 0;
  while (start < text.size()) {
    ++line;
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view row(text.data() + start, end - start);
    const size_t spaces = std::min(row.find_first_not_of(' '), row.size());
    const size_t content = std::min(row.find_first_not_of(" \t\r"), row.size());
    const size_t tab = row.substr(0, content).find('\t');
    start = end + 1;
    if (block_indent >= 0) {
      const bool blank = content == row.size() && tab == std::string_view::npos;
      if (blank || static_cast<int>(spaces) > block_indent) continue;
      block_indent = -1;
    }
    const bool block_context = depth == 0 && quote == 0;
    const bool comment = content < row.size() && row[content] == '#';
    if (block_context && tab != std::string_view::npos && !comment) return {line, static_cast<int>(tab) + 1};
    // The rest of the line: quotes, brackets, comments, a block scalar indicator at its end.
    char previous = ' ';
    size_t last = std::string_view::npos;  // last character outside a comment
    for (size_t i = content; i < row.size(); ++i) {
      const char c = row[i];
      if (quote) {
        if (c == '\\' && quote == '"') ++i;
        else if (c == quote) quote = 0;
        last = i;
        continue;
      }
      if (c == '#' && (previous == ' ' || previous == '\t' || i == content)) break;
      if ((c == '"' || c == '\'') && (i == content || std::string_view(" \t[{,:-?").find(previous) != std::string_view::npos))
        quote = c;
      else if (c == '[' || c == '{') ++depth;
      else if ((c == ']' || c == '}') && depth > 0) --depth;
      if (c != ' ' && c != '\t' && c != '\r') last = i;
      previous = c;
    }
    if (depth == 0 && quote == 0 && last != std::string_view::npos) {
      size_t indicator = last;
      while (indicator > content && (std::isdigit(static_cast<unsigned char>(row[indicator])) ||
                                     row[indicator] == '+' || row[indicator] == '-'))
        --indicator;
      const bool opens = (row[indicator] == '|' || row[indicator] == '>') &&
                         (indicator == content || row[indicator - 1] == ' ' || row[indicator - 1] == '\t');
      if (opens) block_indent = static_cast<int>(spaces);
    }
  }
  return {0, 0};
}

}  // namespace

YAML::Node ParseTree(const std::string& text, const std::string& display_name, bool json) {
  constexpr size_t kMaxBytes = 64 << 20;
  if (text.size() > kMaxBytes)
    throw InputError("the file is " + std::to_string(text.size() >> 20) + " MiB; input files are limited to 64 MiB", display_name);
  CheckNesting(text, display_name);
  std::string yaml_text = text;
  if (json) {
    // Strict JSON syntax first (nlohmann), then the same text through yaml-cpp for
    // line and column of every node. JSON allows tabs only between tokens, so
    // turning them into spaces keeps every position.
    ParseJson(text, display_name);
    std::replace(yaml_text.begin(), yaml_text.end(), '\t', ' ');
  }
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    // A tab in the indentation at or before the place yaml-cpp gave up is the cause.
    if (const auto [line, column] = IndentationTab(text); line > 0 && line <= e.mark.line + 1)
      throw InputError("a tab in the indentation here; YAML indents with spaces only (replace the tab with spaces)",
                       display_name, line, column);
    throw InputError("invalid YAML: " + e.msg + " (check the brackets, quotes and indentation here)",
                     display_name, e.mark.line + 1, e.mark.column + 1);
  }
}

}  // namespace ocmb::io::loader
