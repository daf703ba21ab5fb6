// The compiled part of the `predik` Python package: helpers shared by the
// binding files, and the URDF robot with its kinematics. qp.cpp binds the QP
// layer, ik.cpp the predictive IK, retarget.cpp the retargeting driver.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "predik/io/bvh.hpp"
#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/target_csv.hpp"
namespace predik::python {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

ArrayIn::ArrayIn(py::handle obj, const std::string& name) : name_(name) {
  if (obj.is_none()) throw BadValue(name + ": expected an array of numbers, got None");
  array_ = py::array_t<double, py::array::forcecast>::ensure(obj);
  if (!array_)
    throw BadValue(name + ": expected an array of numbers, got " +
                   py::str(obj.get_type().attr("__name__")).cast<std::string>());
  bool plain = true;
  for (py::ssize_t i = 0; i < array_.ndim(); ++i)
    plain = plain && array_.strides(i) > 0 && array_.strides(i) % py::ssize_t(sizeof(double)) == 0;
  if (!plain) array_ = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array_);
}

ArrayIn::VectorMap ArrayIn::vector(Eigen::Index n, const std::string& expected) const {
  if (array_.ndim() != 1)
    throw BadValue(name_ + ": expected a 1-D array" + (n >= 0 ? " of " + std::to_string(n) + " values" : "") +
                   ", got shape " + shape());
  const Eigen::Index size = array_.shape(0);
  if (n >= 0 && size != n)
    throw BadValue(name_ + " has " + std::to_string(size) + " values, " +
                   (expected.empty() ? "expected " + std::to_string(n) : expected));
  const Eigen::Index stride = size > 0 ? array_.strides(0) / py::ssize_t(sizeof(double)) : 1;
  return VectorMap(array_.data(), size, Eigen::InnerStride<>(stride));
}

ArrayIn::MatrixMap ArrayIn::matrix(Eigen::Index rows, Eigen::Index cols, const std::string& expected) const {
  if (array_.ndim() != 2) throw BadValue(name_ + ": expected a 2-D array, got shape " + shape());
  const Eigen::Index r = array_.shape(0), c = array_.shape(1);
  if ((rows >= 0 && r != rows) || (cols >= 0 && c != cols)) {
    std::string want = expected;
    if (want.empty())
      want = "expected (" + (rows >= 0 ? std::to_string(rows) : std::string("any")) + ", " +
             (cols >= 0 ? std::to_string(cols) : std::string("any")) + ")";
    throw BadValue(name_ + " has shape " + shape() + ", " + want);
  }
  const Eigen::Index inner = r > 0 && c > 0 ? array_.strides(0) / py::ssize_t(sizeof(double)) : 1;
  const Eigen::Index outer = r > 0 && c > 0 ? array_.strides(1) / py::ssize_t(sizeof(double)) : 1;
  return MatrixMap(array_.data(), r, c, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(outer, inner));
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& name) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) {
        std::ostringstream s;
        s << name << "[" << i;
        if (m.cols() > 1) s << "][" << j;
        s << "] = " << m(i, j) << " is not finite";
        throw BadValue(s.str());
      }
}

Eigen::VectorXd per_coordinate(py::handle obj, const std::string& name, Eigen::Index n,
                               const Eigen::VectorXd& fallback) {
  if (obj.is_none()) return fallback;
  const ArrayIn a(obj, name);
  Eigen::VectorXd v;
  if (a.ndim() == 0)
    v.setConstant(n, *a.array().data());
  else
    v = a.vector(n, "expected " + std::to_string(n) + " (one per coordinate) or a single number");
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isnan(v[i])) throw BadValue(name + "[" + std::to_string(i) + "] is NaN");
  return v;
}

std::size_t Robot::frame(const std::string& name) const {
  try {
    return model.frame_index(name);
  } catch (const std::invalid_argument&) {
    throw BadValue("unknown frame '" + name + "' in " + source + " (the frames are its " +
                   std::to_string(model.num_frames()) + " links, e.g. '" + model.links().back().name + "')");
  }
}

std::string Robot::coordinates_text() const {
  std::string list;
  for (const auto& name : model.joint_names()) list += (list.empty() ? "" : ",") + name;
  return "the robot has " + std::to_string(model.nv()) + " coordinates (" + list + ")";
}

std::unique_ptr<Robot> load_robot_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileMissing("cannot open URDF file '" + path + "'");
  return std::make_unique<Robot>(load_urdf_file(path), path);
}

