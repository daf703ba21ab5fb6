#pragma once
/// \file
/// Cubic B-spline parameterization (the corrected Eq. 12-21, docs/corrections.md).
///
///   q(t) = sum_{i=1..NB} b_pos((t - t_0)/h - i + 2) c_i,
///   qdot(t) = (1/h) sum b_vel(.) c_i,  qddot(t) = (1/h^2) sum b_acc(.) c_i,
///   qdddot(t) = (1/h^3) sum b_jerk(.) c_i (left limit at the knots),
///
/// with b_vel = d b_pos / d tau (sign fixed). At t = t_0 the bases 1..3 take
/// (1/6, 2/3, 1/6), (-1/2, 0, 1/2) and (1, -2, 1), so (q_0, qdot_0, qddot_0) fix
/// c_1..c_3 exactly:
///   c_1 = q_0 - h qdot_0 + h^2/3 qddot_0,  c_2 = q_0 - h^2/6 qddot_0,
///   c_3 = q_0 + h qdot_0 + h^2/3 qddot_0,
/// and alpha = [c_4; ...; c_NB] (NB - 3 free blocks). The N predicted instants
/// are t_0 + j dt, j = 1..N, and must lie in [t_0, t_0 + (NB - 3) h], where the
/// NB bases form a partition of unity.

#include <array>
#include <stdexcept>
#include <string>

#include "predik/trajectory/linear_map.hpp"

namespace predik {

/// Cubic B-spline basis of Eq. 12 (Order 0), its first (Eq. 17, sign corrected),
/// second (Eq. 18) and third derivatives with respect to tau. The third
/// derivative is piecewise constant (1, -3, 3, -1 on the four unit intervals of
/// the support) and jumps at the integers: there it takes the left limit, the
/// value on (k - 1, k], with tau within 1e-9 of an integer taken as that integer.
template <int Order, class Scalar>
Scalar cubic_bspline_basis(const Scalar& tau) {
  static_assert(Order >= 0 && Order <= 3, "cubic_bspline_basis: Order 0, 1, 2 or 3");
  using std::abs;
  if constexpr (Order == 3) {
    using std::ceil;
    using std::round;
    const Scalar r = round(tau);
    const Scalar k = abs(tau - r) < Scalar(1e-9) ? r : ceil(tau);  // tau in (k - 1, k]
    if (k == Scalar(-1)) return Scalar(1);
    if (k == Scalar(0)) return Scalar(-3);
    if (k == Scalar(1)) return Scalar(3);
    if (k == Scalar(2)) return Scalar(-1);
    return Scalar(0);
  }
  const Scalar a = abs(tau);
  const Scalar s = tau < Scalar(0) ? Scalar(-1) : Scalar(1);
  const Scalar two_m = Scalar(2) - a;
  const Scalar one_m = Scalar(1) - a;
  if (a >= Scalar(2)) return Scalar(0);
  const bool inner = a <= Scalar(1);
  if constexpr (Order == 0) {
    return inner ? (two_m * two_m * two_m - Scalar(4) * one_m * one_m * one_m) / Scalar(6)
                 : two_m * two_m * two_m / Scalar(6);
  } else if constexpr (Order == 1) {
    return inner ? -s * (two_m * two_m - Scalar(4) * one_m * one_m) / Scalar(2) : -s * two_m * two_m / Scalar(2);
  } else {
    return inner ? two_m - Scalar(4) * one_m : two_m;
  }
}

template <int NB, int N, class Scalar_ = double>
struct CubicBSpline : LinearMap<Scalar_, N, NB - 3> {
  static_assert(NB >= 4, "CubicBSpline: at least 4 bases (3 are fixed by the boundary conditions)");
  static_assert(N >= 1, "CubicBSpline: at least one predicted instant");
  using Scalar = Scalar_;
  static constexpr int num_bases = NB;

  Scalar h;  ///< knot spacing (s)

