#pragma once
/// \file
/// Settings of PredictiveIK: an aggregate, so that a program names only what it
/// changes,
///
///     PredictiveIK ik(chain, NewmarkBeta{0.005, 0.5, 11.0 / 12.0}, tasks(...),
///                     {.velocity_weight = 1e-3, .acceleration_weight = 1e-4});
///
/// Weights and limits are `JointValues`: nothing (the default: zero weight, the
/// model's limit), one scalar for every joint, or one value per joint.

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "predik/ik/future_jacobian.hpp"

namespace predik {

/// A per-joint quantity given as nothing, a scalar broadcast to every joint, or a vector.
template <class Scalar, int NV = Eigen::Dynamic>
class JointValues {
 public:
  using Vector = Eigen::Matrix<Scalar, NV, 1>;

  JointValues() = default;
  JointValues(Scalar value) : scalar_(value), kind_(Kind::scalar) {}  // NOLINT: a scalar broadcasts
  template <class Derived>
  JointValues(const Eigen::MatrixBase<Derived>& values)  // NOLINT: one per joint; an empty vector means empty
      : kind_(values.size() == 0 ? Kind::none : Kind::vector) {
    if (values.size() == 0) return;
    if (NV != Eigen::Dynamic && values.size() > NV)
      given_size_ = values.size();  // too many for the storage: reported by resolve(), which knows the name
    else
      vector_ = values;
  }

  bool empty() const { return kind_ == Kind::none; }

  /// The n values: the vector (it must have n entries), the scalar on every joint, or `fallback` when empty.
  /// Throws std::invalid_argument naming `name` on a size mismatch.
  template <class Fallback>
  void resolve(Vector& out, Eigen::Index n, const Eigen::MatrixBase<Fallback>& fallback, const char* name) const {
    switch (kind_) {
      case Kind::none:
        if (fallback.size() != n) throw size_error(name, fallback.size(), n);
        out = fallback;
        break;
      case Kind::scalar:
        out.setConstant(n, scalar_);
        break;
      case Kind::vector:
        if (given_size_ >= 0) throw size_error(name, given_size_, n);
        if (vector_.size() != n) throw size_error(name, vector_.size(), n);
        out = vector_;
        break;
    }
  }

 private:
  enum class Kind { none, scalar, vector };
  static std::invalid_argument size_error(const char* name, Eigen::Index got, Eigen::Index n) {
    return std::invalid_argument(std::string("PredictiveIK: setting ") + name + " has " + std::to_string(got) +
                                 " entries, the model has " + std::to_string(n) + " coordinates");
  }
  Scalar scalar_{0};
  /// At most NV entries, stored in place for a fixed NV (no heap), so that a wrong size is reported by name.
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, NV, 1> vector_;
  Eigen::Index given_size_ = -1;
  Kind kind_ = Kind::none;
};

/// What PredictiveIK minimizes and respects besides its tasks (docs/ik.md, "Settings").
template <class Scalar, int NV = Eigen::Dynamic>
struct IkSettings {
  using Values = JointValues<Scalar, NV>;
  JacobianPrediction jacobian_prediction = JacobianPrediction::second_order;
  /// substitute s = J_hat qdot - b into the cost (task sets: eliminate_slack(tasks(...)))
  bool eliminate_slack = false;
  bool warm_start = true;  ///< warm-start each solve from the previous working set
  /// Diagonal weights of the cost; empty means zero. posture: q_ref of the posture term (empty: zero).
  Values posture_weight{}, posture{}, velocity_weight{}, acceleration_weight{}, jerk_weight{};
  /// Limits at every predicted instant; empty means the model's (no jerk limit: the models have none).
  /// +-infinity disables a side.
  Values position_lower{}, position_upper{}, velocity_limit{}, acceleration_limit{}, jerk_limit{};
  /// Slack on the limits of quantities the variables cannot change (explicit q_1).
  Scalar fixed_limit_tolerance = Scalar(1e-9);
};

}  // namespace predik
