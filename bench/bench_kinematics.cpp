// Kinematics benchmarks: J, J + J', J + J' + J'' (forward kinematics included)
// for
//   - a compile-time 7-DoF chain with the Panda's dimensions (SerialChain),
//   - the Panda and the UR5 loaded from URDF (KinematicTree), computing every
//     link ("tree/") or only the root path of the frame ("tree_active/",
//     Data::set_active_frames),
//   - random serial chains of 10, 25, 50, 100 DoF, both compile-time
//     (SerialChain<double, Revolute x N>) and run-time (KinematicTree),
// side by side with KDL (ChainJntToJacSolver, ChainJntToJacDotSolver) on the
// same chains and with a literal dense-CMTM route (18 x 18 products, Eq. 30,
// 32-35 with the corrected Eq. 31 of docs/corrections.md), written here.
//
// Every route is checked against predik at a random state before timing; a
// disagreement above 1e-9 aborts the run.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"

namespace {

using Tree = predik::KinematicTree<double>;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat18 = Eigen::Matrix<double, 18, 18>;

const std::string robots_dir = std::string(PREDIK_SOURCE_DIR) + "/data/robots/";

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "bench_kinematics: %s\n", what.c_str());
  std::exit(1);
}

void check_close(const Mat& a, const Mat& b, const std::string& what) {
  const double err = (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
  if (!(err <= 1e-9)) die(what + ": disagrees with predik (relative error " + std::to_string(err) + ")");
}

Vec random_vec(std::mt19937& rng, Eigen::Index n) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Vec v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// ---- a serial path of a tree: joints root -> frame ----------------------------

struct PathJoint {
  predik::JointType type;
  Eigen::Vector3d axis;
  predik::Transform<double> placement;
  int coordinate;
};

std::vector<PathJoint> path_to(const Tree& t, std::size_t frame) {
  std::vector<PathJoint> path;
  for (int l = static_cast<int>(frame); t.links()[static_cast<std::size_t>(l)].parent_joint >= 0;) {
    const auto& j = t.joints()[static_cast<std::size_t>(t.links()[static_cast<std::size_t>(l)].parent_joint)];
    if (j.mimic) die("mimic joint on a benchmarked path");
    path.insert(path.begin(), PathJoint{j.type, j.axis, j.placement, j.coordinate});
    l = static_cast<int>(j.parent_link);
  }
  return path;
}

// ---- KDL ---------------------------------------------------------------------

KDL::Chain kdl_chain(const std::vector<PathJoint>& path) {
  KDL::Chain chain;
  for (const auto& j : path) {
    const Eigen::Matrix3d& R = j.placement.R;
    const Eigen::Vector3d& p = j.placement.p;
    const KDL::Frame tip(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                         KDL::Vector(p[0], p[1], p[2]));
    const Eigen::Vector3d a = R * j.axis;
    KDL::Joint joint(KDL::Joint::None);
    if (j.type == predik::JointType::revolute)
      joint = KDL::Joint("", KDL::Vector(p[0], p[1], p[2]), KDL::Vector(a[0], a[1], a[2]), KDL::Joint::RotAxis);
    else if (j.type == predik::JointType::prismatic)
      joint = KDL::Joint("", KDL::Vector(p[0], p[1], p[2]), KDL::Vector(a[0], a[1], a[2]), KDL::Joint::TransAxis);
    chain.addSegment(KDL::Segment(joint, tip));
  }
  return chain;
}

/// KDL (vx vy vz wx wy wz) -> predik (wx wy wz vx vy vz), columns in chain order.
Mat from_kdl(const KDL::Jacobian& j) {
  Mat m(6, j.columns());
  for (unsigned c = 0; c < j.columns(); ++c)
    for (int r = 0; r < 6; ++r) m((r + 3) % 6, c) = j(static_cast<unsigned>(r), c);
  return m;
}

// ---- the literal dense CMTM route (Eq. 30, 32-35; docs/corrections.md) --------

Eigen::Matrix3d skew3(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0, -x[2], x[1], x[2], 0, -x[0], -x[1], x[0], 0;
  return s;
}

/// A of Eq. 26 for (R, p).
Mat6 spatial(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Mat6 A = Mat6::Zero();
  A.topLeftCorner<3, 3>() = R;
  A.bottomLeftCorner<3, 3>() = skew3(p) * R;
  A.bottomRightCorner<3, 3>() = R;
  return A;
}

/// [v x6] for v = (omega, nu).
Mat6 cross6(const Eigen::Matrix<double, 6, 1>& v) {
  Mat6 X = Mat6::Zero();
  X.topLeftCorner<3, 3>() = skew3(v.head<3>());
  X.bottomLeftCorner<3, 3>() = skew3(v.tail<3>());
  X.bottomRightCorner<3, 3>() = skew3(v.head<3>());
  return X;
}

/// T(A) = [[A, 0, 0], [Adot, A, 0], [Addot/2, Adot, A]].
Mat18 toeplitz(const Mat6& A, const Mat6& Ad, const Mat6& Add) {
  Mat18 X = Mat18::Zero();
  for (int i = 0; i < 3; ++i) X.block<6, 6>(6 * i, 6 * i) = A;
  X.block<6, 6>(6, 0) = Ad;
  X.block<6, 6>(12, 6) = Ad;
  X.block<6, 6>(12, 0) = 0.5 * Add;
  return X;
}

/// CMTM of Eq. 30 from A and the local body velocity v and its derivative vd.
Mat18 cmtm(const Mat6& A, const Eigen::Matrix<double, 6, 1>& v, const Eigen::Matrix<double, 6, 1>& vd) {
  const Mat6 V = cross6(v);
  return toeplitz(A, A * V, A * (cross6(vd) + V * V));
}

struct DenseCmtm {
  std::vector<PathJoint> path;
  std::vector<Mat18, Eigen::aligned_allocator<Mat18>> X;  // world CMTM of each joint frame
  explicit DenseCmtm(std::vector<PathJoint> p) : path(std::move(p)), X(path.size()) {}

  /// J, J', J'' (6 x nv each) at the end of the path, by the literal products
  /// X_j = X_{j-1} T(A_rel,j) and T(J_j) = X_{n+}^{-1} X_j G_j.
  void compute(const Vec& q, const Vec& dq, const Vec& ddq, std::array<Mat, 3>& out) {
    Mat18 parent = Mat18::Identity();
    for (std::size_t i = 0; i < path.size(); ++i) {
      const auto& j = path[i];
      Eigen::Matrix<double, 6, 1> K = Eigen::Matrix<double, 6, 1>::Zero();
      Mat6 A_motion = Mat6::Identity();
      double qi = 0, dqi = 0, ddqi = 0;
      if (j.coordinate >= 0) {
        qi = q[j.coordinate];
        dqi = dq[j.coordinate];
        ddqi = ddq[j.coordinate];
      }
      if (j.type == predik::JointType::revolute) {
        K.head<3>() = j.axis;
        A_motion = spatial(Eigen::AngleAxisd(qi, j.axis).toRotationMatrix(), Eigen::Vector3d::Zero());
      } else if (j.type == predik::JointType::prismatic) {
        K.tail<3>() = j.axis;
        A_motion = spatial(Eigen::Matrix3d::Identity(), qi * j.axis);
      }
      const Mat6 A_rel = spatial(j.placement.R, j.placement.p) * A_motion;
      X[i].noalias() = parent * cmtm(A_rel, K * dqi, K * ddqi);
      parent = X[i];
    }
    // frame n+ : origin of the last frame, world orientation (docs/corrections.md, Eq. 32)
    const Mat18& Xn = X.back();
    const Eigen::Matrix3d R = Xn.block<3, 3>(0, 0), Rd = Xn.block<3, 3>(6, 0), Rdd = 2 * Xn.block<3, 3>(12, 0);
    const Eigen::Matrix3d P = Xn.block<3, 3>(3, 0) * R.transpose();                                   // [p x]
    const Eigen::Matrix3d Pd = (Xn.block<3, 3>(9, 0) - P * Rd) * R.transpose();                       // [pdot x]
    const Eigen::Matrix3d Pdd = (2 * Xn.block<3, 3>(15, 0) - 2 * Pd * Rd - P * Rdd) * R.transpose();  // [pddot x]
    Mat6 Ai = Mat6::Identity(), Aid = Mat6::Zero(), Aidd = Mat6::Zero();  // A_{n+}^{-1} and its derivatives
    Ai.bottomLeftCorner<3, 3>() = -P;
    Aid.bottomLeftCorner<3, 3>() = -Pd;
    Aidd.bottomLeftCorner<3, 3>() = -Pdd;
    const Mat18 Xn_inv = toeplitz(Ai, Aid, Aidd);
    for (auto& m : out) m.setZero(6, q.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      const auto& j = path[i];
      if (j.coordinate < 0) continue;
      Eigen::Matrix<double, 18, 3> G = Eigen::Matrix<double, 18, 3>::Zero();
      for (int b = 0; b < 3; ++b) {
        if (j.type == predik::JointType::revolute)
          G.block<3, 1>(6 * b, b) = j.axis;
        else
          G.block<3, 1>(6 * b + 3, b) = j.axis;
      }
      const Mat18 rel = Xn_inv * X[i];
      const Eigen::Matrix<double, 18, 3> Jt = rel * G;  // T(J_j), the corrected Eq. 31 (docs/corrections.md)
      out[0].col(j.coordinate) = Jt.block<6, 1>(0, 0);
      out[1].col(j.coordinate) = Jt.block<6, 1>(6, 0);
      out[2].col(j.coordinate) = 2 * Jt.block<6, 1>(12, 0);
    }
  }
};

// ---- models ------------------------------------------------------------------

struct Robot {
  std::string name;
  Tree tree;
  std::size_t frame;
};

Robot urdf_robot(const std::string& name, const std::string& file, const std::string& frame) {
  Tree t = predik::load_urdf_file(robots_dir + file);
  const std::size_t f = t.frame_index(frame);
  return Robot{name, std::move(t), f};
}

/// Random serial chain of n revolute joints with random unit axes and placements.
Robot random_chain(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Tree t;
  t.add_link("base");
  for (int i = 0; i < n; ++i) {
    t.add_link("link" + std::to_string(i + 1));
    predik::TreeJoint<double> j;
    j.name = "joint" + std::to_string(i + 1);
    j.type = predik::JointType::revolute;
    j.parent_link = static_cast<std::size_t>(i);
    j.child_link = static_cast<std::size_t>(i + 1);
    j.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    j.placement.R = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    j.placement.p = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.2;
    t.add_joint(j);
  }
  t.finalize();
  return Robot{"random" + std::to_string(n), std::move(t), static_cast<std::size_t>(n)};
}

// Compile-time chains: SerialChain<double, J, J, ...> with the path of a tree.
template <class T, std::size_t>
using Repeat = T;

template <class J, std::size_t... I>
auto make_serial(const std::vector<PathJoint>& path, std::index_sequence<I...>) {
  using Chain = predik::SerialChain<double, Repeat<J, I>...>;
  typename Chain::Placements pl;
  for (std::size_t i = 0; i < sizeof...(I); ++i) pl[i] = path[i].placement;
  typename Chain::JointTuple joints;
  if constexpr (std::is_same_v<J, predik::Revolute>) ((std::get<I>(joints).axis = path[I].axis), ...);
  return Chain(pl, joints);
}

// ---- benchmark bodies --------------------------------------------------------

struct State {
  std::array<Vec, 3> qd;
};

State random_state(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  return State{{random_vec(rng, n), random_vec(rng, n), random_vec(rng, n)}};
}

/// restricted: Data::set_active_frames({frame}) (only the frame's root path is computed)
template <int Order>
void bench_tree(benchmark::State& st, const Robot* r, bool restricted) {
  const Tree& t = r->tree;
  Tree::Data data(t);
  const std::size_t frames[1] = {r->frame};
  if (restricted) data.set_active_frames(t, frames);
  const State s = random_state(t.nv(), 1);
  std::array<Tree::Jacobian, Order + 1> out;
  for (auto& m : out) m.setZero(6, t.nv());
  std::array<Vec, Order + 1> qd;
  for (int k = 0; k <= Order; ++k) qd[k] = s.qd[k];
  for (auto _ : st) {
    predik::forward_kinematics<Order>(t, data, qd);
    predik::frame_jacobians<Order>(t, data, r->frame, out);
    benchmark::DoNotOptimize(out[Order].data());
    benchmark::ClobberMemory();
  }
  st.counters["dof"] = static_cast<double>(t.nv());
  st.counters["per_dof"] = benchmark::Counter(
      static_cast<double>(t.nv()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <int Order, class Chain>
void bench_serial(benchmark::State& st, std::shared_ptr<Chain> chain, std::size_t frame) {
  typename Chain::Data data(*chain);
  const State s = random_state(Chain::NV, 1);
  std::array<typename Chain::Vector, Order + 1> qd;
  for (int k = 0; k <= Order; ++k) qd[k] = s.qd[k];
  std::array<typename Chain::Jacobian, Order + 1> out;
  for (auto _ : st) {
    predik::forward_kinematics<Order>(*chain, data, qd);
    predik::frame_jacobians<Order>(*chain, data, frame, out);
    benchmark::DoNotOptimize(out[Order].data());
    benchmark::ClobberMemory();
  }
  st.counters["dof"] = Chain::NV;
  st.counters["per_dof"] =
      benchmark::Counter(Chain::NV, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void bench_kdl_jac(benchmark::State& st, std::shared_ptr<KDL::Chain> chain) {
  KDL::ChainJntToJacSolver solver(*chain);
  const unsigned n = chain->getNrOfJoints();
  const State s = random_state(n, 1);
  KDL::JntArray q(n);
  for (unsigned i = 0; i < n; ++i) q(i) = s.qd[0][i];
  KDL::Jacobian J(n);
  for (auto _ : st) {
    solver.JntToJac(q, J);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
  }
  st.counters["dof"] = n;
  st.counters["per_dof"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void bench_kdl_jacdot(benchmark::State& st, std::shared_ptr<KDL::Chain> chain) {
  KDL::ChainJntToJacDotSolver solver(*chain);
  const unsigned n = chain->getNrOfJoints();
  const State s = random_state(n, 1);
  KDL::JntArrayVel qv(n);
  for (unsigned i = 0; i < n; ++i) {
    qv.q(i) = s.qd[0][i];
    qv.qdot(i) = s.qd[1][i];
  }
  KDL::Jacobian Jd(n);
  for (auto _ : st) {
    solver.JntToJacDot(qv, Jd);
    benchmark::DoNotOptimize(Jd.data.data());
    benchmark::ClobberMemory();
  }
  st.counters["dof"] = n;
  st.counters["per_dof"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void bench_dense(benchmark::State& st, std::shared_ptr<DenseCmtm> dense, Eigen::Index nv) {
  const State s = random_state(nv, 1);
  std::array<Mat, 3> out;
  for (auto _ : st) {
    dense->compute(s.qd[0], s.qd[1], s.qd[2], out);
    benchmark::DoNotOptimize(out[2].data());
    benchmark::ClobberMemory();
  }
  st.counters["dof"] = static_cast<double>(nv);
  st.counters["per_dof"] = benchmark::Counter(
      static_cast<double>(nv), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// ---- cross-checks before timing ------------------------------------------------

std::array<Mat, 3> predik_reference(const Robot& r, const State& s) {
  Tree::Data data(r.tree);
  predik::forward_kinematics<2>(r.tree, data, s.qd);
  std::array<Tree::Jacobian, 3> out;
  predik::frame_jacobians<2>(r.tree, data, r.frame, out);
  return {out[0], out[1], out[2]};
}

/// Entries of the path's coordinates (KDL's order).
Vec path_entries(const Vec& v, const std::vector<PathJoint>& path) {
  std::vector<double> out;
  for (const auto& j : path)
    if (j.coordinate >= 0) out.push_back(v[j.coordinate]);
  return Eigen::Map<const Vec>(out.data(), static_cast<Eigen::Index>(out.size()));
}

/// Columns of the path's coordinates (KDL's order).
Mat path_columns(const Mat& J, const std::vector<PathJoint>& path) {
  std::vector<int> cols;
  for (const auto& j : path)
    if (j.coordinate >= 0) cols.push_back(j.coordinate);
  Mat m(6, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = J.col(cols[i]);
  return m;
}

void cross_check(const Robot& r, const std::vector<PathJoint>& path, KDL::Chain& chain, DenseCmtm& dense) {
  const State s = random_state(r.tree.nv(), 99);
  const auto ref = predik_reference(r, s);
  std::array<Mat, 3> d;
  dense.compute(s.qd[0], s.qd[1], s.qd[2], d);
  for (int k = 0; k < 3; ++k) check_close(d[k], ref[k], r.name + " dense CMTM J^(" + std::to_string(k) + ")");
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArrayVel qv(n);
  unsigned i = 0;
  for (const auto& j : path)
    if (j.coordinate >= 0) {
      qv.q(i) = s.qd[0][j.coordinate];
      qv.qdot(i) = s.qd[1][j.coordinate];
      ++i;
    }
  KDL::Jacobian J(n), Jd(n);
  KDL::ChainJntToJacSolver(chain).JntToJac(qv.q, J);
  KDL::ChainJntToJacDotSolver(chain).JntToJacDot(qv, Jd);
  check_close(from_kdl(J), path_columns(ref[0], path), r.name + " KDL J");
  check_close(from_kdl(Jd), path_columns(ref[1], path), r.name + " KDL Jdot");
}

template <class Chain>
void check_serial(const Chain& chain, std::size_t frame, const Robot& r) {
  typename Chain::Data data(chain);
  const State s = random_state(r.tree.nv(), 99);
  std::array<typename Chain::Vector, 3> qd;
  for (int k = 0; k < 3; ++k) qd[k] = path_entries(s.qd[k], path_to(r.tree, r.frame));
  predik::forward_kinematics<2>(chain, data, qd);
  std::array<typename Chain::Jacobian, 3> out;
  predik::frame_jacobians<2>(chain, data, frame, out);
  const auto ref = predik_reference(r, s);
  for (int k = 0; k < 3; ++k)
    check_close(out[k], path_columns(ref[k], path_to(r.tree, r.frame)),
                r.name + " SerialChain J^(" + std::to_string(k) + ")");
}

// Keeps the models alive for the benchmarks registered on them.
std::vector<std::unique_ptr<Robot>> robots;

void register_tree_and_references(const Robot& r) {
  const auto path = path_to(r.tree, r.frame);
  auto chain = std::make_shared<KDL::Chain>(kdl_chain(path));
  auto dense = std::make_shared<DenseCmtm>(path);
  cross_check(r, path, *chain, *dense);
  const std::string n = r.name;
  benchmark::RegisterBenchmark(("tree/" + n + "/J").c_str(), bench_tree<0>, &r, false);
  benchmark::RegisterBenchmark(("tree/" + n + "/J+Jdot").c_str(), bench_tree<1>, &r, false);
  benchmark::RegisterBenchmark(("tree/" + n + "/J+Jdot+Jddot").c_str(), bench_tree<2>, &r, false);
  benchmark::RegisterBenchmark(("tree_active/" + n + "/J").c_str(), bench_tree<0>, &r, true);
  benchmark::RegisterBenchmark(("tree_active/" + n + "/J+Jdot").c_str(), bench_tree<1>, &r, true);
  benchmark::RegisterBenchmark(("tree_active/" + n + "/J+Jdot+Jddot").c_str(), bench_tree<2>, &r, true);
  benchmark::RegisterBenchmark(("kdl/" + n + "/J").c_str(), bench_kdl_jac, chain);
  benchmark::RegisterBenchmark(("kdl/" + n + "/Jdot").c_str(), bench_kdl_jacdot, chain);
  benchmark::RegisterBenchmark(("dense_cmtm/" + n + "/J+Jdot+Jddot").c_str(), bench_dense, dense, r.tree.nv());
}

template <class J, std::size_t N>
void register_serial(const std::string& name, const Robot& r, bool add_tip_frame) {
  const auto path = path_to(r.tree, r.frame);
  // movable joints first; the fixed tail (if any) becomes one extra frame
  std::vector<PathJoint> movable;
  predik::Transform<double> tail;
  for (const auto& j : path) {
    if (j.type == predik::JointType::fixed) {
      if (movable.size() < N) die(name + ": a fixed joint inside the chain");
      tail = tail * j.placement;
    } else {
      if (movable.size() >= N) die(name + ": movable joint after the tip");
      movable.push_back(j);
    }
  }
  if (movable.size() != N) die(name + ": wrong number of movable joints");
  auto chain = std::make_shared<decltype(make_serial<J>(movable, std::make_index_sequence<N>{}))>(
      make_serial<J>(movable, std::make_index_sequence<N>{}));
  std::size_t frame = N;
  if (add_tip_frame) frame = chain->add_frame("tip", N - 1, tail);
  check_serial(*chain, frame, r);
  using Chain = typename decltype(chain)::element_type;
  benchmark::RegisterBenchmark(("serial/" + name + "/J").c_str(), bench_serial<0, Chain>, chain, frame);
  benchmark::RegisterBenchmark(("serial/" + name + "/J+Jdot").c_str(), bench_serial<1, Chain>, chain, frame);
  benchmark::RegisterBenchmark(("serial/" + name + "/J+Jdot+Jddot").c_str(), bench_serial<2, Chain>, chain, frame);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    robots.push_back(std::make_unique<Robot>(urdf_robot("panda", "panda.urdf", "panda_hand_tcp")));
    robots.push_back(std::make_unique<Robot>(urdf_robot("ur5", "ur5_robot.urdf", "tool0")));
    for (int n : {10, 25, 50, 100}) robots.push_back(std::make_unique<Robot>(random_chain(n, 1000u + unsigned(n))));

    // compile-time chains: the Panda (axes z, Panda dimensions) and the random ones
    register_serial<predik::RevoluteZ, 7>("panda7", *robots[0], true);
    register_serial<predik::Revolute, 10>("random10", *robots[2], false);
    register_serial<predik::Revolute, 25>("random25", *robots[3], false);
    register_serial<predik::Revolute, 50>("random50", *robots[4], false);
    register_serial<predik::Revolute, 100>("random100", *robots[5], false);
    for (const auto& r : robots) register_tree_and_references(*r);
  } catch (const std::exception& e) {
    die(e.what());
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
