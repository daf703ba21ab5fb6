// `predik planar4`: the planar experiment of Sec. IV-A/B (see predik/experiments/planar4.hpp),
// CSV per method, gnuplot figures in the layout of Figs. 5-8, metrics.md, and a
// parameter study / ablation / future-Jacobian accuracy (--study DIR).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "predik/experiments/planar4.hpp"

namespace predik::cli {
namespace {

namespace fs = std::filesystem;
using namespace predik::planar4;

struct Args {
  std::string method;
  bool all = false;
  std::string out = "planar4_out";
  std::string study;
  Options o;
};

void ensure_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw Error("planar4: cannot create output directory '" + dir + "'");
}

std::ofstream open_out(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw Error("planar4: cannot write '" + path + "'");
  return f;
}

bool have_gnuplot() {
  static const bool ok = std::system("gnuplot --version > /dev/null 2>&1") == 0;
  return ok;
}

/// Runs gnuplot on `script` (written next to the figure); warns when gnuplot is missing or fails.
void run_gnuplot(const std::string& script) {
  if (!have_gnuplot()) {
    std::fprintf(stderr, "predik planar4: warning: gnuplot not found, wrote %s but no PNG\n", script.c_str());
    return;
  }
  const std::string cmd = "gnuplot '" + script + "'";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "predik planar4: warning: gnuplot failed on %s\n", script.c_str());
}

void write_csv(const Run& r, const std::string& path) {
  auto f = open_out(path);
  f << "t,ex,ey,q1,q2,q3,q4,dq1,dq2,dq3,dq4,ddq1,ddq2,ddq3,ddq4\n";
  for (const Row& row : r.rows) {
    f << fmt::format("{:.3f},{:.10g},{:.10g}", row.t, row.e.x(), row.e.y());
    for (int i = 0; i < 4; ++i) f << fmt::format(",{:.10g}", row.q[i]);
    for (int i = 0; i < 4; ++i) f << fmt::format(",{:.10g}", row.dq[i]);
    for (int i = 0; i < 4; ++i) f << fmt::format(",{:.10g}", row.ddq[i]);
    f << "\n";
  }
}

std::string title_of(Method m) {
  switch (m) {
    case Method::standard:
      return "standard IK (Eq. 1-2)";
    case Method::explicit_step:
      return "explicit next-step IK (baseline [10])";
    case Method::newmark:
      return "predictive IK, Newmark-beta";
    case Method::bspline:
      return "predictive IK, cubic B-spline (N_B = 5, N = 8)";
  }
  return "";
}

/// Figs. 5-8 layout: tracking error, joint velocities, joint accelerations against time.
void plot_method(const std::string& dir, Method m, const Options& o) {
  const std::string name = method_name(m);
  const std::string script = dir + "/" + name + ".gp";
  auto f = open_out(script);
  f << "set terminal pngcairo size 1500,420 font 'Sans,10'\n"
    << "set output '" << dir << "/" << name << ".png'\n"
    << "set datafile separator ','\n"
    << "set key top right box opaque\n"
    << "set grid\n"
    << "set multiplot layout 1,3 title '" << title_of(m)
    << fmt::format(" (K = {:g}, lambda = {:g}, Q_qdot = {:g} I, Q_qddot = {:g} I)' font 'Sans,12'\n", o.K, o.lambda,
                   o.w_vel, m == Method::standard ? 0.0 : o.w_acc)
    << "set xlabel 'time t (s)'\n"
    << "set title 'tracking error e = r - p'\nset ylabel 'error (m)'\n"
    << "plot '" << dir << "/" << name
    << ".csv' every ::1 using 1:2 with lines lw 2 title 'e_x', '' every ::1 using 1:3 with lines lw 2 title 'e_y'\n"
    << "set title 'joint velocities (limit +-" << o.velocity_limit << " rad/s dashed)'\nset ylabel 'velocity (rad/s)'\n"
    << fmt::format("set yrange [-{0}:{0}]\n", 1.25 * o.velocity_limit)
    << fmt::format("plot {0} with lines dt 2 lc 'black' notitle, -{0} with lines dt 2 lc 'black' notitle",
                   o.velocity_limit);
  for (int i = 0; i < 4; ++i)
    f << ", '" << dir << "/" << name << ".csv' every ::1 using 1:" << 8 + i << " with lines lw 1.5 title 'dq" << i + 1
      << "'";
  f << "\nset autoscale y\n"
    << "set title 'joint accelerations'\nset ylabel 'acceleration (rad/s^2)'\nplot ";
  for (int i = 0; i < 4; ++i)
    f << (i ? ", " : "") << "'" << dir << "/" << name << ".csv' every ::1 using 1:" << 12 + i
      << " with lines lw 1.5 title 'ddq" << i + 1 << "'";
  f << "\nunset multiplot\n";
  f.close();
  run_gnuplot(script);
}

