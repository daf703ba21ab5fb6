// predik.Task and predik.PredictiveIK: the predictive IK on a URDF robot
// through the dynamic C++ API, PredictiveIK<KinematicTree<double>, Param,
// ActiveSetSolver<double>> with a std::vector<Task<double>>, one class per
// parameterization behind a small virtual interface (the four instantiations
// are compiled in libpredik).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "predik/ik/predictive_ik.hpp"
#include "predik/io/qp_json_write.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"

namespace predik::python {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

TaskKind parse_kind(const std::string& s) {
  if (s == "position") return TaskKind::position;
  if (s == "orientation") return TaskKind::orientation;
  if (s == "pose") return TaskKind::pose;
  throw BadValue("unknown task kind '" + s + "' (expected position, orientation or pose)");
}

const char* kind_name(TaskKind k) {
  return k == TaskKind::position ? "position" : k == TaskKind::orientation ? "orientation" : "pose";
}

/// A rotation from None (identity), a quaternion (w, x, y, z; normalized) or a 3x3 matrix.
Eigen::Matrix3d parse_rotation(py::handle obj, const std::string& name) {
  if (obj.is_none()) return Eigen::Matrix3d::Identity();
  const ArrayIn a(obj, name);
  if (a.ndim() == 1) {
    const auto v = a.vector(4, "expected 4 (a quaternion w, x, y, z) or a 3x3 rotation matrix");
    require_finite(v, name);
    const Eigen::Quaterniond quat(v[0], v[1], v[2], v[3]);
    if (!(quat.norm() > 1e-9)) throw BadValue(name + ": the quaternion is zero");
    return quat.normalized().toRotationMatrix();
  }
  Eigen::Matrix3d R = a.matrix(3, 3, "expected a 3x3 rotation matrix or a quaternion (w, x, y, z)");
  require_finite(R, name);
  return R;
}

/// The reference of one task: (position, rotation or None, velocity or None), from a
/// callable of time or a constant tuple; or sampled arrays (SampledReference).
void parse_reference(py::handle value, TaskReference<double>& out, const std::string& who) {
  if (!py::isinstance<py::tuple>(value) && !py::isinstance<py::list>(value))
    throw BadValue(who + ": the target must be (position, rotation or None, velocity or None), got " +
                   py::str(value.get_type().attr("__name__")).cast<std::string>());
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
  const std::size_t size = seq.size();
  if (size < 1 || size > 3)
    throw BadValue(who + ": the target must be (position, rotation or None, velocity or None), got " +
                   std::to_string(size) + " items");
  const py::object p = seq[0];
  if (p.is_none()) {
    out.pose.p.setZero();
  } else {
    out.pose.p = ArrayIn(p, who + " position").vector(3);
    require_finite(out.pose.p, who + " position");
  }
  out.pose.R = size > 1 ? parse_rotation(seq[1], who + " rotation") : Eigen::Matrix3d::Identity();
  if (size > 2 && !py::object(seq[2]).is_none()) {
    out.velocity = ArrayIn(seq[2], who + " velocity").vector(6, "expected 6 (wx, wy, wz, vx, vy, vz)");
    require_finite(out.velocity, who + " velocity");
  } else {
    out.velocity.setZero();
  }
}

/// A task as Python builds it; turned into a predik::Task<double> by PredictiveIK.
struct PyTask {
  std::string frame;
  TaskKind kind = TaskKind::pose;
  TaskAxes axes;
  double gain = 10, weight = 1000;
  py::object target;                                // a callable of time, or None
  std::optional<TaskReference<double>> constant;    // a constant target
  std::optional<SampledReference<double>> sampled;  // sampled arrays
  std::string axes_text;
};

/// Velocities of sampled poses by differences (central inside, one-sided at the ends).
std::vector<Vector6> difference_velocities(const std::vector<double>& t, const std::vector<Transform<double>>& poses) {
  const std::size_t count = t.size();
  std::vector<Vector6> v(count, Vector6::Zero());
  if (count < 2) return v;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == count ? i : i + 1;
    const double h = t[b] - t[a];
    const Eigen::AngleAxisd w(poses[b].R * poses[a].R.transpose());
    v[i].head<3>() = w.angle() * w.axis() / h;
    v[i].tail<3>() = (poses[b].p - poses[a].p) / h;
  }
  return v;
}

