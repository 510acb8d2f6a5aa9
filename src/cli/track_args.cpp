// Command-line syntax of plot and track: "--coords rx,ry" and
// "--spiral turns=3,amplitude=0.002,samples=200" (docs/plot.md and docs/track.md).
#include "cli/track_args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/names.hpp"
#include "ocmb/error.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::cli {

std::array<int, 2> ParseCoordinatePair(const std::string& text) {
  const std::vector<std::string> valid(kTaskCoordinateNames.begin(), kTaskCoordinateNames.end());
  const std::vector<std::string> items = SplitList(text);
  if (items.size() != 2)
    throw InputError("'" + text + "' must name exactly two task coordinates, e.g. rx,ry (valid: " +
                     JoinNames(valid) + ")");
  std::array<int, 2> pair{};
  for (int i = 0; i < 2; ++i) {
    pair[i] = TaskCoordinateIndex(items[i]);
    if (pair[i] < 0)
      throw InputError("'" + items[i] + "' is not a task coordinate" + Suggest(items[i], valid, "coordinates"));
  }
  if (pair[0] == pair[1]) throw InputError("'" + text + "' names " + items[0] + " twice; give two different coordinates");
  return pair;
}

Spiral ParseSpiral(const std::string& text, Spiral spiral) {
  const std::vector<std::string> keys = {"turns", "amplitude", "samples"};
  for (const std::string& item : SplitList(text)) {
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, std::min(eq, item.size()));
    if (eq == std::string::npos || std::find(keys.begin(), keys.end(), key) == keys.end())
      throw InputError("spiral item '" + item + "' must be KEY=VALUE with KEY one of turns, amplitude, samples" +
                       (eq == std::string::npos ? std::string() : Suggest(key, keys, "keys")));
    const std::string value = item.substr(eq + 1);
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(x))
      throw InputError("spiral " + key + "=" + value + " is not a finite number");
    if (key == "turns") spiral.turns = x;
    else if (key == "amplitude") spiral.amplitude = x;
    else {
      if (x != std::floor(x) || x < 0 || x > 1e9)
        throw InputError("spiral samples=" + value + " must be a whole number of steps, e.g. samples=200");
      spiral.samples = static_cast<int>(x);
    }
  }
  return spiral;
}

}  // namespace ocmb::cli