namespace {

constexpr double kMaxStateValue = 1e6;  ///< as `predik kinematics`: |q|, |dq|, ... at most this

const char* const kDerivativeName[] = {"q", "dq", "ddq", "dddq", "ddddq"};

py::dict kinematics(Robot& robot, const std::string& frame_name, py::handle q, py::handle dq, py::handle ddq,
                    py::handle dddq, py::handle ddddq, int order) {
  if (order < 0 || order > kMaxDerivativeOrder)
    throw BadValue("order " + std::to_string(order) + " is out of range [0, " + std::to_string(kMaxDerivativeOrder) +
                   "]");
  const std::size_t frame = robot.frame(frame_name);
  const Eigen::Index n = robot.model.nv();
  const py::handle given[] = {q, dq, ddq, dddq, ddddq};
  std::vector<Eigen::VectorXd> qd(static_cast<std::size_t>(order) + 1);
  for (int k = 0; k <= order; ++k) {
    auto& v = qd[static_cast<std::size_t>(k)];
    if (given[k].is_none() && k > 0) {
      v.setZero(n);
      continue;
    }
    const ArrayIn a(given[k], kDerivativeName[k]);
    v = a.vector(n, robot.coordinates_text());
    require_finite(v, kDerivativeName[k]);
    for (Eigen::Index i = 0; i < n; ++i)
      if (std::abs(v[i]) > kMaxStateValue) {
        std::ostringstream s;
        s << kDerivativeName[k] << "[" << i << "] = " << v[i] << " is out of range (|value| <= 1e6)";
        throw BadValue(s.str());
      }
  }
  forward_kinematics(robot.model, robot.data, qd);
  std::vector<KinematicTree<double>::Jacobian> jac;
  frame_jacobians(robot.model, robot.data, frame, order, jac);
  const Transform<double>& world_T_frame = frame_placement(robot.model, robot.data, frame);
  bool finite = world_T_frame.p.allFinite() && world_T_frame.R.allFinite();
  for (const auto& j : jac) finite = finite && j.allFinite();
  if (!finite)
    throw BadValue("kinematics: the placement or a Jacobian of frame '" + frame_name +
                   "' is not finite (values too large for double)");
  py::dict out;
  out["frame"] = frame_name;
  out["R"] = Eigen::Matrix3d(world_T_frame.R);
  out["p"] = Eigen::Vector3d(world_T_frame.p);
  py::list js;
  for (const auto& j : jac) js.append(py::cast(Eigen::MatrixXd(j)));
  out["jacobians"] = js;
  return out;
}

void bind_robot(py::module_& m) {
  py::class_<Robot>(m, "Robot", "A URDF robot: joints, limits, frames (its links) and their kinematics.")
      .def_static("from_urdf", &load_robot_file, py::arg("path"), "Loads a URDF file.")
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const std::string& source) {
            return std::make_unique<Robot>(load_urdf_string(xml, source), source);
          },
          py::arg("xml"), py::arg("source") = "<string>", "Loads a URDF description held in a string.")
      .def_property_readonly(
          "nv", [](const Robot& r) { return r.model.nv(); }, "number of coordinates")
      .def_property_readonly(
          "joint_names", [](const Robot& r) { return r.model.joint_names(); },
          "names of the coordinates, in the order of q")
      .def_property_readonly(
          "frames",
          [](const Robot& r) {
            std::vector<std::string> names;
            for (const auto& l : r.model.links()) names.push_back(l.name);
            return names;
          },
          "frame names (the links)")
      .def_property_readonly("source", [](const Robot& r) { return r.source; })
      .def_property_readonly("position_lower", [](const Robot& r) { return Eigen::VectorXd(r.model.position_lower()); })
      .def_property_readonly("position_upper", [](const Robot& r) { return Eigen::VectorXd(r.model.position_upper()); })
      .def_property_readonly("velocity_limit", [](const Robot& r) { return Eigen::VectorXd(r.model.velocity_limit()); })
      .def_property_readonly("acceleration_limit",
                             [](const Robot& r) { return Eigen::VectorXd(r.model.acceleration_limit()); })
      .def_property_readonly(
          "limits",
          [](const Robot& r) {
            py::dict d;
            d["position_lower"] = Eigen::VectorXd(r.model.position_lower());
            d["position_upper"] = Eigen::VectorXd(r.model.position_upper());
            d["velocity"] = Eigen::VectorXd(r.model.velocity_limit());
            d["acceleration"] = Eigen::VectorXd(r.model.acceleration_limit());
            return d;
          },
          "limits per coordinate (+-inf where none)")
      .def("kinematics", &kinematics, py::arg("frame"), py::arg("q"), py::arg("dq") = py::none(),
           py::arg("ddq") = py::none(), py::arg("dddq") = py::none(), py::arg("ddddq") = py::none(),
           py::arg("order") = 2,
           "Placement of a frame and J, J-dot, ..., J^(order) (6 x nv, rows wx wy wz vx vy vz, world-aligned at the "
           "frame origin): {'frame', 'R', 'p', 'jacobians'}.")
      .def("__repr__", [](const Robot& r) {
        return "<predik.Robot " + r.source + ": " + std::to_string(r.model.nv()) + " coordinates, " +
               std::to_string(r.model.num_frames()) + " frames>";
      });
}

}  // namespace

}  // namespace predik::python

PYBIND11_MODULE(_predik, m) {
  namespace py = pybind11;
  using namespace predik::python;
  m.doc() = "predik: predictive inverse kinematics (compiled part)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileMissing& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const predik::UrdfError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const predik::TargetCsvError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const predik::BvhError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const predik::BvhMapError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  bind_robot(m);
  bind_qp(m);
  m.attr("kMaxDerivativeOrder") = predik::kMaxDerivativeOrder;
  bind_ik(m);
  bind_retarget(m);
}