PyTask make_task(const std::string& frame, const std::string& kind, py::object target, py::object times,
                 py::object positions, py::object quaternions, py::object rotations, py::object velocities, double gain,
                 double weight, py::object axes) {
  PyTask task;
  task.frame = frame;
  task.kind = parse_kind(kind);
  task.axes = TaskAxes::of(task.kind);
  const std::string who = std::string("task '") + frame + "'";
  if (!axes.is_none()) {
    if (task.kind != TaskKind::position) throw BadValue(who + ": axes apply to position tasks only");
    task.axes_text = axes.cast<std::string>();
    if (task.axes_text.empty()) throw BadValue(who + ": axes '' selects no axis");
    for (char c : task.axes_text)
      if (c < 'x' || c > 'z') throw BadValue(who + ": axes '" + task.axes_text + "': expected letters of 'xyz'");
    task.axes = TaskAxes::linear(task.axes_text);
  }
  if (!(gain >= 0) || !std::isfinite(gain)) throw BadValue(who + ": gain must be finite and >= 0");
  if (!(weight > 0) || !std::isfinite(weight)) throw BadValue(who + ": weight must be finite and > 0");
  task.gain = gain;
  task.weight = weight;
  const bool sampled = !times.is_none();
  if (sampled == !target.is_none())
    throw BadValue(who + ": give either target (a callable of time or a constant pose) or times with the samples");
  if (!sampled) {
    if (PyCallable_Check(target.ptr())) {
      task.target = target;
    } else {
      TaskReference<double> ref;
      parse_reference(target, ref, who + " target");
      task.constant = ref;
    }
    if (!positions.is_none() || !quaternions.is_none() || !rotations.is_none() || !velocities.is_none())
      throw BadValue(who + ": positions, quaternions, rotations and velocities go with times, not with target");
    return task;
  }
  const ArrayIn ta(times, "times");
  const auto tv = ta.vector();
  const Eigen::Index count = tv.size();
  if (count < 1) throw BadValue("times: no sample");
  require_finite(tv, "times");
  for (Eigen::Index i = 1; i < count; ++i)
    if (!(tv[i] > tv[i - 1]))
      throw BadValue("times[" + std::to_string(i) + "] is not after times[" + std::to_string(i - 1) + "]");
  const std::string rows = "expected (" + std::to_string(count) + ", ";
  std::vector<double> t(tv.begin(), tv.end());
  std::vector<Transform<double>> poses(static_cast<std::size_t>(count));
  if (task.kind != TaskKind::orientation && positions.is_none())
    throw BadValue(who + ": a " + kind_name(task.kind) + " task needs positions");
  if (task.kind != TaskKind::position && quaternions.is_none() && rotations.is_none())
    throw BadValue(who + ": a " + kind_name(task.kind) + " task needs quaternions or rotations");
  if (!quaternions.is_none() && !rotations.is_none()) throw BadValue(who + ": give quaternions or rotations, not both");
  if (!positions.is_none()) {
    const ArrayIn pa(positions, "positions");
    const auto P = pa.matrix(count, 3, rows + "3), one row per time");
    require_finite(P, "positions");
    for (Eigen::Index i = 0; i < count; ++i) poses[static_cast<std::size_t>(i)].p = P.row(i).transpose();
  }
  if (!quaternions.is_none()) {
    const ArrayIn qa(quaternions, "quaternions");
    const auto Q = qa.matrix(count, 4, rows + "4), rows w, x, y, z");
    require_finite(Q, "quaternions");
    for (Eigen::Index i = 0; i < count; ++i) {
      const Eigen::Quaterniond quat(Q(i, 0), Q(i, 1), Q(i, 2), Q(i, 3));
      if (!(quat.norm() > 1e-9)) throw BadValue("quaternions[" + std::to_string(i) + "] is zero");
      poses[static_cast<std::size_t>(i)].R = quat.normalized().toRotationMatrix();
    }
  }
  if (!rotations.is_none()) {
    const ArrayIn ra(rotations, "rotations");
    if (ra.ndim() != 3 || ra.array().shape(0) != count || ra.array().shape(1) != 3 || ra.array().shape(2) != 3)
      throw BadValue("rotations has shape " + ra.shape() + ", expected (" + std::to_string(count) + ", 3, 3)");
    const auto r = ra.array().unchecked<3>();
    for (Eigen::Index i = 0; i < count; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const double x = r(i, a, b);
          if (!std::isfinite(x)) throw BadValue("rotations[" + std::to_string(i) + "] is not finite");
          poses[static_cast<std::size_t>(i)].R(a, b) = x;
        }
  }
  std::vector<Vector6> vel;
  if (velocities.is_none()) {
    vel = difference_velocities(t, poses);
  } else {
    const ArrayIn va(velocities, "velocities");
    const auto V = va.matrix(count, 6, rows + "6), rows wx, wy, wz, vx, vy, vz");
    require_finite(V, "velocities");
    for (Eigen::Index i = 0; i < count; ++i) vel.push_back(V.row(i).transpose());
  }
  task.sampled.emplace(std::move(t), std::move(poses), std::move(vel));
  return task;
}

