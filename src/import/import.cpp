// `ocmb import` and the loader's model files (
// docs/import.md): the format from the file's extension, nothing fetched, then the
// library's reader and the chains.
#include "ocmb/import/import.hpp"

#include <cctype>
#include <cstdio>
#include <cstring>

#include "import/mjcf_reader.hpp"
#include "import/model_graph.hpp"
#include "import/sdf_reader.hpp"
#include "ocmb/io/load/file_text.hpp"

namespace ocmb::import {

namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Nothing is downloaded or read from elsewhere: <include> and SDFormat's <uri> are refused.
// The text with every XML comment blanked (newlines kept, so lines stay).
std::string WithoutComments(std::string text) {
  for (size_t open = text.find("<!--"); open != std::string::npos; open = text.find("<!--", open)) {
    const size_t close = text.find("-->", open + 4);
    const size_t end = close == std::string::npos ? text.size() : close + 3;
    for (size_t i = open; i < end; ++i)
      if (text[i] != '\n') text[i] = ' ';
    open = end;
  }
  return text;
}

void RefuseFetching(const std::string& raw, const std::string& file, ModelFormat format) {
  const std::string text = WithoutComments(raw);
  for (const char* tag : {"<include", "<uri"}) {
    if (format == ModelFormat::kMjcf && std::string(tag) == "<uri") continue;
    for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
      const char next = at + std::strlen(tag) < text.size() ? text[at + std::strlen(tag)] : ' ';
      if (!(std::isspace(static_cast<unsigned char>(next)) || next == '>' || next == '/')) continue;
      Fail(file, LineAt(text, at), std::string(tag + 1) == "include"
                                       ? "<include> would read another file or fetch a model; ocmb imports one self-contained file (paste the included model in)"
                                       : "<uri> would fetch a resource; ocmb imports kinematics only: drop the visual or collision mesh");
    }
  }
}

// The offset of the first byte that is not part of well-formed UTF-8 (RFC 3629:
// no overlong forms, no surrogates, nothing above U+10FFFF), or npos. Names
// and the model's title go into the written YAML, which must be UTF-8.
size_t FirstInvalidUtf8(const std::string& text) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = byte(i);
    size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // the second byte's range
    if (c < 0x80) length = 1;
    else if (c >= 0xC2 && c <= 0xDF) length = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (size_t k = 1; k < length; ++k) {
      const unsigned char b = byte(i + k);
      if (k == 1 ? (b < low || b > high) : (b < 0x80 || b > 0xBF)) return i;
    }
    i += length;
  }
  return std::string::npos;
}

}  // namespace

bool IsModelPath(const std::string& path) { return EndsWith(path, ".sdf") || EndsWith(path, ".xml"); }

Imported ImportModelText(const std::string& text, const std::string& display_name, ModelFormat format,
                         const ImportOptions& options) {
  constexpr size_t kMaxBytes = 64 << 20;
  if (text.size() > kMaxBytes)
    Fail(display_name, 0, "the file is " + std::to_string(text.size() >> 20) + " MiB; input files are limited to 64 MiB");
  if (text.find('\0') != std::string::npos) Fail(display_name, 0, "the file holds a NUL byte; a model file is XML text");
  if (const size_t at = FirstInvalidUtf8(text); at != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[at]));
    Fail(display_name, LineAt(text, at),
         std::string("byte ") + hex + " is not UTF-8; a model file is UTF-8 XML text (save it as UTF-8)");
  }
  RefuseFetching(text, display_name, format);
  const ModelGraph graph = format == ModelFormat::kSdf ? ReadSdf(text, display_name, options) : ReadMjcf(text, display_name, options);
  return WriteMechanism(graph, display_name, options);
}

Imported ImportModelFile(const std::string& path, const ImportOptions& options) {
  if (!IsModelPath(path)) Fail(io::DisplayName(path), 0, "a model file ends in .sdf (SDFormat) or .xml (MJCF)");
  return ImportModelText(io::ReadFileText(path), io::DisplayName(path), EndsWith(path, ".sdf") ? ModelFormat::kSdf : ModelFormat::kMjcf,
                         options);
}

}  // namespace ocmb::import