void plot_comparison(const std::string& dir, const std::vector<Method>& methods) {
  const std::string script = dir + "/comparison.gp";
  auto f = open_out(script);
  f << "set terminal pngcairo size 1500,420 font 'Sans,10'\n"
    << "set output '" << dir << "/comparison.png'\n"
    << "set datafile separator ','\nset grid\nset key top left box opaque\nset xlabel 'time t (s)'\n"
    << "set multiplot layout 1,3 title 'planar 4-DoF arm: all methods' font 'Sans,12'\n"
    << "set title 'tracking error norm |e|'\nset ylabel '|e| (m)'\nset logscale y\nset format y '10^{%L}'\nplot ";
  for (std::size_t k = 0; k < methods.size(); ++k)
    f << (k ? ", " : "") << "'" << dir << "/" << method_name(methods[k])
      << ".csv' every ::1 using 1:(sqrt($2**2+$3**2)+1e-9) with lines lw 1.5 title '" << method_name(methods[k]) << "'";
  f << "\nset title 'velocity of joint 2'\nset ylabel 'dq2 (rad/s)'\nunset logscale y\nset format y '%g'\nplot ";
  for (std::size_t k = 0; k < methods.size(); ++k)
    f << (k ? ", " : "") << "'" << dir << "/" << method_name(methods[k])
      << ".csv' every ::1 using 1:9 with lines lw 1.5 title '" << method_name(methods[k]) << "'";
  f << "\nmax2(a,b) = (a > b ? a : b)\namax(a,b,c,d) = max2(max2(abs(a),abs(b)),max2(abs(c),abs(d)))\n"
    << "set title 'largest joint acceleration max_i |ddq_i|'\nset ylabel 'max_i |ddq_i| (rad/s^2)'\nset logscale "
       "y\nset format y '10^{%L}'\nplot ";
  for (std::size_t k = 0; k < methods.size(); ++k)
    f << (k ? ", " : "") << "'" << dir << "/" << method_name(methods[k])
      << ".csv' every ::1 using 1:(amax($12,$13,$14,$15)+1e-6) with lines lw 1.5 title '" << method_name(methods[k])
      << "'";
  f << "\nunset multiplot\n";
  f.close();
  run_gnuplot(script);
}

std::string metrics_header() {
  return "| method | max \\|e\\| for t >= 2 s (m) | max \\|e\\| for 2 s <= t <= 3.9 s (m) | max \\|e\\| (m) | TV of "
         "qdot (rad/s) | sign changes of dqdot | RMS qddot (rad/s^2) | peak \\|qddot\\| (rad/s^2) | RMS jerk "
         "(rad/s^3) | peak \\|jerk\\| (rad/s^3) | max \\|qdot\\| (rad/s) | median step (us) | status |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string metrics_row(const std::string& label, const Run& r, const Metrics& m) {
  std::string status(to_string(r.status));
  if (r.failed_step >= 0) status += fmt::format(" at step {}", r.failed_step);
  return fmt::format(
      "| {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {:.6f} | {:.1f} | {} |\n",
      label, m.max_error_after_2s, m.max_error_mid, m.max_error, m.velocity_tv, m.velocity_sign_changes, m.acc_rms,
      m.acc_peak, m.jerk_rms, m.jerk_peak, m.max_velocity, m.median_step_us, status);
}

