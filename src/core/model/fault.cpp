#include "ocmb/model/fault.hpp"

#include "common/names.hpp"

#include <algorithm>

#include "ocmb/error.hpp"

namespace ocmb {

std::string ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kStuck: return "stuck";
    case FaultKind::kTorque: return "torque";
    case FaultKind::kLost: return "lost";
  }
  return "?";
}

bool StringToFaultKind(const std::string& text, FaultKind* kind) {
  for (FaultKind k : {FaultKind::kStuck, FaultKind::kTorque, FaultKind::kLost}) {
    if (text == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

std::string FaultName(const Mechanism& mechanism, const Fault& fault) {
  const Chain& chain = mechanism.chains.at(fault.chain);
  if (fault.kind == FaultKind::kLost) return chain.name + ":lost";
  const Joint& joint = chain.joints.at(fault.joint);
  std::string name = chain.name + "-" + (fault.axis < 0 ? joint.name : joint.AxisName(fault.axis));
  if (fault.kind == FaultKind::kTorque) name += ":torque";
  return name;
}

namespace {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> ChainNames(const Mechanism& m) {
  std::vector<std::string> names;
  for (const Chain& c : m.chains) names.push_back(c.name);
  return names;
}

std::vector<std::string> JointNames(const Chain& chain) {
  std::vector<std::string> names;
  for (const Joint& j : chain.joints) names.push_back(chain.name + "-" + j.name);
  return names;
}

}  // namespace

std::vector<std::string> NearestNames(const std::string& wanted, std::vector<std::string> names) {
  // One distance per name: a comparator computing them sorts in O(n log n) of them.
  std::vector<std::pair<size_t, size_t>> order;  // (distance, position): ties keep the given order
  for (size_t i = 0; i < names.size(); ++i) order.emplace_back(EditDistance(wanted, names[i]), i);
  std::sort(order.begin(), order.end());
  std::vector<std::string> sorted;
  for (const auto& [distance, i] : order) sorted.push_back(std::move(names[i]));
  return sorted;
}

std::string Suggest(const std::string& wanted, const std::vector<std::string>& names,
                    const std::string& what) {
  std::string out = "; ";
  if (!names.empty()) {
    const std::string best = NearestNames(wanted, names)[0];
    if (EditDistance(wanted, best) <= std::max<size_t>(2, wanted.size() / 2))
      out += "did you mean '" + best + "'? ";
  }
  return out + "valid " + what + ": " + JoinNames(names);
}

std::string JoinNames(const std::vector<std::string>& names, size_t limit) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < limit; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > limit) out += ", …";
  return out;
}

Fault ParseFault(const Mechanism& mechanism, const std::string& text) {
  const std::string quoted = "fault '" + text + "'";
  std::string body = text, kind_text;
  if (const size_t colon = text.find(':'); colon != std::string::npos) {
    body = text.substr(0, colon);
    kind_text = text.substr(colon + 1);
  }
  Fault fault;
  if (!kind_text.empty() && !StringToFaultKind(kind_text, &fault.kind))
    throw InputError(quoted + ": unknown kind ':" + kind_text + "'; valid kinds: :stuck, :torque, :lost");
  if (text.find(':') != std::string::npos && kind_text.empty())
    throw InputError(quoted + ": nothing after ':'; valid kinds: :stuck, :torque, :lost");

  const size_t dash = body.find('-');
  const std::string chain_name = body.substr(0, dash);
  fault.chain = mechanism.ChainIndex(chain_name);
  if (fault.chain < 0)
    throw InputError(quoted + ": no chain '" + chain_name + "'; valid chains: " +
                     JoinNames(NearestNames(chain_name, ChainNames(mechanism))));
  const Chain& chain = mechanism.chains[fault.chain];

  if (fault.kind == FaultKind::kLost) {
    if (dash != std::string::npos)
      throw InputError(quoted + ": ':lost' names a whole chain; write '" + chain_name + ":lost'");
    return fault;
  }
  if (dash == std::string::npos)
    throw InputError(quoted + ": name a joint as CHAIN-JOINT (e.g. '" +
                     (chain.joints.empty() ? chain_name + "-JOINT" : JointNames(chain)[0]) +
                     "') or a whole chain as '" + chain_name + ":lost'");

  std::string joint_name = body.substr(dash + 1), axis_text;
  if (const size_t dot = joint_name.find('.'); dot != std::string::npos) {
    axis_text = joint_name.substr(dot + 1);
    joint_name = joint_name.substr(0, dot);
  }
  for (size_t j = 0; j < chain.joints.size(); ++j)
    if (chain.joints[j].name == joint_name) fault.joint = static_cast<int>(j);
  if (fault.joint < 0)
    throw InputError(quoted + ": chain '" + chain_name + "' has no joint '" + joint_name +
                     "'; valid joints: " + JoinNames(NearestNames(body, JointNames(chain))));
  const Joint& joint = chain.joints[fault.joint];

  if (!axis_text.empty() || body.back() == '.') {
    const int count = static_cast<int>(joint.axes.size());
    const bool digits = !axis_text.empty() && axis_text.size() <= 2 &&
                        std::all_of(axis_text.begin(), axis_text.end(), ::isdigit);
    const int axis = digits ? std::stoi(axis_text) : 0;
    if (count == 1)
      throw InputError(quoted + ": joint '" + joint_name + "' has one axis; write '" +
                       chain_name + "-" + joint_name + "' without '." + axis_text + "'");
    if (axis < 1 || axis > count)
      throw InputError(quoted + ": joint '" + joint_name + "' (" + ToString(joint.type) + ") has axes 1.." +
                       std::to_string(count) + "; '." + axis_text + "' is not one of them");
    fault.axis = axis - 1;
  }
  if (fault.kind == FaultKind::kTorque && !joint.IsActive())
    throw InputError(quoted + ": ':torque' needs an active joint and '" + chain_name + "-" +
                     joint_name + "' is passive; a passive joint can only be ':stuck'");
  return fault;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) items.push_back(item);
    start = comma + 1;
  }
  return items;
}

