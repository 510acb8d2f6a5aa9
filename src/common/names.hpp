#pragma once
// Name matching for messages ("did you mean …"), shared by the core and io;
// not part of the public API.
#include <string>
#include <vector>

namespace ocmb {

/// Valid names sorted by edit distance to `wanted` (nearest first).
std::vector<std::string> NearestNames(const std::string& wanted, std::vector<std::string> names);
/// "; did you mean 'x'? valid WHAT: a, b, c" (the question only when a name is close).
std::string Suggest(const std::string& wanted, const std::vector<std::string>& names, const std::string& what);
/// "a, b, c" of at most `limit` names (then ", …").
std::string JoinNames(const std::vector<std::string>& names, size_t limit = 12);

}  // namespace ocmb
