// libpredik: KinematicTree<double>, its Data and its algorithms at every order.
#include "predik/multibody/kinematic_tree.hpp"

namespace predik {
template class KinematicTree<double>;
template struct KinematicTreeData<double>;
namespace detail {
template void tree_fk<0, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
template void tree_fk<1, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
template void tree_fk<2, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
template void tree_fk<3, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
template void tree_fk<4, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
}  // namespace detail
template void frame_jacobians<0, double>(const KinematicTree<double>&, const KinematicTreeData<double>&, std::size_t,
                                         std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, 1>&);
template void frame_jacobians<1, double>(const KinematicTree<double>&, const KinematicTreeData<double>&, std::size_t,
                                         std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, 2>&);
template void frame_jacobians<2, double>(const KinematicTree<double>&, const KinematicTreeData<double>&, std::size_t,
                                         std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, 3>&);
template void frame_jacobians<3, double>(const KinematicTree<double>&, const KinematicTreeData<double>&, std::size_t,
                                         std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, 4>&);
template void frame_jacobians<4, double>(const KinematicTree<double>&, const KinematicTreeData<double>&, std::size_t,
                                         std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, 5>&);
}  // namespace predik
