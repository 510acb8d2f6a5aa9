// The fault set a user names (include/ocmb/io/load/load.hpp: AssembleFaultSet).
#include <algorithm>

#include "ocmb/error.hpp"
#include "ocmb/io/load/load.hpp"

namespace ocmb::io {

FaultSet AssembleFaultSet(const LoadedMechanism& loaded, const std::vector<std::string>& scenarios,
                          const std::vector<std::string>& faults, const std::string& where,
                          const std::string& scenario_option, const std::string& fault_option) {
  FaultSet out;
  auto add = [&](const Fault& f) {
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  };
  auto prefix = [](const std::string& option, const std::string& value) {
    return option.empty() ? std::string() : option + " " + value + ": ";
  };
  for (const std::string& s : scenarios) {
    try {
      for (const Fault& f : FindScenario(loaded, s)) add(f);
    } catch (const InputError& e) {
      throw InputError(prefix(scenario_option, s) + e.message(), where);
    }
  }
  for (const std::string& item : faults) {
    // An empty list is a typo or an unset shell variable, not a request for the nominal case.
    if (item.find_first_not_of(" \t,") == std::string::npos)
      throw InputError(prefix(fault_option.empty() ? "faults" : fault_option, "'" + item + "'") +
                           "names no fault; to analyse the mechanism without faults, leave it out",
                       where);
    try {
      for (const Fault& f : ParseFaultList(loaded.mechanism, item)) add(f);
    } catch (const InputError& e) {
      throw InputError(prefix(fault_option, item) + e.message(), where);
    }
  }
  if (const std::string why = Contradiction(loaded.mechanism, out); !why.empty())
    throw InputError("the faults " + why, where);
  return out;
}

}  // namespace ocmb::io
