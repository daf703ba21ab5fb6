// The planar experiment of Sec. IV-A/B (include/predik/experiments/planar4.hpp): every
// method keeps |qdot| <= 0.5, the predictive methods' velocity total variation
// is lower than the standard's, the standard's velocities chatter when the
// limits bind, errors stay finite, Newmark and B-splines track after 2 s;
// and r0 = p(q0) of the paper.
#include <doctest/doctest.h>

#include "predik/experiments/planar4.hpp"

using namespace predik;
using namespace predik::planar4;

TEST_CASE("planar4: r0 = p(q0) is about (2.9245, 0.5157)") {
  const auto r0 = tip_position(make_chain(), initial_q());
  CHECK(r0.x() == doctest::Approx(2.9245).epsilon(1e-4));
  CHECK(r0.y() == doctest::Approx(0.5157).epsilon(1e-3));
}

TEST_CASE("planar4: every method respects the velocity limits, predictive methods are smoother") {
  Options o;
  Metrics m[4];
  for (Method method : all_methods) {
    CAPTURE(method_name(method));
    const Run r = run(method, o);
    REQUIRE(r.status == QpStatus::optimal);
    REQUIRE(r.rows.size() == std::size_t(o.steps));
    for (const Row& row : r.rows) {
      REQUIRE(row.e.allFinite());
      REQUIRE(row.q.allFinite());
      REQUIRE(row.ddq.allFinite());
    }
    m[int(method)] = metrics(r);
    CHECK(m[int(method)].max_velocity <= 0.5 + 1e-9);
  }
  const Metrics& standard = m[int(Method::standard)];
  // The limits bind for the standard IK (it saturates), and its velocities chatter there.
  CHECK(standard.max_velocity > 0.5 - 1e-6);
  CHECK(standard.velocity_sign_changes > 20);
  for (Method method : {Method::explicit_step, Method::newmark, Method::bspline}) {
    CAPTURE(method_name(method));
    CHECK(m[int(method)].velocity_tv < standard.velocity_tv);
    CHECK(m[int(method)].velocity_sign_changes < standard.velocity_sign_changes);
    CHECK(m[int(method)].acc_peak < standard.acc_peak);
  }
  // The predictive methods track after 2 s (the standard does as well, the paper says).
  CHECK(m[int(Method::newmark)].max_error_after_2s < 0.05);
  CHECK(m[int(Method::bspline)].max_error_after_2s < 0.05);
}
