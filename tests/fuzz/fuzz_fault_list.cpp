// libFuzzer target: the fault grammar (`strut4-top:stuck`, `strut4:lost`, …)
// on the paper's UW hexapod. Bad input must end in an ocmb::InputError; any
// other exception escaping, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ocmb/error.hpp"
#include "ocmb/io/load/load.hpp"
#include "ocmb/model/fault.hpp"

namespace {
const ocmb::Mechanism& Hexapod() {
  static const ocmb::io::LoadedMechanism loaded =
      ocmb::io::LoadMechanismFile(std::string(OCMB_SOURCE_DIR) + "/mechanisms/uw_hexapod.yaml");
  return loaded.mechanism;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const ocmb::Mechanism& mechanism = Hexapod();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)ocmb::ParseFaultList(mechanism, text);
  } catch (const ocmb::InputError&) {
  }
  return 0;
}
