#pragma once
/// Importing closed chains from a simulator's model (
/// docs/import.md): SDFormat (.sdf, through libsdformat) and MJCF (.xml, through
/// MuJoCo), written as an ocmb mechanism file in the general-chains format.
/// Every error is an InputError naming the element, at the file's line where
/// the library gives one.
#include <string>
#include <vector>

namespace ocmb::import {

/// What a model file does not say.
struct ImportOptions {
  std::string model;    ///< which model of several (SDFormat worlds); empty: the only one
  std::string ground;   ///< a link or body fixed to the ground; empty: the world
  std::string payload;  ///< empty: where the chains from the ground meet
  std::vector<std::string> actuated;  ///< active joints, names or globs; empty: the file's actuators (MJCF) or every prismatic joint (SDFormat)
  std::vector<std::string> task;      ///< task.required to write (rx ry rz x y z); empty: none
};

enum class ModelFormat { kSdf, kMjcf };

/// The ocmb file (YAML text, with a comment naming its source and the choices
/// made) and what was decided for the user, for stderr.
struct Imported {
  std::string yaml;
  std::vector<std::string> notes;
};

/// True when `path` names a model file: it ends in .sdf or .xml.
bool IsModelPath(const std::string& path);

/// Imports `path` (.sdf: SDFormat, .xml: MJCF).
Imported ImportModelFile(const std::string& path, const ImportOptions& options = {});

/// The same from text; `display_name` is what messages call the file.
Imported ImportModelText(const std::string& text, const std::string& display_name, ModelFormat format,
                         const ImportOptions& options = {});

}  // namespace ocmb::import
