// libFuzzer target: the JSON mechanism loader (strict JSON, then located). Bad input must end in an
// ocmb::InputError; any other exception escaping, a crash, a hang or a
// sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ocmb/error.hpp"
#include "ocmb/io/load/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)ocmb::io::LoadMechanismText(text, "fuzz", true);
  } catch (const ocmb::InputError&) {
  }
  return 0;
}
