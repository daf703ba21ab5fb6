// Second translation unit of test_retarget_io: includes every retarget header
// again, so a non-inline definition in them fails to link (ODR check).
#include <sstream>
#include <string>

#include "predik/retarget/retarget.hpp"

std::string retarget_second_tu_roundtrip(const predik::TargetMotion& m) {
  std::ostringstream out;
  predik::write_target_csv(out, m);
  return out.str() + predik::to_string(predik::parse_retarget_method("bspline"));
}
