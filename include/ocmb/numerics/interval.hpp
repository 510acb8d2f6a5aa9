#pragma once
/// Interval arithmetic with outward rounding, for the certified workspace
/// (docs/certification.md): every operation rounds its lower end down
/// and its upper end up by at least one ulp, so that an Interval
/// computed from enclosing intervals encloses the exact real result.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ocmb/units.hpp"

namespace ocmb {

struct Interval {
  double lo = 0, hi = 0;
  Interval() = default;
  Interval(double value) : lo(value), hi(value) {}  // NOLINT: a point is an interval
  Interval(double lower, double upper) : lo(lower), hi(upper) {}
  double mid() const { return 0.5 * lo + 0.5 * hi; }
  bool Contains(double x) const { return lo <= x && x <= hi; }
};

namespace interval_detail {
// At least one ulp down (up): ulp(x) ≤ 2⁻⁵²|x| for a normal x, and 2⁻¹⁰⁷⁴ covers
// the subnormals; the subtraction's own rounding (to nearest, ≤ ½ ulp) cannot
// undo a whole ulp. Cheaper than std::nextafter, and as sound (a NaN from an
// infinite end fails every comparison, so it proves nothing).
inline double Down(double x) { return x - (std::fabs(x) * 0x1p-52 + 0x1p-1074); }
inline double Up(double x) { return x + (std::fabs(x) * 0x1p-52 + 0x1p-1074); }
}  // namespace interval_detail

inline Interval operator+(const Interval& a, const Interval& b) {
  return {interval_detail::Down(a.lo + b.lo), interval_detail::Up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  return {interval_detail::Down(a.lo - b.hi), interval_detail::Up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {interval_detail::Down(*std::min_element(p, p + 4)), interval_detail::Up(*std::max_element(p, p + 4))};
}
/// x² (tighter than x·x when x straddles 0).
inline Interval Square(const Interval& a) {
  const double l = std::fabs(a.lo), h = std::fabs(a.hi);
  const double least = a.lo <= 0 && a.hi >= 0 ? 0.0 : std::min(l, h);
  const double most = std::max(l, h);
  return {std::max(0.0, interval_detail::Down(least * least)), interval_detail::Up(most * most)};
}
/// √x of the non-negative part (IEEE sqrt is correctly rounded: one ulp out suffices).
inline Interval Sqrt(const Interval& a) {
  return {std::max(0.0, interval_detail::Down(std::sqrt(std::max(0.0, a.lo)))),
          interval_detail::Up(std::sqrt(std::max(0.0, a.hi)))};
}
/// a / b; the whole line when b contains 0.
inline Interval operator/(const Interval& a, const Interval& b) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (b.lo <= 0 && b.hi >= 0) return {-inf, inf};
  const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {interval_detail::Down(*std::min_element(q, q + 4)), interval_detail::Up(*std::max_element(q, q + 4))};
}

namespace interval_detail {
// sin over [a, b]: the ends' values, ±1 where a crest or trough may lie inside
// (decided on a slightly wider range, which can only widen the result), and an
// absolute margin of 4 ulp of 1 for the library's sin (glibc: < 1 ulp).
inline Interval SinOf(double a, double b) {
  constexpr double pi = kPi, margin = 4 * std::numeric_limits<double>::epsilon();
  if (!(b - a < pi)) return {-1, 1};
  const double sa = std::sin(a), sb = std::sin(b);
  double lo = std::min(sa, sb) - margin, hi = std::max(sa, sb) + margin;
  const double slack = 1e-12 * (1 + std::fabs(a) + std::fabs(b));
  // Crests at π/2 + 2kπ, troughs at −π/2 + 2kπ: is there one in [a − slack, b + slack]?
  const auto has = [&](double phase) {
    const double k = std::ceil((a - slack - phase) / (2 * pi));
    return phase + 2 * pi * k <= b + slack;
  };
  if (has(pi / 2)) hi = 1;
  if (has(-pi / 2)) lo = -1;
  return {std::max(-1.0, lo), std::min(1.0, hi)};
}
}  // namespace interval_detail

inline Interval Sin(const Interval& a) { return interval_detail::SinOf(a.lo, a.hi); }
/// cos x = sin(x + π/2), the shift rounded outward.
inline Interval Cos(const Interval& a) {
  constexpr double half_pi = 1.57079632679489661923;
  // half_pi is within 1e-16 of π/2: widen the shifted ends by that and their rounding.
  return interval_detail::SinOf(interval_detail::Down(interval_detail::Down(a.lo + half_pi) - 1e-15),
                                interval_detail::Up(interval_detail::Up(a.hi + half_pi) + 1e-15));
}
/// The largest distance from `x` to a point of `a`, rounded up.
inline double Reach(const Interval& a, double x) {
  return interval_detail::Up(std::max(interval_detail::Up(a.hi - x), interval_detail::Up(x - a.lo)));
}

}  // namespace ocmb
