#pragma once
// Internal to the importer: MJCF text to a ModelGraph (mjcf_reader.cpp).
#include "import/model_graph.hpp"

namespace ocmb::import {
ModelGraph ReadMjcf(const std::string& text, const std::string& display_name, const ImportOptions& options);
}
