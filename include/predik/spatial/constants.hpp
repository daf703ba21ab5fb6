#pragma once
/// \file
/// Scalar constants as functions (so ceres::Jet needs no special case).

#include <cmath>
#include <limits>
#include <type_traits>

namespace predik {

template <class Scalar>
struct constants {
  static Scalar epsilon() { return Scalar(std::numeric_limits<double>::epsilon()); }
  static Scalar pi() { return Scalar(3.14159265358979323846); }
  static Scalar infinity() { return Scalar(std::numeric_limits<double>::infinity()); }
};

namespace detail {

/// The double value of a scalar (the `.a` part of a ceres::Jet, recursively).
template <class S>
double scalar_value(const S& x) {
  if constexpr (std::is_arithmetic_v<S>) {
    return static_cast<double>(x);
  } else {
    return scalar_value(x.a);
  }
}

/// binom(n, k) for the small orders used in the Leibniz rule.
constexpr int binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  int r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

constexpr int factorial(int n) { return n <= 1 ? 1 : n * factorial(n - 1); }

}  // namespace detail
}  // namespace predik
