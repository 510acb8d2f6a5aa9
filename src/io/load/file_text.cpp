// Reading input files with located errors (include/ocmb/io/load/file_text.hpp).
#include "ocmb/io/load/file_text.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/load/line_column.hpp"
#include "ocmb/error.hpp"

namespace ocmb::io {

namespace {

// A comment (// or /* */) where the parser stopped: JSON has none, say so.
bool CommentAt(const std::string& text, size_t byte) {
  for (size_t o = byte > 2 ? byte - 2 : 0; o <= byte + 1 && o + 1 < text.size(); ++o)
    if (text[o] == '/' && (text[o + 1] == '/' || text[o + 1] == '*')) return true;
  return false;
}

}  // namespace

std::string DisplayName(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string ReadFileText(const std::string& path) {
  std::ostringstream buffer;
  if (path == "-") {
    buffer << std::cin.rdbuf();
    return buffer.str();
  }
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError("'" + path + "' is a directory; give a file", path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "': no such file or not readable", path);
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::ordered_json ParseJson(const std::string& text, const std::string& display_name, const std::string& hint) {
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, column] = LineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    if (const size_t p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    if (CommentAt(text, e.byte > 0 ? e.byte - 1 : 0))
      what = "a comment: JSON has no comments; remove it, or write the file in YAML, where '#' starts one";
    throw InputError("invalid JSON: " + what + hint, display_name, line, column);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (e.g. 1E400): nlohmann names it but gives no
    // position, so locate the number it names (found by the fuzzer: it escaped as exit 3).
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const std::string number = open < close ? what.substr(open + 1, close - open - 1) : "";
    const size_t at = number.empty() ? std::string::npos : text.find(number);
    const auto [line, column] = at == std::string::npos ? std::pair<int, int>{0, 0} : LineColumn(text, at);
    throw InputError("invalid JSON: number " + number + " is out of range; write a finite number" + hint,
                     display_name, line, column);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("invalid JSON: ") + e.what() + hint, display_name);
  }
}

}  // namespace ocmb::io
