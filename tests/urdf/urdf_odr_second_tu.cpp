// Second translation unit of test_urdf_load: including urdf.hpp here as well
// makes the link fail if the header defines a non-inline function or variable.
#include "predik/multibody/urdf.hpp"

namespace predik_test {
std::size_t links_from_second_tu(const std::string& xml) {
  return predik::load_urdf_string(xml, "tu2.urdf").links().size();
}
}  // namespace predik_test