/// What PredictiveIK offers whatever the parameterization.
class IkBase {
 public:
  virtual ~IkBase() = default;
  virtual void reset(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) = 0;
  virtual IkStepResult<double> step() = 0;
  virtual double t() const = 0;
  virtual const Eigen::VectorXd& q() const = 0;
  virtual const Eigen::VectorXd& dq() const = 0;
  virtual const Eigen::VectorXd& ddq() const = 0;
  virtual Vector6 task_error(std::size_t task) const = 0;
  virtual const QpProblem<double>& problem() const = 0;
  virtual void write_problem_json(const std::string& path) const = 0;
  virtual Eigen::Index num_variables() const = 0;
  virtual Eigen::Index num_rows() const = 0;
  virtual QpSettings& solver_settings() = 0;
};

/// The settings of every PredictiveIK (their Settings types differ only by the parameterization).
struct IkSettings {
  JacobianPrediction jacobian_prediction = JacobianPrediction::second_order;
  bool eliminate_slack = false, warm_start = true;
  Eigen::VectorXd posture_weight, posture, velocity_weight, acceleration_weight;
  Eigen::VectorXd position_lower, position_upper, velocity_limit, acceleration_limit;
};

template <class Param>
class IkImpl final : public IkBase {
 public:
  using IK = PredictiveIK<KinematicTree<double>, Param, ActiveSetSolver<double>>;
  IkImpl(const KinematicTree<double>& model, Param param, std::vector<Task<double>> tasks, const IkSettings& s)
      : ik_(model, std::move(param), std::move(tasks), convert(s)) {}

  static typename IK::Settings convert(const IkSettings& s) {
    typename IK::Settings out;
    out.jacobian_prediction = s.jacobian_prediction;
    out.eliminate_slack = s.eliminate_slack;
    out.warm_start = s.warm_start;
    out.posture_weight = s.posture_weight;
    out.posture = s.posture;
    out.velocity_weight = s.velocity_weight;
    out.acceleration_weight = s.acceleration_weight;
    out.position_lower = s.position_lower;
    out.position_upper = s.position_upper;
    out.velocity_limit = s.velocity_limit;
    out.acceleration_limit = s.acceleration_limit;
    return out;
  }
  void reset(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) override {
    ik_.reset(t, q, dq, ddq);
  }
  IkStepResult<double> step() override { return ik_.step(); }
  double t() const override { return ik_.state().t; }
  const Eigen::VectorXd& q() const override { return ik_.state().q; }
  const Eigen::VectorXd& dq() const override { return ik_.state().dq; }
  const Eigen::VectorXd& ddq() const override { return ik_.state().ddq; }
  Vector6 task_error(std::size_t task) const override { return ik_.task_error(task); }
  const QpProblem<double>& problem() const override { return ik_.problem(); }
  void write_problem_json(const std::string& path) const override { predik::write_qp_json(path, ik_.problem()); }
  Eigen::Index num_variables() const override { return ik_.num_variables(); }
  Eigen::Index num_rows() const override { return ik_.num_rows(); }
  QpSettings& solver_settings() override { return ik_.solver().settings(); }

