#pragma once
/// An order-independent sum of non-negative figures, so that a scan's shards
/// merge into exactly the unsharded means (docs/scan.md, threads and shards): each value
/// is truncated to a multiple of 2^-128 and added as a 256-bit integer, which
/// is associative. Values from 2^100 up (and +inf, NaN) make the sum +inf.
#include <array>
#include <cstdint>
#include <string>

namespace ocmb {

class ExactSum {
 public:
  /// Adds x ≥ 0 (a negative x is a bug: OCMB_DEMAND).
  void Add(double x);
  void Add(const ExactSum& other);
  /// The sum rounded to a double (+inf when overflowed).
  double Value() const;
  /// Lower-case hex of the integer ("inf" when overflowed), for reports that merge.
  std::string ToHex() const;
  /// The inverse of ToHex; false when `text` is not one.
  static bool FromHex(const std::string& text, ExactSum* sum);
  bool operator==(const ExactSum& o) const { return limbs_ == o.limbs_ && overflow_ == o.overflow_; }

 private:
  std::array<std::uint64_t, 4> limbs_{};  ///< little-endian; bit b weighs 2^(b − 128)
  bool overflow_ = false;
};

}  // namespace ocmb