void run_main(const Args& a) {
  std::vector<Method> methods;
  if (a.all) {
    methods.assign(std::begin(all_methods), std::end(all_methods));
  } else {
    const auto m = parse_method(a.method);
    if (!m) throw Error("planar4: unknown --method '" + a.method + "' (standard, explicit, newmark, bspline)");
    methods.push_back(*m);
  }
  ensure_dir(a.out);
  std::string md = "# planar4 metrics\n\n";
  md += fmt::format(
      "Parameters (defaults unless overridden): K = {:g}, lambda = {:g}, Q_qdot = {:g} I, Q_qddot = {:g} I, "
      "Q_qdddot = {:g} I, jerk limit {:g} rad/s^3, beta = {:g}, gamma = {:g}, N_B = 5, h = {:g} s, N = 8, dt = {:g} s, "
      "{} steps.\n\n",
      a.o.K, a.o.lambda, a.o.w_vel, a.o.w_acc, a.o.w_jerk, a.o.jerk_limit, a.o.beta, a.o.gamma, a.o.h, a.o.dt,
      a.o.steps);
  md += metrics_header();
  std::string failures;
  for (Method m : methods) {
    const Run r = run(m, a.o);
    const Metrics mt = metrics(r);
    if (r.status != QpStatus::optimal)
      failures += fmt::format("{}{}: {} at step {}", failures.empty() ? "" : "; ", method_name(m), to_string(r.status),
                              r.failed_step);
    const std::string csv = a.out + "/" + method_name(m) + ".csv";
    write_csv(r, csv);
    plot_method(a.out, m, a.o);
    md += metrics_row(method_name(m), r, mt);
    std::printf(
        "%-9s max|e|(t>=2s) = %.4g m, TV(qdot) = %.4g, RMS qddot = %.4g, peak |qddot| = %.4g, RMS jerk = %.4g, peak "
        "|jerk| = %.4g, max|qdot| = %.6f, median step = %.1f us%s\n",
        method_name(m), mt.max_error_after_2s, mt.velocity_tv, mt.acc_rms, mt.acc_peak, mt.jerk_rms, mt.jerk_peak,
        mt.max_velocity, mt.median_step_us,
        r.status == QpStatus::optimal ? "" : (" [" + std::string(to_string(r.status)) + "]").c_str());
  }
  if (methods.size() > 1) plot_comparison(a.out, methods);
  md +=
      "\nMetrics: |e| = |r(t_{k+1}) - p(q_{k+1})|; TV = sum_k sum_i |qdot_{k+1,i} - qdot_{k,i}| with qdot_0 = 0; "
      "sign changes count k, i where qdot_{k+1,i} - qdot_{k,i} changes sign (chattering); RMS over all rows and "
      "joints; "
      "step time = one ik.step() (kinematics, assembly, solve) on this machine.\n";
  auto f = open_out(a.out + "/metrics.md");
  f << md;
  f.close();
  if (!failures.empty()) throw Error("planar4: a solve failed: " + failures + " (outputs written to " + a.out + ")");
}

