// libFuzzer target: the SDFormat importer (docs/import.md) and
// the loader of what it writes. Bad input must end in an ocmb::InputError
// (the library's own errors located); any other exception escaping, a crash,
// a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ocmb/error.hpp"
#include "ocmb/import/import.hpp"
#include "ocmb/io/load/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ocmb::import::Imported imported =
        ocmb::import::ImportModelText(text, "fuzz", ocmb::import::ModelFormat::kSdf);
    (void)ocmb::io::LoadMechanismText(imported.yaml, "fuzz (imported)", false);
  } catch (const ocmb::InputError&) {
  }
  return 0;
}