  /// dt: control period (s); h: knot spacing (s). Throws std::invalid_argument when
  /// N dt > (NB - 3) h, i.e. when a predicted instant falls outside the spline.
  CubicBSpline(Scalar dt_, Scalar h_) : h(h_) {
    using std::to_string;
    if (!(dt_ > Scalar(0)) || !(h_ > Scalar(0))) throw std::invalid_argument("CubicBSpline: dt and h must be positive");
    const Scalar span = Scalar(NB - 3) * h_;
    if (Scalar(N) * dt_ > span * (Scalar(1) + Scalar(1e-12)))
      throw std::invalid_argument("CubicBSpline<" + std::to_string(NB) + ", " + std::to_string(N) +
                                  ">: horizon N dt = " + std::to_string(double(N) * double(dt_)) +
                                  " s exceeds the spline span (NB - 3) h = " + std::to_string(double(span)) + " s");
    this->dt = dt_;
    const auto bc = boundary_coefficients(h_);
    for (int j = 0; j < N; ++j) {
      const Scalar t = Scalar(j + 1) * dt_;
      this->times[j] = InstantTimes<Scalar>{t, t, t};
      fill_row(this->position, j, t, 0, Scalar(1), bc);
      fill_row(this->velocity, j, t, 1, Scalar(1) / h_, bc);
      fill_row(this->acceleration, j, t, 2, Scalar(1) / (h_ * h_), bc);
      fill_row(this->jerk, j, t, 3, Scalar(1) / (h_ * h_ * h_), bc);
    }
  }

  /// Rows i = 0..2: c_{i+1} = bc(i,0) q_0 + bc(i,1) qdot_0 + bc(i,2) qddot_0.
  static Eigen::Matrix<Scalar, 3, 3> boundary_coefficients(const Scalar& h) {
    Eigen::Matrix<Scalar, 3, 3> bc;
    const Scalar h2 = h * h;
    bc << Scalar(1), -h, h2 / Scalar(3), Scalar(1), Scalar(0), -h2 / Scalar(6), Scalar(1), h, h2 / Scalar(3);
    return bc;
  }

  /// All NB coefficient vectors (nv x NB, column i = c_{i+1}) from the state and alpha (nv x (NB - 3)).
  template <class Alpha, class V0, class V1, class V2>
  Eigen::Matrix<Scalar, Eigen::Dynamic, NB> coefficients(const Eigen::MatrixBase<Alpha>& alpha,
                                                         const Eigen::MatrixBase<V0>& q0,
                                                         const Eigen::MatrixBase<V1>& dq0,
                                                         const Eigen::MatrixBase<V2>& ddq0) const {
    const auto bc = boundary_coefficients(h);
    Eigen::Matrix<Scalar, Eigen::Dynamic, NB> c(q0.size(), NB);
    for (int i = 0; i < 3; ++i) c.col(i) = bc(i, 0) * q0 + bc(i, 1) * dq0 + bc(i, 2) * ddq0;
    c.rightCols(NB - 3) = alpha;
    return c;
  }

  /// d^Order q / dt^Order at time t (relative to t_0) from the NB coefficient vectors.
  template <int Order, class Coeffs>
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> evaluate_at(const Scalar& t, const Eigen::MatrixBase<Coeffs>& c) const {
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> out = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(c.rows());
    Scalar scale(1);
    for (int k = 0; k < Order; ++k) scale /= h;
    for (int i = 1; i <= NB; ++i)
      out += scale * cubic_bspline_basis<Order>(t / h - Scalar(i) + Scalar(2)) * c.col(i - 1);
    return out;
  }

 private:
  void fill_row(DerivativeMap<Scalar, N, NB - 3>& m, int j, const Scalar& t, int order, const Scalar& scale,
                const Eigen::Matrix<Scalar, 3, 3>& bc) const {
    for (int i = 1; i <= NB; ++i) {
      const Scalar tau = t / h - Scalar(i) + Scalar(2);
      const Scalar b = scale * (order == 0   ? cubic_bspline_basis<0>(tau)
                                : order == 1 ? cubic_bspline_basis<1>(tau)
                                : order == 2 ? cubic_bspline_basis<2>(tau)
                                             : cubic_bspline_basis<3>(tau));
      if (i <= 3)
        m.E.row(j) += b * bc.row(i - 1);
      else
        m.C(j, i - 4) = b;
    }
  }
};

}  // namespace predik
