// libFuzzer target: the BVH reader and the skeleton's forward kinematics. A
// rejected file must be a BvhError; an accepted skeleton must give finite
// world poses at rest and at its first and last frames.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "predik/io/bvh.hpp"

namespace {

void check_finite(const std::vector<predik::BvhPose>& poses) {
  for (const auto& p : poses)
    if (!p.R.allFinite() || !p.p.allFinite()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  predik::BvhMotion m;
  try {
    m = predik::parse_bvh(text, "fuzz.bvh");
  } catch (const predik::BvhError&) {
    return 0;
  }
  if (m.joint_count() == 0 || !(m.frame_time > 0) || !std::isfinite(m.frame_time)) std::abort();
  if (static_cast<std::size_t>(m.frames.cols()) != m.channel_count) std::abort();
  check_finite(predik::bvh_rest_pose(m));
  if (m.frame_count() > 0) {
    check_finite(predik::bvh_forward_kinematics(m, 0));
    check_finite(predik::bvh_forward_kinematics(m, m.frame_count() - 1));
  }
  return 0;
}
