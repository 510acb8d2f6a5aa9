#include "ocmb/numerics/exact_sum.hpp"

#include <cmath>
#include <limits>

#include "ocmb/error.hpp"

namespace ocmb {

namespace {
constexpr int kFraction = 128;  // bits below the binary point
}

void ExactSum::Add(double x) {
  OCMB_DEMAND(!(x < 0));
  if (!(x < 0x1p100)) {  // +inf, NaN or too large
    overflow_ = true;
    return;
  }
  if (x == 0) return;
  int e = 0;
  const double f = std::frexp(x, &e);  // x = f 2^e, f in [0.5, 1)
  std::uint64_t mantissa = static_cast<std::uint64_t>(std::ldexp(f, 53));  // exact: x = mantissa 2^(e−53)
  int shift = e - 53 + kFraction;  // bit position of the mantissa's lowest bit
  if (shift < 0) {
    if (shift <= -64) return;  // below 2^-128: dropped
    mantissa >>= -shift;
    shift = 0;
  }
  const int limb = shift / 64, bit = shift % 64;
  std::array<std::uint64_t, 5> add{};
  add[limb] = mantissa << bit;
  if (bit > 0) add[limb + 1] = mantissa >> (64 - bit);
  std::uint64_t carry = 0;
  for (int i = 0; i < 4; ++i) {
    const std::uint64_t a = limbs_[i], b = add[i];
    const std::uint64_t s = a + b;
    const std::uint64_t c1 = s < a ? 1 : 0;
    limbs_[i] = s + carry;
    carry = c1 + (limbs_[i] < s ? 1 : 0);
  }
  if (carry || add[4]) overflow_ = true;
}

void ExactSum::Add(const ExactSum& o) {
  overflow_ = overflow_ || o.overflow_;
  std::uint64_t carry = 0;
  for (int i = 0; i < 4; ++i) {
    const std::uint64_t s = limbs_[i] + o.limbs_[i];
    const std::uint64_t c1 = s < limbs_[i] ? 1 : 0;
    limbs_[i] = s + carry;
    carry = c1 + (limbs_[i] < s ? 1 : 0);
  }
  if (carry) overflow_ = true;
}

double ExactSum::Value() const {
  if (overflow_) return std::numeric_limits<double>::infinity();
  // Highest limb first: each step is exact until the bits run past 53, and the
  // result depends on the integer alone, never on the order of the additions.
  long double v = 0;
  for (int i = 3; i >= 0; --i) v = v * 0x1p64L + static_cast<long double>(limbs_[i]);
  return static_cast<double>(std::ldexp(v, -kFraction));
}

std::string ExactSum::ToHex() const {
  if (overflow_) return "inf";
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (int i = 3; i >= 0; --i)
    for (int shift = 60; shift >= 0; shift -= 4) {
      const char d = digits[(limbs_[i] >> shift) & 0xf];
      if (out.empty() && d == '0') continue;
      out += d;
    }
  return out.empty() ? "0" : out;
}

bool ExactSum::FromHex(const std::string& text, ExactSum* sum) {
  ExactSum s;
  if (text == "inf") {
    s.overflow_ = true;
    *sum = s;
    return true;
  }
  if (text.empty() || text.size() > 64) return false;
  for (char c : text) {
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else return false;
    for (int i = 3; i > 0; --i) s.limbs_[i] = (s.limbs_[i] << 4) | (s.limbs_[i - 1] >> 60);
    s.limbs_[0] = (s.limbs_[0] << 4) | static_cast<std::uint64_t>(d);
  }
  *sum = s;
  return true;
}

}  // namespace ocmb
