#pragma once
/// \file
/// The joint recursion and the Jacobian columns for `double` in 4-lane
/// vector registers (AVX2): every 3-vector (a column of R, p and its
/// derivatives, omega and its derivatives, an axis) is one register with an
/// unused fourth lane, so an addition or a scaling is one instruction and a
/// cross product is three shuffles, two products and a subtraction. The
/// state of the parent link stays in registers from one joint to the next.
///
/// Enabled when the translation unit is compiled for AVX2 (GCC or Clang;
/// `-march=x86-64-v3`, `-march=native` on such a machine, or `-mavx2`) and
/// PREDIK_NO_SIMD is not defined. Otherwise, and for any other
/// Scalar, the portable code runs (kinematics_step.hpp).
/// As with Eigen's own vectorization, all translation units of a program
/// that share a model type must be compiled with the same choice.
///
/// The arithmetic is the same recursion term by term (Leibniz sums in the
/// same order), with the products of 3x3 matrices in another order (and
/// fused multiply-adds where the compiler contracts), so the results differ
/// from the portable path by rounding only; the tests run both paths
/// (tests/kinematics/meson.build builds the kinematics tests once more with
/// AVX2 when the build machine has it).

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "predik/multibody/joints.hpp"
#include "predik/spatial/constants.hpp"
#include "predik/spatial/inline.hpp"

#if (defined(__GNUC__) || defined(__clang__)) && defined(__AVX2__) && !defined(PREDIK_NO_SIMD)
#define PREDIK_SIMD_AVX2 1
#else
#define PREDIK_SIMD_AVX2 0
#endif

