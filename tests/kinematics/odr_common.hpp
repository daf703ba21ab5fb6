#pragma once
// Each ODR translation unit runs the same computation through the umbrella
// headers; linking both proves the headers define nothing non-inline.
#include <Eigen/Core>

namespace odr {
Eigen::Matrix<double, 6, 1> tu_a_jdot_column();
Eigen::Matrix<double, 6, 1> tu_b_jdot_column();
}  // namespace odr
