// `predik kinematics`: loads a URDF, runs forward kinematics at one state
// (q and its time derivatives) and prints, as ONE JSON object, the placement of
// a frame and the frame Jacobian with its time derivatives J, J', ..., J^(K)
// (6 x nv each, rows wx wy wz vx vy vz, world-aligned at the frame origin).
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"

#if defined(PREDIK_HAS_URDFDOM)
#include <nlohmann/json.hpp>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"
#endif

namespace predik::cli {

#if defined(PREDIK_HAS_URDFDOM)
namespace {

/// Highest derivative order of J the command prints.
constexpr int kMaxCliOrder = kMaxDerivativeOrder;
/// Largest |value| of --q, --dq, ...: beyond it an angle has no digit left and J^(4) ~ dq^4 could overflow.
constexpr double kMaxStateValue = 1e6;

struct KinematicsOptions {
  std::string urdf;
  std::string frame;
  std::array<std::string, kMaxCliOrder + 1> values;  ///< --q, --dq, --ddq, --dddq, --ddddq as given
  int order = 2;
};

const std::array<const char*, kMaxCliOrder + 1> kValueOption = {"--q", "--dq", "--ddq", "--dddq", "--ddddq"};

/// "v1,v2,..." -> n finite numbers; an empty string gives n zeros. Values of
/// derivatives above --order are checked too, though they do not enter J..J^(K).
Eigen::VectorXd parse_values(const std::string& text, const char* option, Eigen::Index n,
                             const std::vector<std::string>& names) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  if (text.empty()) return v;
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    std::string token = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = token.find_first_not_of(" \t");
    const auto last = token.find_last_not_of(" \t");
    token = first == std::string::npos ? std::string() : token.substr(first, last - first + 1);
    const char* b = token.data();
    const char* e = b + token.size();
    if (b != e && *b == '+') ++b;
    double x = 0;
    const auto [rest, ec] = std::from_chars(b, e, x);
    if (token.size() > 40) token = token.substr(0, 40) + "... (" + std::to_string(token.size()) + " characters)";
    const std::string shown = text.size() > 80 ? text.substr(0, 80) + "..." : text;
    if (token.empty() || ec != std::errc() || rest != e)
      throw Error(std::string(option) + " value " + std::to_string(values.size() + 1) + " '" + token +
                  "' is not a number (in \"" + shown + "\")");
    if (!std::isfinite(x))
      throw Error(std::string(option) + " value " + std::to_string(values.size() + 1) + " '" + token +
                  "' is not finite");
    if (std::abs(x) > kMaxStateValue)
      throw Error(std::string(option) + " value " + std::to_string(values.size() + 1) + " '" + token +
                  "' is out of range (|value| <= 1e6)");
    values.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<Eigen::Index>(values.size()) != n) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ",") + name;
    throw Error(std::string(option) + " has " + std::to_string(values.size()) + " values, the robot has " +
                std::to_string(n) + " coordinates (" + list + ")");
  }
  for (Eigen::Index i = 0; i < n; ++i) v[i] = values[static_cast<std::size_t>(i)];
  return v;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <int K>
void compute_and_print(const KinematicTree<double>& model, std::size_t frame, const std::string& frame_name,
                       const std::array<Eigen::VectorXd, kMaxCliOrder + 1>& qd) {
  typename KinematicTree<double>::Data data(model);
  std::array<Eigen::VectorXd, K + 1> state;
  for (int k = 0; k <= K; ++k) state[static_cast<std::size_t>(k)] = qd[static_cast<std::size_t>(k)];
  forward_kinematics<K>(model, data, state);
  std::array<typename KinematicTree<double>::Jacobian, K + 1> jac;
  for (auto& j : jac) j.setZero(6, model.nv());
  frame_jacobians<K>(model, data, frame, jac);
  const Transform<double>& world_T_frame = frame_placement(model, data, frame);
  bool finite = world_T_frame.p.allFinite() && world_T_frame.R.allFinite();
  for (const auto& j : jac) finite = finite && j.allFinite();
  if (!finite)
    throw Error("kinematics: the placement or a Jacobian of frame '" + frame_name +
                "' is not finite (values too large for double)");

  nlohmann::json out;
  out["joints"] = model.joint_names();
  out["frame"] = frame_name;
  out["position"] = {world_T_frame.p[0], world_T_frame.p[1], world_T_frame.p[2]};
  out["rotation"] = matrix_json(world_T_frame.R);
  out["order"] = K;
  nlohmann::json jacobians = nlohmann::json::array();
  for (const auto& j : jac) jacobians.push_back(matrix_json(j));
  out["jacobians"] = std::move(jacobians);
  std::cout << out.dump() << std::endl;
}

template <int... K>
void dispatch(int order, std::integer_sequence<int, K...>, const KinematicTree<double>& model, std::size_t frame,
              const std::string& frame_name, const std::array<Eigen::VectorXd, kMaxCliOrder + 1>& qd) {
  ((order == K ? compute_and_print<K>(model, frame, frame_name, qd) : void()), ...);
}

void run_kinematics(const KinematicsOptions& o) {
  if (o.order < 0 || o.order > kMaxCliOrder)
    throw Error("--order " + std::to_string(o.order) + " is out of range [0, " + std::to_string(kMaxCliOrder) + "]");
  KinematicTree<double> model;
  try {
    model = load_urdf_file(o.urdf);
  } catch (const UrdfError& e) {
    throw Error(e.what());
  }
  std::size_t frame = 0;
  try {
    frame = model.frame_index(o.frame);
  } catch (const std::invalid_argument&) {
    throw Error("unknown frame '" + o.frame + "' in " + o.urdf + " (the frames are its " +
                std::to_string(model.num_frames()) + " links, e.g. '" + model.links().back().name + "')");
  }
  const auto names = model.joint_names();
  std::array<Eigen::VectorXd, kMaxCliOrder + 1> qd;
  for (int k = 0; k <= kMaxCliOrder; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    qd[ks] = parse_values(o.values[ks], kValueOption[ks], model.nv(), names);
  }
  dispatch(o.order, std::make_integer_sequence<int, kMaxCliOrder + 1>{}, model, frame, o.frame, qd);
}

}  // namespace
#endif

void add_kinematics_command(Command app) {
#if defined(PREDIK_HAS_URDFDOM)
  auto opts = std::make_shared<KinematicsOptions>();
  Command sub = app.subcommand(
      "kinematics", "Placement of a frame and its Jacobian with time derivatives, as JSON, for a URDF robot");
  sub.option("--urdf", opts->urdf, "URDF file").required();
  sub.option("--frame", opts->frame, "link (frame) name").required();
  sub.option("--q", opts->values[0],
             "joint positions v1,v2,... (in the order of \"joints\"; default 0; |v| <= 1e6 here and below)");
  sub.option("--dq", opts->values[1], "joint velocities (default 0)");
  sub.option("--ddq", opts->values[2], "joint accelerations (default 0)");
  sub.option("--dddq", opts->values[3], "joint jerks (default 0)");
  sub.option("--ddddq", opts->values[4], "joint snaps (default 0)");
  sub.option("--order", opts->order,
             "highest time derivative K of J to print (0.." + std::to_string(kMaxCliOrder) + ", default 2)");
  sub.callback([opts] { run_kinematics(*opts); });
#else
  Command sub = app.subcommand("kinematics", "(unavailable: predik was built without urdfdom)");
  sub->allow_extras();
  sub.callback([] { throw Error("the kinematics command needs URDF support; rebuild with urdfdom (-Durdf=enabled)"); });
#endif
}

}  // namespace predik::cli