namespace predik::detail {

/// Whether the vector path is compiled in (see the file comment).
inline constexpr bool kSimdKinematics = PREDIK_SIMD_AVX2 != 0;

/// A 3-vector in a 32-byte slot (fourth lane unused), the storage of the
/// vector path in Data: plain doubles, so that Data's layout does not depend
/// on the compiler flags.
struct alignas(32) Slot4 {
  double v[4] = {0, 0, 0, 0};
};

/// Compile-time axis of a joint model: k for RevoluteAxis<k> / PrismaticAxis<k>, -1 otherwise.
template <class J>
struct joint_axis_index : std::integral_constant<int, -1> {};
template <int A>
struct joint_axis_index<RevoluteAxis<A>> : std::integral_constant<int, A> {};
template <int A>
struct joint_axis_index<PrismaticAxis<A>> : std::integral_constant<int, A> {};

#if PREDIK_SIMD_AVX2
}  // namespace predik::detail
#include <immintrin.h>
namespace predik::detail {
namespace simd {

typedef double v4 __attribute__((vector_size(32)));
typedef long long v4i __attribute__((vector_size(32)));

PREDIK_ALWAYS_INLINE v4 broadcast(double x) { return v4{x, x, x, x}; }
PREDIK_ALWAYS_INLINE v4 load3(const double* p) { return v4{p[0], p[1], p[2], 0.0}; }
PREDIK_ALWAYS_INLINE v4 load(const Slot4& s) {
  v4 v;
  std::memcpy(&v, s.v, sizeof v);
  return v;
}
PREDIK_ALWAYS_INLINE void store(Slot4& s, v4 v) { std::memcpy(s.v, &v, sizeof v); }
/// o[0..2] = v[0..2]: a 16-byte store of the low half and an 8-byte store.
PREDIK_ALWAYS_INLINE void store3(double* o, v4 v) {
  _mm_storeu_pd(o, _mm256_castpd256_pd128(v));
  _mm_store_sd(o + 2, _mm256_extractf128_pd(v, 1));
}
/// o[0..3] = v: one store that also writes o[3] (with v[3], which is 0),
/// for a destination whose next element is written afterwards anyway.
PREDIK_ALWAYS_INLINE void store4(double* o, v4 v) { std::memcpy(o, &v, sizeof v); }
#if defined(__clang__)
PREDIK_ALWAYS_INLINE v4 yzx(v4 a) { return __builtin_shufflevector(a, a, 1, 2, 0, 3); }
#else
PREDIK_ALWAYS_INLINE v4 yzx(v4 a) { return __builtin_shuffle(a, v4i{1, 2, 0, 3}); }
#endif
/// a x b = (a * b.yzx - a.yzx * b).yzx (the fourth lane stays 0 for finite input)
PREDIK_ALWAYS_INLINE v4 cross(v4 a, v4 b) { return yzx(a * yzx(b) - yzx(a) * b); }

/// sum_{i=0..m} binom(m, i) a[i] x b[m-i]
template <std::size_t NA, std::size_t NB>
PREDIK_ALWAYS_INLINE v4 leibniz_cross(const v4 (&a)[NA], const v4 (&b)[NB], int m) {
  v4 acc = cross(a[0], b[m]);
  for (int i = 1; i <= m; ++i) {
    const int c = binomial(m, i);
    acc += c == 1 ? cross(a[i], b[m - i]) : double(c) * cross(a[i], b[m - i]);
  }
  return acc;
}

/// Motion of a frame in registers: rotation columns, origin p and its
/// derivatives dp[k] = p^{(k+1)}, angular velocity derivatives w[k] = omega^{(k)}.
template <int K>
struct Motion {
  v4 c0, c1, c2, p;
  v4 w[K + 1], dp[K + 1];  // orders 0..K-1 used
  static Motion identity() {
    Motion m;
    m.c0 = v4{1, 0, 0, 0};
    m.c1 = v4{0, 1, 0, 0};
    m.c2 = v4{0, 0, 1, 0};
    m.p = broadcast(0);
    for (int k = 0; k <= K; ++k) m.w[k] = m.dp[k] = broadcast(0);
    return m;
  }
};

/// Writes a Motion into a FrameState (orders 0..K): R, p, dp[0..K-1],
/// w[0..K-1] are contiguous in FrameState<double> (checked below), and are
/// written in that order with 4-wide stores, each spilling its 0 into the
/// first element of the next, which is written after it; only the very last
/// one can reach past the object and is a 3-wide store.
template <int K, class FrameStateT>
PREDIK_ALWAYS_INLINE void write_state(const Motion<K>& m, FrameStateT& f) {
  static_assert(sizeof(FrameStateT) == (12 + 6 * kMaxDerivativeOrder) * sizeof(double),
                "FrameState<double> is expected to hold R, p, dp[], w[] contiguously");
  double* R = f.pose.R.data();
  store4(R, m.c0);
  store4(R + 3, m.c1);
  store4(R + 6, m.c2);
  store4(f.pose.p.data(), m.p);
  for (int k = 0; k < K; ++k) store4(f.dp[static_cast<std::size_t>(k)].data(), m.dp[k]);
  for (int k = 0; k < K; ++k) {
    if (k + 1 < kMaxDerivativeOrder)
      store4(f.w[static_cast<std::size_t>(k)].data(), m.w[k]);
    else
      store3(f.w[static_cast<std::size_t>(k)].data(), m.w[k]);
  }
}

/// Columns of parent_R * placement_R: the general product (three products
/// and fused additions per column), or a copy for the identity.
PREDIK_ALWAYS_INLINE void compose(v4 c0, v4 c1, v4 c2, const double* R, bool identity, v4& m0, v4& m1, v4& m2) {
  if (identity) {
    m0 = c0;
    m1 = c1;
    m2 = c2;
    return;
  }
  m0 = c0 * R[0] + c1 * R[1] + c2 * R[2];
  m1 = c0 * R[3] + c1 * R[4] + c2 * R[5];
  m2 = c0 * R[6] + c1 * R[7] + c2 * R[8];
}

/// Kind of joint motion for the vector step.
enum class StepKind { revolute, prismatic, fixed };

/// One joint: the child's Motion from the parent's. m0..m2 are the columns
/// of parent_R placement_R; the joint's own rotation (revolute) is given by
/// the columns of Rot(a, q) in `rot` (column-major, 9 doubles) or, for an
/// axis e_A known at compile time (A >= 0), by (c, s) with `sign` (+-1).
/// `axis` is the joint axis in the joint frame (used when A < 0). `q[k]` =
/// q^{(k)}. Fills z[0..K] (world axis derivatives) and the child Motion.
template <int K, StepKind Kind, int A>
PREDIK_ALWAYS_INLINE void joint_step(const Motion<K>& parent, v4 m0, v4 m1, v4 m2, v4 r0, const double* q, double c,
                                     double s, double sign, const double* axis, Motion<K>& child, v4 (&z)[K + 1]) {
  v4 r[K + 1];
  r[0] = r0;
  for (int m = 0; m < K; ++m) r[m + 1] = leibniz_cross(parent.w, r, m);
  if constexpr (Kind == StepKind::revolute) {
    if constexpr (A >= 0) {
      v4 col[3] = {m0, m1, m2};
      constexpr int i = (A + 1) % 3, j = (A + 2) % 3;
      const double ss = sign * s;
      v4 out[3];
      out[A] = col[A];
      out[i] = c * col[i] + ss * col[j];
      out[j] = c * col[j] - ss * col[i];
      child.c0 = out[0];
      child.c1 = out[1];
      child.c2 = out[2];
      z[0] = sign * col[A];
    } else {
      // Rot(a, q) = c I + s [a] + (1 - c) a a^T
      const double t = 1.0 - c;
      const double a0 = axis[0], a1 = axis[1], a2 = axis[2];
      const double xy = t * a0 * a1, xz = t * a0 * a2, yz = t * a1 * a2;
      const double sx = s * a0, sy = s * a1, sz = s * a2;
      child.c0 = m0 * (c + t * a0 * a0) + m1 * (xy + sz) + m2 * (xz - sy);
      child.c1 = m0 * (xy - sz) + m1 * (c + t * a1 * a1) + m2 * (yz + sx);
      child.c2 = m0 * (xz + sy) + m1 * (yz - sx) + m2 * (c + t * a2 * a2);
      z[0] = m0 * a0 + m1 * a1 + m2 * a2;
    }
  } else {
    child.c0 = m0;
    child.c1 = m1;
    child.c2 = m2;
    if constexpr (Kind == StepKind::prismatic) {
      if constexpr (A >= 0) {
        const v4 col[3] = {m0, m1, m2};
        z[0] = sign * col[A];
      } else {
        z[0] = m0 * axis[0] + m1 * axis[1] + m2 * axis[2];
      }
    }
  }
  if constexpr (Kind != StepKind::fixed)
    for (int m = 0; m < K; ++m) z[m + 1] = leibniz_cross(parent.w, z, m);
  if constexpr (Kind == StepKind::revolute) {
    child.p = parent.p + r[0];
    for (int k = 1; k <= K; ++k) child.dp[k - 1] = parent.dp[k - 1] + r[k];
    for (int k = 0; k < K; ++k) {
      v4 acc = parent.w[k] + z[0] * q[k + 1];
      for (int i = 1; i <= k; ++i) acc += (double(binomial(k, i)) * q[k + 1 - i]) * z[i];
      child.w[k] = acc;
    }
  } else if constexpr (Kind == StepKind::prismatic) {
    child.p = parent.p + r[0] + z[0] * q[0];
    for (int k = 1; k <= K; ++k) {
      v4 acc = parent.dp[k - 1] + r[k];
      for (int i = 0; i <= k; ++i) acc += (double(binomial(k, i)) * q[k - i]) * z[i];
      child.dp[k - 1] = acc;
    }
    for (int k = 0; k < K; ++k) child.w[k] = parent.w[k];
  } else {
    child.p = parent.p + r[0];
    for (int k = 1; k <= K; ++k) child.dp[k - 1] = parent.dp[k - 1] + r[k];
    for (int k = 0; k < K; ++k) child.w[k] = parent.w[k];
  }
}

/// Column `col` of J^{(k)}, k = 0..Order (revolute: [z^{(k)}; sum binom z^{(i)} x d^{(k-i)}],
/// prismatic: [0; z^{(k)}]), from the slots of the joint's axis derivatives
/// and of its origin's position derivatives, and the frame's pf[k]. With
/// Accumulate, adds factor * column instead. Columns must be written in
/// increasing order: a column's last 4-wide store spills a 0 into the next
/// column's first entry, except when `last` (the matrix's last column).
template <int Order, bool Accumulate, bool Revolute, class Jac, std::size_t N>
PREDIK_ALWAYS_INLINE void jacobian_column(const Slot4* zs, const Slot4* ps, const v4 (&pf)[Order + 1], double factor,
                                          std::array<Jac, N>& out, Eigen::Index col, bool last) {
  v4 z[Order + 1], d[Order + 1];
  for (int k = 0; k <= Order; ++k) z[k] = load(zs[k]);
  for (std::size_t k = 0; k <= static_cast<std::size_t>(Order); ++k) {
    double* o = out[k].data() + 6 * col;
    v4 ang, lin;
    if constexpr (Revolute) {
      d[k] = pf[k] - load(ps[k]);
      ang = z[k];
      lin = leibniz_cross(z, d, static_cast<int>(k));
    } else {
      ang = broadcast(0);
      lin = z[k];
    }
    if constexpr (Accumulate) {
      store3(o, load3(o) + factor * ang);
      store3(o + 3, load3(o + 3) + factor * lin);
    } else {
      store4(o, ang);
      if (last)
        store3(o + 3, lin);
      else
        store4(o + 3, lin);
    }
  }
}

}  // namespace simd
#endif

}  // namespace predik::detail