 private:
  IK ik_;
};

/// The outcome of one step and the state after it (copies).
struct StepResult {
  std::string status;
  bool advanced = false;
  int iterations = 0;
  double objective = 0;
  double t = 0;
  Eigen::VectorXd q, dq, ddq;
};

JacobianPrediction parse_jacobian(const std::string& s) {
  if (s == "frozen") return JacobianPrediction::frozen;
  if (s == "first_order") return JacobianPrediction::first_order;
  if (s == "second_order") return JacobianPrediction::second_order;
  throw BadValue("unknown jacobian prediction '" + s + "' (expected frozen, first_order or second_order)");
}

class PyIK {
 public:
  PyIK(Robot& robot, const std::vector<PyTask>& tasks, const std::string& method, double dt, double beta, double gamma,
       double knot_spacing, py::handle velocity_weight, py::handle acceleration_weight, py::handle posture_weight,
       py::handle posture, py::handle position_lower, py::handle position_upper, py::handle velocity_limit,
       py::handle acceleration_limit, bool eliminate_slack, const std::string& jacobian, bool warm_start,
       double tolerance, int max_iterations, double t0, py::handle q0)
      : robot_(robot), method_(method), dt_(dt) {
    const auto& model = robot.model;
    const Eigen::Index n = model.nv();
    if (!(dt > 0) || !std::isfinite(dt)) throw BadValue("dt: must be finite and positive");
    if (tasks.empty()) throw BadValue("tasks: no task");
    std::vector<Task<double>> ts;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const PyTask& pt = tasks[i];
      robot.frame(pt.frame);  // the message of an unknown frame
      ReferenceFunction<double> ref;
      const std::string who = "task " + std::to_string(i) + " (frame '" + pt.frame + "')";
      if (pt.sampled) {
        ref = *pt.sampled;
      } else if (pt.constant) {
        const TaskReference<double> c = *pt.constant;
        ref = [c](const double&, TaskReference<double>& out) { out = c; };
      } else {
        py::object f = pt.target;
        ref = [f, who](const double& t, TaskReference<double>& out) { parse_reference(f(t), out, who + " target(t)"); };
      }
      Task<double> task(pt.frame, pt.kind, std::move(ref), pt.gain, pt.weight);
      task.axes = pt.axes;
      ts.push_back(std::move(task));
    }
    IkSettings s;
    s.jacobian_prediction = parse_jacobian(jacobian);
    s.eliminate_slack = eliminate_slack;
    s.warm_start = warm_start;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    auto weight = [&](py::handle obj, const char* name) {
      Eigen::VectorXd w = per_coordinate(obj, name, n, zero);
      for (Eigen::Index i = 0; i < n; ++i)
        if (!(w[i] >= 0) || !std::isfinite(w[i]))
          throw BadValue(std::string(name) + "[" + std::to_string(i) + "]: must be finite and >= 0");
      return w;
    };
    s.velocity_weight = weight(velocity_weight, "velocity_weight");
    s.acceleration_weight = weight(acceleration_weight, "acceleration_weight");
    s.posture_weight = weight(posture_weight, "posture_weight");
    s.posture = per_coordinate(posture, "posture", n, zero);
    s.position_lower = per_coordinate(position_lower, "position_lower", n, model.position_lower());
    s.position_upper = per_coordinate(position_upper, "position_upper", n, model.position_upper());
    s.velocity_limit = per_coordinate(velocity_limit, "velocity_limit", n, model.velocity_limit());
    s.acceleration_limit = per_coordinate(acceleration_limit, "acceleration_limit", n, model.acceleration_limit());
    if (!(tolerance > 0)) throw BadValue("tolerance: must be positive");
    if (max_iterations < 1) throw BadValue("max_iterations: must be >= 1");
    if (method == "standard") {
      impl_ = std::make_unique<IkImpl<Euler<double>>>(model, Euler<double>(dt), std::move(ts), s);
    } else if (method == "explicit") {
      impl_ = std::make_unique<IkImpl<ExplicitNextStep<double>>>(model, ExplicitNextStep<double>(dt), std::move(ts), s);
    } else if (method == "newmark") {
      if (!std::isfinite(beta) || !std::isfinite(gamma)) throw BadValue("beta, gamma: must be finite");
      impl_ =
          std::make_unique<IkImpl<NewmarkBeta<double>>>(model, NewmarkBeta<double>(dt, beta, gamma), std::move(ts), s);
    } else if (method == "bspline") {
      if (!(knot_spacing > 0) || !std::isfinite(knot_spacing)) throw BadValue("knot_spacing: must be positive");
      impl_ = std::make_unique<IkImpl<CubicBSpline<5, 8, double>>>(model, CubicBSpline<5, 8, double>(dt, knot_spacing),
                                                                   std::move(ts), s);
    } else {
      throw BadValue("unknown method '" + method + "' (expected standard, explicit, newmark or bspline)");
    }
    impl_->solver_settings().tolerance = tolerance;
    impl_->solver_settings().max_iterations = max_iterations;
    num_tasks_ = tasks.size();
    reset(t0, q0, py::none(), py::none());
  }

  void reset(double t, py::handle q, py::handle dq, py::handle ddq) {
    const Eigen::Index n = robot_.model.nv();
    if (!std::isfinite(t)) throw BadValue("t: must be finite");
    auto vec = [&](py::handle obj, const char* name) {
      if (obj.is_none()) return Eigen::VectorXd(Eigen::VectorXd::Zero(n));
      Eigen::VectorXd v = ArrayIn(obj, name).vector(n, robot_.coordinates_text());
      require_finite(v, name);
      return v;
    };
    impl_->reset(t, vec(q, "q"), vec(dq, "dq"), vec(ddq, "ddq"));
  }

  StepResult step() {
    const IkStepResult<double> r = impl_->step();
    StepResult out;
    out.status = std::string(to_string(r.status));
    out.advanced = r.advanced;
    out.iterations = r.iterations;
    out.objective = r.objective;
    out.t = impl_->t();
    out.q = impl_->q();
    out.dq = impl_->dq();
    out.ddq = impl_->ddq();
    return out;
  }

  /// Steps to each of `times` (on the grid t + k dt), or `steps` times; stops at the first failed step.
  py::dict run(py::handle times_or_steps) {
    std::vector<double> targets;
    const double now = impl_->t();
    if (py::isinstance<py::int_>(times_or_steps)) {
      const long long steps = times_or_steps.cast<long long>();
      if (steps < 0 || steps > 100000000) throw BadValue("steps: must be in [0, 1e8]");
      targets.reserve(static_cast<std::size_t>(steps));
      for (long long k = 1; k <= steps; ++k) targets.push_back(now + static_cast<double>(k) * dt_);
    } else {
      const auto tv = ArrayIn(times_or_steps, "times").vector();
      require_finite(tv, "times");
      double last = now;
      for (Eigen::Index i = 0; i < tv.size(); ++i) {
        const double k = (tv[i] - now) / dt_;
        if (std::abs(k - std::round(k)) > 1e-6 || tv[i] < last - 1e-9 * dt_ || (i > 0 && !(tv[i] > tv[i - 1]))) {
          std::ostringstream s;
          s.precision(10);
          s << "times[" << i << "] = " << tv[i] << ": the times must increase from t = " << now
            << " on the step grid t + k dt (dt = " << dt_ << ")";
          throw BadValue(s.str());
        }
        targets.push_back(tv[i]);
        last = tv[i];
      }
    }
    const Eigen::Index n = robot_.model.nv();
    const auto rows = static_cast<Eigen::Index>(targets.size());
    Eigen::VectorXd t(rows);
    Eigen::MatrixXd q(rows, n), dq(rows, n), ddq(rows, n);
    Eigen::VectorXi iterations = Eigen::VectorXi::Zero(rows);
    std::string status = "optimal";
    long long failed = -1, step_count = 0;
    Eigen::Index done = 0;
    for (Eigen::Index r = 0; r < rows && failed < 0; ++r) {
      const double stop = targets[static_cast<std::size_t>(r)] - 0.5 * dt_;
      while (impl_->t() < stop) {
        const IkStepResult<double> res = impl_->step();
        iterations[r] += res.iterations;
        if (!res.advanced) {
          status = std::string(to_string(res.status));
          failed = step_count;
          break;
        }
        ++step_count;
      }
      if (failed >= 0) break;
      t[r] = impl_->t();
      q.row(r) = impl_->q().transpose();
      dq.row(r) = impl_->dq().transpose();
      ddq.row(r) = impl_->ddq().transpose();
      done = r + 1;
    }
    py::dict out;
    out["t"] = Eigen::VectorXd(t.head(done));
    out["q"] = Eigen::MatrixXd(q.topRows(done));
    out["dq"] = Eigen::MatrixXd(dq.topRows(done));
    out["ddq"] = Eigen::MatrixXd(ddq.topRows(done));
    out["iterations"] = Eigen::VectorXi(iterations.head(done));
    out["status"] = status;
    out["failed_step"] = failed;
    out["joint_names"] = robot_.model.joint_names();
    return out;
  }

  py::dict problem() const {
    const QpProblem<double>& p = impl_->problem();
    py::dict d;
    d["P"] = Eigen::MatrixXd(p.H);
    d["q"] = Eigen::VectorXd(p.g);
    d["A"] = Eigen::MatrixXd(p.A);
    d["l"] = Eigen::VectorXd(p.lA);
    d["u"] = Eigen::VectorXd(p.uA);
    d["lb"] = Eigen::VectorXd(p.lb);
    d["ub"] = Eigen::VectorXd(p.ub);
    return d;
  }

  Eigen::VectorXd task_error(std::size_t i) const {
    if (i >= num_tasks_)
      throw py::index_error("task " + std::to_string(i) + ": there are " + std::to_string(num_tasks_) + " tasks");
    return impl_->task_error(i);
  }

  IkBase& impl() { return *impl_; }
  const IkBase& impl() const { return *impl_; }
  const std::string& method() const { return method_; }
  double dt() const { return dt_; }
  std::size_t num_tasks() const { return num_tasks_; }

 private:
  Robot& robot_;
  std::unique_ptr<IkBase> impl_;
  std::string method_;
  double dt_;
  std::size_t num_tasks_ = 0;
};

}  // namespace

