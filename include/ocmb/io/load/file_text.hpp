#pragma once
/// Reading input files with located errors (docs/command-line.md "Exit codes"): one rule for
/// the mechanism loader, `ocmb diff` and `ocmb merge`.
#include <nlohmann/json.hpp>

#include <string>

namespace ocmb::io {

/// The bytes of `path`; "-" reads standard input. Throws InputError (at the
/// file) for a folder or a file that cannot be opened.
std::string ReadFileText(const std::string& path);

/// What messages call `path`: "<stdin>" for "-".
std::string DisplayName(const std::string& path);

/// `text` parsed as JSON (key order kept). A syntax error or a number out of
/// range throws InputError at its line and column in `display_name`, the
/// message ending with `hint` (e.g. what the file should be).
nlohmann::ordered_json ParseJson(const std::string& text, const std::string& display_name,
                                 const std::string& hint = "");

}  // namespace ocmb::io
