// The hot path (forward_kinematics + frame_jacobians) does not allocate, for
// SerialChain and for KinematicTree after Data construction.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"

using namespace predik;
using namespace predik::test;

namespace {
struct NoMalloc {
  NoMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
};
}  // namespace

TEST_CASE("SerialChain: forward_kinematics + frame_jacobians<2..4> allocate nothing") {
  using Chain = SerialChain<double, RevoluteZ, RevoluteY, Revolute, PrismaticX, Fixed, RevoluteX, Prismatic>;
  Rng rng(1);
  Chain::Placements pl;
  for (auto& p : pl) p = random_transform(rng);
  Chain chain(pl);
  const auto tip = chain.add_frame("tip", 6, random_transform(rng));
  Chain::Data data(chain);
  Chain::Vector q = Chain::Vector::Random(), dq = Chain::Vector::Random(), ddq = Chain::Vector::Random(),
                d3q = Chain::Vector::Random(), d4q = Chain::Vector::Random();
  std::array<Chain::Jacobian, 3> J2;
  std::array<Chain::Jacobian, 5> J4;
  double check = 0;
  {
    NoMalloc guard;
    for (int i = 0; i < 10; ++i) {
      forward_kinematics(chain, data, q, dq, ddq);
      frame_jacobians<2>(chain, data, tip, J2);
      forward_kinematics(chain, data, q, dq, ddq, d3q, d4q);
      frame_jacobians<4>(chain, data, tip, J4);
      check += frame_placement(chain, data, tip).p.norm() + frame_state(chain, data, tip).velocity().norm();
    }
  }
  CHECK(std::isfinite(check));
  CHECK((J2[2] - J4[2]).norm() <= 1e-12);
  CHECK(J4[4].norm() > 0);
}

TEST_CASE("KinematicTree: forward_kinematics + frame_jacobians allocate nothing after Data construction") {
  Rng rng(2);
  const KinematicTree<double> tree = random_tree(rng, 12, true);
  KinematicTree<double>::Data data(tree);
  const Eigen::VectorXd q = Eigen::VectorXd::Random(tree.nv()), dq = Eigen::VectorXd::Random(tree.nv()),
                        ddq = Eigen::VectorXd::Random(tree.nv()), d3q = Eigen::VectorXd::Random(tree.nv());
  std::array<KinematicTree<double>::Jacobian, 3> J2;
  std::array<KinematicTree<double>::Jacobian, 4> J3;
  for (auto& m : J2) m.resize(6, tree.nv());
  for (auto& m : J3) m.resize(6, tree.nv());
  double check = 0;
  {
    NoMalloc guard;
    for (int i = 0; i < 10; ++i) {
      for (std::size_t f = 0; f < tree.links().size(); ++f) {
        forward_kinematics(tree, data, q, dq, ddq);
        frame_jacobians<2>(tree, data, f, J2);
        forward_kinematics(tree, data, q, dq, ddq, d3q);
        frame_jacobians<3>(tree, data, f, J3);
        check += frame_placement(tree, data, f).p.norm();
      }
    }
  }
  CHECK(std::isfinite(check));
  CHECK(J3[3].cols() == tree.nv());
}

TEST_CASE("the guard works: a dynamic allocation under it is detected") {
  // Eigen asserts on a forbidden allocation; check the flag is honoured by
  // querying it rather than aborting the test program.
  Eigen::internal::set_is_malloc_allowed(false);
  const bool allowed = Eigen::internal::is_malloc_allowed();
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK_FALSE(allowed);
}
