#pragma once
// Parsers of the plot and track options' syntax (the CLI's, not the library's).
#include <array>
#include <string>

#include "ocmb/control/track.hpp"

namespace ocmb::cli {

/// Two task coordinates from "rx,ry" (any two different of rx ry rz x y z).
/// Throws InputError naming the valid coordinates.
std::array<int, 2> ParseCoordinatePair(const std::string& text);

/// Parses "turns=3,amplitude=0.002,samples=200" (any subset, any order) over
/// `defaults`. Throws InputError for an unknown key or a bad number.
Spiral ParseSpiral(const std::string& text, Spiral defaults = {});

}  // namespace ocmb::cli
