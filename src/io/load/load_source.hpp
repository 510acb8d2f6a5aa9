#pragma once
// Internal to the mechanism loader: a file's text read and syntax-checked into
// a located yaml-cpp tree (load_source.cpp), before any key is mapped.
#include <yaml-cpp/yaml.h>

#include <string>

namespace ocmb::io::loader {

/// A file's text, what messages call it, and whether to read it as JSON.
struct Source {
  std::string text, name;
  bool json = false;
};

/// Reads `path` ("-" reads standard input). JSON when the name ends in .json
/// or, on standard input, when the text starts with '{' or '['.
Source ReadSource(const std::string& path);

/// Syntax-checks (JSON strictly) and parses into a located yaml-cpp tree: at
/// most 64 MiB, brackets nested at most 64 deep, strict JSON (nlohmann) first
/// when `json`, then yaml-cpp, whose error after a tab in the indentation
/// blames the tab. Each failure throws InputError at its line and column in
/// `display_name`.
YAML::Node ParseTree(const std::string& text, const std::string& display_name, bool json);

}  // namespace ocmb::io::loader
