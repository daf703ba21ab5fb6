// ODR test, translation unit b: includes every kinematics umbrella header.
#include "predik/cmtm/cmtm.hpp"
#include "predik/multibody/multibody.hpp"
#include "predik/spatial/spatial.hpp"

#include "odr_common.hpp"

namespace odr {
Eigen::Matrix<double, 6, 1> tu_b_jdot_column() {
  using Chain = predik::SerialChain<double, predik::RevoluteZ, predik::RevoluteY, predik::Revolute>;
  Chain::Placements pl;
  pl[1] = predik::Transform<double>::Translation({0.3, 0, 0});
  pl[2] = predik::Transform<double>::Translation({0, 0.2, 0.1});
  Chain chain(pl);
  const auto tip = chain.add_frame("tip", 2, predik::Transform<double>::Translation({0.1, 0, 0}));
  Chain::Data data(chain);
  forward_kinematics(chain, data, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, -1, 0.5));
  std::array<Chain::Jacobian, 2> J;
  frame_jacobians<1>(chain, data, tip, J);
  (void)predik::log_so3(frame_placement(chain, data, tip).R);
  (void)predik::Cmtm<double, 2>().dense();
  return J[1].col(0);
}
}  // namespace odr
