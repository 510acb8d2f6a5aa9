// The `reliability:` key (docs/reliability.md): the mission time and the
// failure rates per hour by role, with overrides by joint or chain name.
#include <cmath>
#include <string>
#include <vector>

#include "common/names.hpp"
#include "io/load/load_schema.hpp"
#include "ocmb/model/fault.hpp"

namespace ocmb::io::loader {

namespace {

// A role's modes and what to say when a mode is not one of them.
struct Role {
  const char* name;                     // "a passive joint"
  std::vector<FaultKind> modes;
  const char* why;                      // the fix
};
const Role kPassive{"a passive joint", {FaultKind::kStuck}, "a passive joint applies no force, so it can only be 'stuck'"};
const Role kActuator{"an actuator", {FaultKind::kStuck, FaultKind::kTorque}, "an actuator can be 'stuck' or lose 'torque'"};
const Role kChain{"a chain", {FaultKind::kLost}, "a chain (strut, finger) can only be 'lost'"};

double ReadRate(const Node& n) {
  const double rate = n.Number();  // finite, or a located error
  if (!(rate >= 0)) throw n.Error(n.path() + " is " + n.String() + "; a failure rate per hour must be ≥ 0 (0: never)");
  return rate;
}

// {stuck: λ, torque: λ, lost: λ}; a mode outside every role in `roles` is an
// error "WHAT 'MODE' mode[: why]".
ModeRates ReadModes(const Node& n, const std::vector<const Role*>& roles, const std::string& what) {
  if (!n.IsMap()) throw n.Error(n.path() + " must be a mapping of mode: rate per hour, e.g. {stuck: 1.0e-7}");
  ModeRates rates;
  for (const auto& [key, value] : n.Entries()) {
    const std::string mode = key.String();
    FaultKind kind;
    if (!StringToFaultKind(mode, &kind))
      throw key.Error("unknown failure mode '" + mode + "' in " + n.path() +
                      Suggest(mode, {"stuck", "torque", "lost"}, "modes"));
    bool allowed = false;
    for (const Role* r : roles)
      for (FaultKind k : r->modes) allowed = allowed || k == kind;
    if (!allowed)
      throw key.Error(what + " '" + mode + "' mode" + (roles.size() == 1 ? std::string(": ") + roles.front()->why : ""));
    if (rates.Of(kind)) throw key.Error("failure mode '" + mode + "' is given twice in " + n.path());
    rates.Of(kind) = ReadRate(value);
  }
  return rates;
}

}  // namespace

void ReadReliability(const Node& root, LoadedMechanism& out) {
  if (!root.Has("reliability")) return;
  const Mechanism& m = out.mechanism;
  const Node n = root.Child("reliability");
  n.ExpectMap({"mission_time", "rates", "per"});
  FailureRates r;
  const Node time = n.Get("mission_time", "give the mission time in hours, e.g. mission_time: 87600 (10 years)");
  r.mission_time = time.Number();
  if (!(r.mission_time > 0))
    throw time.Error("reliability.mission_time is " + time.String() + "; a mission time in hours must be > 0");
  if (n.Has("rates")) {
    const Node rates = n.Child("rates");
    rates.ExpectMap({"passive", "actuator", "chain"});
    if (rates.Has("passive")) r.passive = ReadModes(rates.Child("passive"), {&kPassive}, "reliability.rates.passive: a passive joint has no");
    if (rates.Has("actuator")) r.actuator = ReadModes(rates.Child("actuator"), {&kActuator}, "reliability.rates.actuator: an actuator has no");
    if (rates.Has("chain")) r.chain = ReadModes(rates.Child("chain"), {&kChain}, "reliability.rates.chain: a chain has no");
  }
  if (n.Has("per")) {
    const Node per = n.Child("per");
    if (!per.IsMap()) throw per.Error("reliability.per must be a mapping of NAME: {mode: rate}, NAME a joint or chain (globs as in --only)");
    std::vector<std::string> names;  // every component, for the message
    for (const Chain& c : m.chains) {
      names.push_back(c.name);
      for (const Joint& j : c.joints) names.push_back(c.name + "-" + j.name);
    }
    for (const auto& [key, value] : per.Entries()) {
      const std::string pattern = key.String();
      // The roles of the components the pattern names, and the first of them.
      std::vector<const Role*> roles;
      std::string first;
      for (const Chain& c : m.chains) {
        if (GlobMatch(pattern, c.name)) {
          roles.push_back(&kChain);
          if (first.empty()) first = "'" + c.name + "'";
        }
        for (const Joint& j : c.joints)
          if (GlobMatch(pattern, c.name + "-" + j.name)) {
            roles.push_back(j.IsActive() ? &kActuator : &kPassive);
            if (first.empty()) first = "'" + c.name + "-" + j.name + "'";
          }
      }
      if (roles.empty())
        throw key.Error("reliability.per: '" + pattern + "' names no joint or chain" + Suggest(pattern, names, "names"));
      const std::string what = "reliability.per." + pattern + ": " +
                               (roles.size() == 1 ? first + " is " + roles.front()->name + " and has no"
                                                   : "none of the components it names has a");
      r.per.push_back(RateOverride{pattern, ReadModes(value, roles, what)});
    }
  }
  out.reliability = r;
}

}  // namespace ocmb::io::loader
