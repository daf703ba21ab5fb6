// libFuzzer target: the target-motion CSV reader and the resampling. A
// rejected file must be a TargetCsvError; an accepted motion resampled on a
// coarse grid (at most 64 steps) must give finite samples and velocities.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "predik/retarget/resample.hpp"
#include "predik/retarget/target_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  predik::TargetMotion m;
  try {
    m = predik::parse_target_csv(in, "fuzz.csv", nullptr);
  } catch (const predik::TargetCsvError&) {
    return 0;
  }
  if (m.t.size() < 2 || m.poses.size() != m.t.size()) std::abort();
  const double span = m.t.back() - m.t.front();
  if (!(span > 0) || !std::isfinite(span)) std::abort();
  const predik::ResampledMotion r = predik::resample(m, span / 63.5);
  for (const auto& row : r.samples)
    for (const auto& s : row)
      if (!s.p.allFinite() || !s.v.allFinite() || !s.q.coeffs().allFinite() || !s.omega.allFinite()) std::abort();
  return 0;
}
