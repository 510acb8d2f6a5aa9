#pragma once
// Text widths for the SVG writers, so that no label runs outside its picture:
// the advance widths of DejaVu Sans (the first font the pictures ask for; a
// common fallback for "sans-serif"), ASCII per glyph, other characters at the
// widest common one. tests/checks/svg_check.py measures the same from the font file.
#include <array>
#include <string>
#include <string_view>

namespace ocmb::io {

/// The width in px of UTF-8 `text` at `font_size` px.
inline double TextWidth(std::string_view text, double font_size, bool bold = false) {
  // Advance widths of ' ' … '~' in 1/1000 em (DejaVu Sans and DejaVu Sans Bold).
  static constexpr std::array<short, 95> kNormal = {
      318, 401, 460, 838, 636, 950, 780, 275, 390, 390, 500, 838, 318, 361, 318, 337, 636, 636, 636, 636,
      636, 636, 636, 636, 636, 636, 337, 337, 838, 838, 838, 531, 1000, 684, 686, 698, 770, 632, 575, 775,
      752, 295, 295, 656, 557, 863, 748, 787, 603, 787, 695, 635, 611, 732, 684, 989, 685, 611, 685, 390,
      337, 390, 838, 500, 500, 613, 635, 550, 635, 615, 352, 635, 634, 278, 278, 579, 278, 974, 634, 612,
      635, 635, 411, 521, 392, 634, 592, 818, 592, 592, 525, 636, 337, 636, 838};
  static constexpr std::array<short, 95> kBold = {
      348, 456, 521, 838, 696, 1002, 872, 306, 457, 457, 523, 838, 380, 415, 380, 365, 696, 696, 696, 696,
      696, 696, 696, 696, 696, 696, 400, 400, 838, 838, 838, 580, 1000, 774, 762, 734, 830, 683, 683, 821,
      837, 372, 372, 775, 637, 995, 837, 850, 733, 850, 770, 720, 682, 812, 774, 1103, 771, 724, 725, 457,
      365, 457, 838, 500, 500, 675, 716, 593, 716, 678, 435, 716, 712, 343, 343, 665, 343, 1042, 712, 687,
      716, 716, 493, 595, 478, 712, 652, 924, 645, 652, 582, 712, 365, 712, 838};
  const auto& widths = bold ? kBold : kNormal;
  double em = 0;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      em += c >= 32 && c < 127 ? widths[c - 32] / 1000.0 : 0.0;
      ++i;
      continue;
    }
    const size_t length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    const bool combining = length == 2 && (c == 0xCC || (c == 0xCD && i + 1 < text.size() &&
                                                         static_cast<unsigned char>(text[i + 1]) < 0xB0));
    if (!combining) em += 1.0;  // U+0300–U+036F (J̄, θ̇) add no width; others at most 1 em
    i += length;
  }
  return em * font_size;
}

/// `text`, shortened with "…" at a character boundary until it is at most `max_width` px wide.
inline std::string FitText(const std::string& text, double font_size, bool bold, double max_width) {
  if (TextWidth(text, font_size, bold) <= max_width) return text;
  std::string s = text;
  while (!s.empty()) {
    size_t cut = s.size() - 1;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    s.erase(cut);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    if (TextWidth(s + "…", font_size, bold) <= max_width) return s + "…";
  }
  return "";
}

}  // namespace ocmb::io
