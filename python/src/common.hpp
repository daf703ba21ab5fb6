#pragma once
// Shared helpers of the Python bindings: numpy arrays in (float64, any order,
// shape-checked with messages that name the argument), the Robot object, and
// the errors that map onto Python exceptions (module.cpp registers them).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "predik/multibody/kinematic_tree.hpp"

namespace predik::python {

namespace py = pybind11;

/// Raised as FileNotFoundError, with the message of the C++ layer.
struct FileMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Raised as ValueError.
struct BadValue : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// "(2, 3)": the shape of an array as numpy prints it.
std::string shape_text(const py::array& a);

/// A float64 array read from any object numpy converts (no copy when `obj` is
/// already a float64 array with positive strides). Throws BadValue naming `name`.
class ArrayIn {
 public:
  ArrayIn(py::handle obj, const std::string& name);
  const py::array_t<double>& array() const { return array_; }
  int ndim() const { return static_cast<int>(array_.ndim()); }
  Eigen::Index rows() const { return array_.ndim() >= 1 ? array_.shape(0) : 1; }
  Eigen::Index cols() const { return array_.ndim() >= 2 ? array_.shape(1) : 1; }
  const std::string& name() const { return name_; }
  std::string shape() const { return shape_text(array_); }

  using VectorMap = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>>;
  using MatrixMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;
  /// The array as a vector of `n` entries (n < 0: any size); a 1-D array is required.
  VectorMap vector(Eigen::Index n = -1, const std::string& expected = "") const;
  /// The array as a rows x cols matrix (-1: any); a 2-D array is required.
  MatrixMap matrix(Eigen::Index rows = -1, Eigen::Index cols = -1, const std::string& expected = "") const;

 private:
  py::array_t<double> array_;
  std::string name_;
};

/// Throws BadValue "name[i] = v is not finite" for the first NaN or infinity.
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& name);

/// A per-coordinate setting: None gives `fallback`, a number is broadcast to
/// every coordinate, an array must have n entries. NaN is refused.
Eigen::VectorXd per_coordinate(py::handle obj, const std::string& name, Eigen::Index n,
                               const Eigen::VectorXd& fallback);

/// A URDF robot: the model, a kinematics workspace for Robot.kinematics(), and where it came from.
struct Robot {
  KinematicTree<double> model;
  KinematicTreeData<double> data;
  std::string source;

  Robot(KinematicTree<double> m, std::string src) : model(std::move(m)), data(model), source(std::move(src)) {}
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  /// frame_index() with the message of `predik kinematics` for an unknown name.
  std::size_t frame(const std::string& name) const;
  /// "the robot has 8 coordinates (a,b,...)": for size errors.
  std::string coordinates_text() const;
};

/// Loads a URDF file; FileMissing when it does not exist, BadValue for a bad description.
std::unique_ptr<Robot> load_robot_file(const std::string& path);

void bind_qp(py::module_& m);
void bind_ik(py::module_& m);
void bind_retarget(py::module_& m);

}  // namespace predik::python