void bind_ik(py::module_& m) {
  py::class_<PyTask>(m, "Task",
                     "An IK task: a frame, a kind (position, orientation, pose), a target (a callable of time "
                     "returning (position, rotation or None, velocity or None), a constant such tuple, or sampled "
                     "arrays), the gain K and the slack weight lambda.")
      .def(py::init(&make_task), py::arg("frame"), py::arg("kind") = "pose", py::arg("target") = py::none(),
           py::kw_only(), py::arg("times") = py::none(), py::arg("positions") = py::none(),
           py::arg("quaternions") = py::none(), py::arg("rotations") = py::none(), py::arg("velocities") = py::none(),
           py::arg("gain") = 10.0, py::arg("weight") = 1000.0, py::arg("axes") = py::none())
      .def_readonly("frame", &PyTask::frame)
      .def_property_readonly("kind", [](const PyTask& t) { return std::string(kind_name(t.kind)); })
      .def_readonly("gain", &PyTask::gain)
      .def_readonly("weight", &PyTask::weight)
      .def("__repr__", [](const PyTask& t) {
        return "<predik.Task " + std::string(kind_name(t.kind)) + " of '" + t.frame + "'" +
               (t.axes_text.empty() ? "" : " axes " + t.axes_text) + ">";
      });

  py::class_<StepResult>(m, "StepResult", "The outcome of PredictiveIK.step() and the state after it.")
      .def_readonly("status", &StepResult::status)
      .def_readonly("advanced", &StepResult::advanced)
      .def_readonly("iterations", &StepResult::iterations)
      .def_readonly("objective", &StepResult::objective)
      .def_readonly("t", &StepResult::t)
      .def_readonly("q", &StepResult::q)
      .def_readonly("dq", &StepResult::dq)
      .def_readonly("ddq", &StepResult::ddq)
      .def("__repr__", [](const StepResult& r) {
        return "<predik.StepResult " + r.status + (r.advanced ? "" : " (not advanced)") + " t=" + std::to_string(r.t) +
               ">";
      });

  py::class_<PyIK>(m, "PredictiveIK", "The predictive IK on a Robot (PredictiveIK<KinematicTree<double>, ...>).")
      .def(py::init<Robot&, const std::vector<PyTask>&, const std::string&, double, double, double, double, py::handle,
                    py::handle, py::handle, py::handle, py::handle, py::handle, py::handle, py::handle, bool,
                    const std::string&, bool, double, int, double, py::handle>(),
           py::arg("robot"), py::arg("tasks"), py::kw_only(), py::arg("method") = "newmark", py::arg("dt") = 0.005,
           py::arg("beta") = 0.5, py::arg("gamma") = 11.0 / 12.0, py::arg("knot_spacing") = 0.02,
           py::arg("velocity_weight") = 1e-3, py::arg("acceleration_weight") = 1e-4, py::arg("posture_weight") = 0.0,
           py::arg("posture") = py::none(), py::arg("position_lower") = py::none(),
           py::arg("position_upper") = py::none(), py::arg("velocity_limit") = py::none(),
           py::arg("acceleration_limit") = py::none(), py::arg("eliminate_slack") = false,
           py::arg("jacobian") = "second_order", py::arg("warm_start") = true, py::arg("tolerance") = 1e-9,
           py::arg("max_iterations") = 1000, py::arg("t0") = 0.0, py::arg("q0") = py::none(), py::keep_alive<1, 2>())
      .def("reset", &PyIK::reset, py::arg("t"), py::arg("q"), py::arg("dq") = py::none(), py::arg("ddq") = py::none(),
           "Sets the time and the state (dq, ddq default to zero); resets the warm start.")
      .def("step", &PyIK::step, "Builds and solves the QP; advances by dt when it is optimal.")
      .def("run", &PyIK::run, py::arg("times"),
           "Steps to each of `times` (increasing, on the grid t + k dt), or a number of steps; stops at the first "
           "failed step: {'t', 'q', 'dq', 'ddq', 'iterations', 'status', 'failed_step', 'joint_names'}.")
      .def("task_error", &PyIK::task_error, py::arg("task"),
           "Error of a task at the start of the last step (6: angular, then linear).")
      .def("problem", &PyIK::problem, "The QP of the last step: {'P', 'q', 'A', 'l', 'u', 'lb', 'ub'}.")
      .def(
          "write_problem_json", [](const PyIK& ik, const std::string& path) { ik.impl().write_problem_json(path); },
          py::arg("path"), "Writes the QP of the last step as a `predik qp` JSON file.")
      .def_property_readonly("t", [](const PyIK& ik) { return ik.impl().t(); })
      .def_property_readonly("q", [](const PyIK& ik) { return Eigen::VectorXd(ik.impl().q()); })
      .def_property_readonly("dq", [](const PyIK& ik) { return Eigen::VectorXd(ik.impl().dq()); })
      .def_property_readonly("ddq", [](const PyIK& ik) { return Eigen::VectorXd(ik.impl().ddq()); })
      .def_property_readonly("dt", &PyIK::dt)
      .def_property_readonly("method", &PyIK::method)
      .def_property_readonly("num_tasks", &PyIK::num_tasks)
      .def_property_readonly("num_variables", [](const PyIK& ik) { return ik.impl().num_variables(); })
      .def_property_readonly("num_rows", [](const PyIK& ik) { return ik.impl().num_rows(); });
}

}  // namespace predik::python
