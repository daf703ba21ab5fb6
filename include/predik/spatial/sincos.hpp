#pragma once
/// \file
/// `predik::detail::sincos(x, s, c)`: sine and cosine of one angle together.
///
/// Joint angles are the one place where the kinematics calls libm, and a call
/// to glibc's `sincos` costs about as much as the rest of a joint's J, J', J''
/// (docs/benchmarks.md). For `double` this header computes both in line:
///
///  - range reduction x = k pi/2 + r, |r| <= pi/4, with pi/2 split in three
///    parts (Cody and Waite): P1 and P2 have 33 significant bits, so k P1 and
///    k P2 are exact for |k| < 2^20, and x - k P1 is exact by Sterbenz' lemma;
///    P3 is the rest of pi/2 rounded to double. The parts were computed with
///    `bc` from pi to 80 digits:
///      P1 = 0x1921fb544 / 2^32, P2 = 4484108710 / 2^66,
///      P3 = 2.0222662487959507324e-21;
///  - sin r and cos r by their Taylor series to r^17 and r^16 (the first
///    omitted terms are below 1e-19 for |r| <= pi/4), in Horner form in r^2;
///  - the quadrant k mod 4 swaps and negates the two.
///
/// The absolute error is below 4e-16 for |x| <= 1e5 (tests/kinematics/
/// test_fast_paths.cpp checks it against libm on a million seeded angles). Larger
/// or non-finite angles go to `std::sin` / `std::cos`, so a NaN stays a NaN.
/// (Unlike libm, sin(-0) gives +0: the sign of a zero is not kept.)
/// Any other scalar (float, ceres::Jet) uses `sin` and `cos` found by ADL.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <bit>

#include "predik/spatial/inline.hpp"

namespace predik::detail {

/// Range reduction and the two polynomials, for |x| <= 1e5: x = k pi/2 + r,
/// ps = sin r, pc = cos r, and k mod 4 in the low bits of `bits`.
PREDIK_ALWAYS_INLINE void sincos_parts(double x, double& ps, double& pc, std::uint64_t& bits) noexcept {
  constexpr double two_over_pi = 0.63661977236758134308;
  constexpr double P1 = 6746518852.0 / 4294967296.0;            // 0x1921fb544 / 2^32
  constexpr double P2 = 4484108710.0 / 73786976294838206464.0;  // / 2^66
  constexpr double P3 = 2.0222662487959507324e-21;
  // round to nearest integer without a libm call: adding 1.5 * 2^52 leaves
  // the integer part in the low bits of the mantissa (|x 2/pi| < 2^51)
  constexpr double shifter = 6755399441055744.0;
  const double t = x * two_over_pi + shifter;
  const double k = t - shifter;
  bits = std::bit_cast<std::uint64_t>(t);
  const double r = ((x - k * P1) - k * P2) - k * P3;
  const double z = r * r;
  // 1/(2n+1)! and 1/(2n)! with alternating signs
  constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0, s9 = 1.0 / 362880.0, s11 = -1.0 / 39916800.0,
                   s13 = 1.0 / 6227020800.0, s15 = -1.0 / 1307674368000.0, s17 = 1.0 / 355687428096000.0;
  constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0, c10 = -1.0 / 3628800.0,
                   c12 = 1.0 / 479001600.0, c14 = -1.0 / 87178291200.0, c16 = 1.0 / 20922789888000.0;
  ps = r + r * z * (s3 + z * (s5 + z * (s7 + z * (s9 + z * (s11 + z * (s13 + z * (s15 + z * s17)))))));
  pc = 1.0 + z * (c2 + z * (c4 + z * (c6 + z * (c8 + z * (c10 + z * (c12 + z * (c14 + z * c16)))))));
}

/// The branch-free form of sincos for |x| <= 1e5 (the caller checks the
/// range): the quadrant's swap and signs in integer operations on the bits,
/// which vectorize with SSE2 (a negation flips the sign bit, as unary minus
/// does, so the result has the same bits as sincos). Used by sincos_block.
PREDIK_ALWAYS_INLINE void sincos_core(double x, double& s, double& c) noexcept {
  double ps, pc;
  std::uint64_t bits;
  sincos_parts(x, ps, pc, bits);
  const std::uint64_t swap = std::uint64_t(0) - (bits & 1u);  // all ones in quadrants 1 and 3
  const std::uint64_t sb = std::bit_cast<std::uint64_t>(ps), cb = std::bit_cast<std::uint64_t>(pc);
  const std::uint64_t ss = (cb & swap) | (sb & ~swap);
  const std::uint64_t cc = (sb & swap) | (cb & ~swap);
  s = std::bit_cast<double>(ss ^ ((bits & 2u) << 62));
  c = std::bit_cast<double>(cc ^ (((bits + 1u) & 2u) << 62));
}

/// sin(x) and cos(x) for double; see the file comment for the method and its error.
PREDIK_ALWAYS_INLINE void sincos(double x, double& s, double& c) noexcept {
  if (!(std::abs(x) <= 1e5)) {  // large, infinite or NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double ps, pc;
  std::uint64_t bits;
  sincos_parts(x, ps, pc, bits);
  // x = k pi/2 + r: quadrant 1 -> (cos r, -sin r), 2 -> (-sin r, -cos r), 3 -> (-cos r, sin r)
  // (selects, which are cheaper than sincos_core's bit operations in scalar code)
  const unsigned quadrant = static_cast<unsigned>(bits) & 3u;
  const bool swap = (quadrant & 1u) != 0;
  const double ss = swap ? pc : ps;
  const double cc = swap ? ps : pc;
  s = (quadrant & 2u) ? -ss : ss;
  c = ((quadrant + 1u) & 2u) ? -cc : cc;
}

/// Lanes a block of angles is padded to (a multiple of every vector width).
constexpr std::size_t padded_lanes(std::size_t n) { return (n + 3) / 4 * 4; }

/// s[l], c[l] = sin, cos of x[l] for l < n: the arithmetic of sincos (same
/// bits) without its branch, so that the loop runs in vector lanes; the
/// lanes out of its range (|x| > 1e5, inf, NaN) are then redone by libm.
PREDIK_ALWAYS_INLINE void sincos_block(const double* PREDIK_RESTRICT x, double* PREDIK_RESTRICT s,
                                       double* PREDIK_RESTRICT c, std::size_t n) noexcept {
  for (std::size_t l = 0; l < n; ++l) sincos_core(x[l], s[l], c[l]);
  bool out_of_range = false;
  for (std::size_t l = 0; l < n; ++l) out_of_range |= !(std::abs(x[l]) <= 1e5);
  if (out_of_range)
    for (std::size_t l = 0; l < n; ++l)
      if (!(std::abs(x[l]) <= 1e5)) {
        s[l] = std::sin(x[l]);
        c[l] = std::cos(x[l]);
      }
}

/// Any other scalar: `sin` and `cos` by ADL (std for float, ceres for Jet).
template <class S>
PREDIK_ALWAYS_INLINE void sincos(const S& x, S& s, S& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

}  // namespace predik::detail
