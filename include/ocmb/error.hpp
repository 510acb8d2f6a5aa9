#pragma once
/// Two tiers of failure: a broken invariant is a bug (OCMB_DEMAND, on in
/// release builds, exit code 3); bad user input throws InputError (exit code 2).
#include <stdexcept>
#include <string>

namespace ocmb {

/// Bad user input. Carries where it was found (file, 1-based line and column;
/// 0 when unknown) so that main can print `file:line:column: error: what`.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message, std::string file = "", int line = 0,
                      int column = 0);
  const std::string& message() const { return message_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// `file:line:column: error: message` (parts that are unknown are left out).
  std::string Formatted() const;

 private:
  std::string message_, file_;
  int line_, column_;
};

/// A broken internal invariant: a bug in ocmb, never the user's fault.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void DemandFailed(const char* condition, const char* file, int line);

/// Throws InputError at `where` when `options.IsValid` finds an option out of
/// range: a library caller's bad argument is bad input, not a bug.
template <class Options>
void RequireValid(const Options& options, const std::string& where = "") {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(error, where);
}

}  // namespace ocmb

// The file's name without its folder where the compiler gives it (GCC 12,
// Clang 9): the same text wherever the tree is checked out, so a file compiled
// in a unity batch is still a compiler-cache hit in another clone.
#ifdef __FILE_NAME__
#define OCMB_SOURCE_FILE __FILE_NAME__
#else
#define OCMB_SOURCE_FILE __FILE__
#endif
#define OCMB_DEMAND(condition) \
  ((condition) ? (void)0 : ::ocmb::DemandFailed(#condition, OCMB_SOURCE_FILE, __LINE__))
