#include "ocmb/error.hpp"

namespace ocmb {
namespace {
std::string Format(const std::string& message, const std::string& file, int line, int column) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (line > 0 && column > 0) where += ":" + std::to_string(column);
  return (where.empty() ? std::string() : where + ": ") + "error: " + message;
}
}  // namespace

InputError::InputError(const std::string& message, std::string file, int line, int column)
    : std::runtime_error(Format(message, file, line, column)),
      message_(message), file_(std::move(file)), line_(line), column_(column) {}

std::string InputError::Formatted() const { return Format(message_, file_, line_, column_); }

void DemandFailed(const char* condition, const char* file, int line) {
  throw InternalError(std::string("internal error: OCMB_DEMAND(") + condition + ") failed at " +
                      file + ":" + std::to_string(line));
}

}  // namespace ocmb