/// K x Q_qddot study for every method, the Jacobian-prediction x integration ablation,
/// and the accuracy of the future Jacobian along the Newmark and B-spline trajectories.
void run_study(const Args& a) {
  const std::string dir = a.study;
  ensure_dir(dir);
  // 1. Parameter study.
  const double Ks[] = {5, 10, 20, 50, 100};
  const double Ws[] = {1e-5, 1e-4, 1e-3};
  {
    auto csv = open_out(dir + "/study.csv");
    csv << "method,K,w_acc,max_err_after_2s,max_err_2_to_3.9s,velocity_tv,acc_rms,acc_peak,max_velocity,status\n";
    std::string md =
        "| method | K | Q_qddot | max \\|e\\| t>=2 s (m) | max \\|e\\| 2-3.9 s (m) | TV qdot | RMS qddot | peak "
        "\\|qddot\\| | max \\|qdot\\| | status |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (Method m : all_methods)
      for (double K : Ks)
        for (double w : Ws) {
          if (m == Method::standard && w != Ws[0]) continue;  // the standard IK has no Q_qddot
          Options o = a.o;
          o.K = K;
          o.w_acc = w;
          const Run r = run(m, o);
          const Metrics mt = metrics(r);
          std::string status(to_string(r.status));
          if (r.failed_step >= 0) status += fmt::format(" at step {}", r.failed_step);
          {
            std::ofstream dat(fmt::format("{}/study_{}_{:g}.dat", dir, method_name(m), w),
                              K == Ks[0] ? std::ios::trunc : std::ios::app);
            dat << fmt::format("{:g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", K, mt.max_error_after_2s, mt.velocity_tv,
                               mt.acc_rms, mt.acc_peak, mt.max_error_mid);
          }
          csv << fmt::format("{},{:g},{:g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.9f},{}\n", method_name(m), K, w,
                             mt.max_error_after_2s, mt.max_error_mid, mt.velocity_tv, mt.acc_rms, mt.acc_peak,
                             mt.max_velocity, status);
          md += fmt::format("| {} | {:g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {:.6f} | {} |\n",
                            method_name(m), K, m == Method::standard ? std::string("-") : fmt::format("{:g}", w),
                            mt.max_error_after_2s, mt.max_error_mid, mt.velocity_tv, mt.acc_rms, mt.acc_peak,
                            mt.max_velocity, status);
        }
    auto f = open_out(dir + "/study.md");
    f << md;
    const std::string script = dir + "/study.gp";
    auto g = open_out(script);
    g << "set terminal pngcairo size 1500,520 font 'Sans,10'\nset output '" << dir << "/study.png'\n"
      << "set datafile separator whitespace\nset grid\nset logscale xy\nset format y '10^{%L}'\nset key outside "
         "right\nset xlabel 'gain K (1/s)'\n"
      << "set multiplot layout 1,2 title 'parameter study: K x Q_qddot (planar arm)' font 'Sans,12'\n"
      << "set title 'max tracking error for t >= 2 s'\nset ylabel 'max |e| (m)'\nplot ";
    auto series = [&](int col) {
      bool first = true;
      std::string s;
      for (Method m : all_methods)
        for (double w : Ws) {
          if (m == Method::standard && w != Ws[0]) continue;
          const std::string label =
              m == Method::standard ? std::string("standard") : fmt::format("{} Q_qddot={:g}", method_name(m), w);
          const std::string file = fmt::format("{}/study_{}_{:g}.dat", dir, method_name(m), w);
          s += fmt::format("{}'{}' using 1:{} with linespoints lw 1.5 title '{}'", first ? "" : ", ", file, col, label);
          first = false;
        }
      return s;
    };
    g << series(2) << "\nset title 'total variation of joint velocities'\nset ylabel 'TV qdot (rad/s)'\nplot "
      << series(3) << "\nunset multiplot\n";
    g.close();
    run_gnuplot(script);
  }
  // 2. Ablation: Jacobian prediction x integration at the defaults.
  {
    std::string md = metrics_header();
    const std::pair<JacobianPrediction, const char*> preds[] = {{JacobianPrediction::frozen, "frozen"},
                                                                {JacobianPrediction::first_order, "first order"},
                                                                {JacobianPrediction::second_order, "second order"}};
    for (Method m : {Method::explicit_step, Method::newmark})
      for (const auto& [p, label] : preds) {
        Options o = a.o;
        o.jacobian = p;
        const Run r = run(m, o);
        md += metrics_row(fmt::format("{}, J {}", method_name(m), label), r, metrics(r));
      }
    auto f = open_out(dir + "/ablation.md");
    f << md;
  }
  // 3. Future Jacobian accuracy |J_hat(tau) - J(q(t + tau))| along the planar trajectories.
  {
    Options o = a.o;
    const Chain chain = make_chain(o.velocity_limit);
    Chain::Data d0(chain), d1(chain);
    const auto tip = chain.frame_index("tip");
    auto csv = open_out(dir + "/jacobian_accuracy.csv");
    csv << "tau,run,frozen_median,first_median,second_median,frozen_max,first_max,second_max\n";
    const JacobianPrediction ps[] = {JacobianPrediction::frozen, JacobianPrediction::first_order,
                                     JacobianPrediction::second_order};
    for (Method m : {Method::newmark, Method::bspline}) {
      const Run r = run(m, o);
      // Start instants every 0.05 s along the 4 s run; prediction times tau = j dt up to 0.4 s.
      for (int j = 1; j <= 80; ++j) {
        std::vector<double> err[3];
        for (std::size_t k0 = 0; k0 + std::size_t(j) < r.rows.size(); k0 += 10) {
          const Row& a0 = r.rows[k0];
          const Row& a1 = r.rows[k0 + std::size_t(j)];
          forward_kinematics(chain, d0, a0.q, a0.dq, a0.ddq);
          std::array<Chain::Jacobian, 3> J0;
          frame_jacobians<2>(chain, d0, tip, J0);
          forward_kinematics(chain, d1, a1.q);
          std::array<Chain::Jacobian, 1> J1;
          frame_jacobians<0>(chain, d1, tip, J1);
          for (int p = 0; p < 3; ++p) {
            Chain::Jacobian Jh;
            predict_jacobian(ps[p], a1.t - a0.t, J0[0], J0[1], J0[2], Jh);
            err[p].push_back((Jh - J1[0]).norm());
          }
        }
        if (err[0].empty()) continue;
        double med[3], mx[3];
        for (int p = 0; p < 3; ++p) {
          auto v = err[p];
          std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
          med[p] = v[v.size() / 2];
          mx[p] = *std::max_element(v.begin(), v.end());
        }
        csv << fmt::format("{:.4f},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n", j * o.dt, method_name(m), med[0],
                           med[1], med[2], mx[0], mx[1], mx[2]);
      }
    }
    csv.close();
    const std::string script = dir + "/jacobian_accuracy.gp";
    auto g = open_out(script);
    const std::string f = dir + "/jacobian_accuracy.csv";
    g << "set terminal pngcairo size 1400,520 font 'Sans,10'\nset output '" << dir << "/jacobian_accuracy.png'\n"
      << "set datafile separator ','\nset grid\nset logscale xy\nset key bottom right box opaque\n"
      << "set xlabel 'prediction time tau (s)'\nset ylabel '|Jhat(tau) - J(q(t+tau))|_F (Frobenius)' noenhanced\nset "
         "format y '10^{%L}'\n"
      << "set multiplot layout 1,2 title 'future Jacobian (Eq. 7) against the Jacobian actually reached, planar arm, "
         "start times every 0.05 s' font 'Sans,12'\n";
    for (const char* runname : {"newmark", "bspline"}) {
      g << "set title 'along the " << runname << " run: median (solid) and max (dashed) over start times'\nplot ";
      const char* names[3] = {"frozen", "first order", "second order"};
      for (int p = 0; p < 3; ++p) {
        g << (p ? ", " : "") << "'" << f << "' using 1:(strcol(2) eq '" << runname << "' ? $" << 3 + p
          << " : NaN) with linespoints lc " << p + 1 << " pt 7 ps 0.5 title '" << names[p]
          << " (median)', '' using 1:(strcol(2) eq '" << runname << "' ? $" << 6 + p << " : NaN) with lines dt 2 lc "
          << p + 1 << " title '" << names[p] << " (max)'";
      }
      g << ", '' using 1:(strcol(2) eq '" << runname
        << "' ? 2*$1 : NaN) with lines lc 'gray' dt 3 title 'slope 1', '' using 1:(strcol(2) eq '" << runname
        << "' ? 2*$1**2 : NaN) with lines lc 'gray' dt 4 title 'slope 2', '' using 1:(strcol(2) eq '" << runname
        << "' ? 2*$1**3 : NaN) with lines lc 'gray' dt 5 title 'slope 3'\n";
    }
    g << "unset multiplot\n";
    g.close();
    run_gnuplot(script);
  }
  std::printf("wrote %s/study.{csv,md,png}, %s/ablation.md, %s/jacobian_accuracy.{csv,png}\n", dir.c_str(), dir.c_str(),
              dir.c_str());
}

}  // namespace