FaultSet ParseFaultList(const Mechanism& mechanism, const std::string& text) {
  FaultSet faults;
  for (const std::string& item : SplitList(text)) faults.push_back(ParseFault(mechanism, item));
  return faults;
}

std::string Contradiction(const Mechanism& mechanism, const FaultSet& faults) {
  for (const Fault& a : faults) {
    for (const Fault& b : faults) {
      if (a.chain != b.chain) continue;
      if (a.kind == FaultKind::kLost && b.kind != FaultKind::kLost)
        return "'" + FaultName(mechanism, a) + "' and '" + FaultName(mechanism, b) +
               "' contradict each other: a lost chain has no joints left to fail";
      if (a.kind == FaultKind::kTorque && b.kind == FaultKind::kStuck && a.joint == b.joint)
        return "'" + FaultName(mechanism, a) + "' and '" + FaultName(mechanism, b) +
               "' contradict each other: a stuck joint cannot also move passively";
    }
  }
  return "";
}

FaultedState ApplyFaults(const Mechanism& mechanism, const FaultSet& faults) {
  FaultedState state;
  ApplyFaults(mechanism, faults, state);
  return state;
}

void ApplyFaults(const Mechanism& mechanism, const FaultSet& faults, FaultedState& state) {
  if (const std::string why = Contradiction(mechanism, faults); !why.empty()) throw InputError(why);
  const size_t k = mechanism.chains.size();
  state.chain_lost.assign(k, false);
  state.stuck.resize(k);
  state.active.resize(k);
  for (size_t c = 0; c < k; ++c) {
    state.stuck[c].clear();
    state.active[c].clear();
    for (const Joint& j : mechanism.chains[c].joints) {
      for (const Axis& a : j.axes) {
        state.stuck[c].push_back(false);
        state.active[c].push_back(a.active);
      }
    }
  }
  for (const Fault& f : faults) ApplyFault(mechanism, f, state);
}

void ApplyFault(const Mechanism& mechanism, const Fault& f, FaultedState& state) {
  if (f.kind == FaultKind::kLost) {
    state.chain_lost[f.chain] = true;
    return;
  }
  const Chain& chain = mechanism.chains[f.chain];
  int first = 0;
  for (int j = 0; j < f.joint; ++j) first += static_cast<int>(chain.joints[j].axes.size());
  const int count = static_cast<int>(chain.joints[f.joint].axes.size());
  for (int a = 0; a < count; ++a) {
    if (f.axis >= 0 && a != f.axis) continue;
    if (f.kind == FaultKind::kStuck) state.stuck[f.chain][first + a] = true;
    if (f.kind == FaultKind::kTorque) state.active[f.chain][first + a] = false;
  }
}

bool GlobMatch(const std::string& pattern, const std::string& text) {
  size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace ocmb
