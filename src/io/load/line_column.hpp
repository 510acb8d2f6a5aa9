#pragma once
// The 1-based line and column of a byte offset in a text: where the loader and
// `ocmb diff` point their messages (docs/command-line.md "Exit codes": file:line:column).
#include <cstddef>
#include <string>
#include <utility>

namespace ocmb::io {

inline std::pair<int, int> LineColumn(const std::string& text, size_t byte) {
  int line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace ocmb::io
