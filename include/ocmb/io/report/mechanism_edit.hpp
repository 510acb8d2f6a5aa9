#pragma once
/// A mechanism file rewritten with new strut points (`ocmb optimize`): the
/// source's keys, units, strokes, limits, loads, tasks and scenarios kept, only
/// each strut's `base` and `top` replaced, in YAML or JSON.
#include <ostream>
#include <string>

#include "ocmb/model/hexapod.hpp"

namespace ocmb::io {

/// Writes the hexapod file `source_path` (YAML or JSON, by its extension) with
/// the struts' points of `spec` (file length unit; struts in file order), as
/// JSON when `json` (else YAML, after `comment` as `# ` lines; JSON has no
/// comments and drops it). Throws InputError when the file cannot be read or
/// is not a hexapod file.
void WriteWithStrutPoints(const std::string& source_path, const HexapodSpec& spec, const std::string& comment,
                          bool json, std::ostream& out);

/// True when `path` names a JSON file (extension .json).
bool IsJsonPath(const std::string& path);

}  // namespace ocmb::io
