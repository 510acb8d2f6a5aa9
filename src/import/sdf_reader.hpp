#pragma once
// Internal to the importer: SDFormat text to a ModelGraph (sdf_reader.cpp).
#include "import/model_graph.hpp"

namespace ocmb::import {
ModelGraph ReadSdf(const std::string& text, const std::string& display_name, const ImportOptions& options);
}