void add_planar4_command(Command app) {
  auto args = std::make_shared<Args>();
  Command sub = app.subcommand("planar4", "the planar 4-DoF experiment of Sec. IV-A/B (CSV, figures, metrics)");
  Option method = sub.option("--method", args->method, "standard | explicit | newmark | bspline");
  Option all = sub.flag("--all", args->all, "run every method and write the comparison figure");
  method.excludes(all);
  sub.option("--out", args->out, "output directory (default planar4_out)");
  sub.option("--study", args->study, "write the K x Q_qddot study, the ablation and the Jacobian accuracy to DIR");
  sub.option("--K", args->o.K, "error gain K (1/s), default 10");
  sub.option("--lambda", args->o.lambda, "slack weight lambda, default 1000");
  sub.option("--w-vel", args->o.w_vel, "Q_qdot = w I, default 1e-3");
  sub.option("--w-acc", args->o.w_acc, "Q_qddot = w I, default 1e-4");
  sub.option("--w-jerk", args->o.w_jerk, "Q_qdddot = w I (jerk weight; not for the standard method), default 0");
  sub.option("--jerk-limit", args->o.jerk_limit, "joint jerk limit at every predicted instant (rad/s^3), default none");
  sub.option("--beta", args->o.beta, "Newmark beta, default 1/2");
  sub.option("--gamma", args->o.gamma, "Newmark gamma, default 11/12");
  sub.callback([args] {
    const Args& a = *args;
    // stated ranges: wide enough for any study, narrow enough that the QPs stay representable
    auto in_range = [](double v, const char* name, double lo, double hi, bool open_lo) {
      if (!(open_lo ? v > lo : v >= lo) || !(v <= hi))
        throw Error(fmt::format("planar4: {} {:g}: must be in {}{:g}, {:g}]", name, v, open_lo ? "(" : "[", lo, hi));
    };
    in_range(a.o.lambda, "--lambda", 0, 1e9, true);
    in_range(a.o.K, "--K", 0, 1e4, false);
    in_range(a.o.w_vel, "--w-vel", 0, 1e6, false);
    in_range(a.o.w_acc, "--w-acc", 0, 1e6, false);
    in_range(a.o.w_jerk, "--w-jerk", 0, 1e6, false);
    if (!(a.o.jerk_limit > 0))
      throw Error("planar4: --jerk-limit " + fmt::format("{:g}", a.o.jerk_limit) + ": must be > 0");
    in_range(a.o.beta, "--beta", 0, 10, false);
    in_range(a.o.gamma, "--gamma", 0, 10, true);
    if (!a.study.empty()) {
      run_study(a);
      if (a.method.empty() && !a.all) return;
    }
    if (a.method.empty() && !a.all) throw Error("planar4: give --method METHOD, --all or --study DIR");
    run_main(a);
  });
}

}  // namespace predik::cli
