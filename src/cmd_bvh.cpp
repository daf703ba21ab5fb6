// The 'bvh-demo' and 'bvh-targets' subcommands: a synthetic motion-capture
// clip of a human upper body, and the human-to-robot map applied to a BVH file.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "predik/io/bvh.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/human_clip.hpp"
#include "predik/retarget/target_csv.hpp"

namespace predik::cli {
namespace {

struct BvhDemoArgs {
  std::string out;
  int decimals = 3;
  HumanClipOptions options;
};

void run_bvh_demo(const BvhDemoArgs& a) {
  const HumanClipOptions& o = a.options;
  if (!(o.rate > 0) || !(o.duration > 0) || !(o.height > 0) || !(o.peak_speed > 0) || o.twist_frames < 1 ||
      !(o.noise_deg >= 0) || !(o.noise_pos >= 0) || !(o.stretch >= 0))
    throw Error(
        "bvh-demo: --rate, --duration, --height, --peak-speed must be positive, --twist-frames >= 1, noise and "
        "stretch >= 0");
  if (a.decimals < 1 || a.decimals > 12) throw Error("--decimals: expected 1 to 12");
  const BvhMotion m = human_upper_body_clip(o);
  write_bvh(a.out, m, 1.0, a.decimals);
  std::fprintf(stderr, "predik bvh-demo: %zu frames of %zu channels at %g Hz written to %s\n", m.frame_count(),
               m.channel_count, o.rate, a.out.c_str());
}

struct BvhTargetsArgs {
  std::string bvh, map, urdf, out;
};

void run_bvh_targets(const BvhTargetsArgs& a) {
  const KinematicTree<double> robot = load_urdf_file(a.urdf);
  const BvhTargets t = read_bvh_targets(a.bvh, a.map, robot);
  write_target_csv(a.out, t.motion);
  std::printf("%s", bvh_target_table(t).c_str());
  std::fprintf(stderr, "predik bvh-targets: %zu samples of %zu frames written to %s\n", t.motion.sample_count(),
               t.motion.frame_count(), a.out.c_str());
}

}  // namespace

void add_bvh_commands(Command app) {
  auto d = std::make_shared<BvhDemoArgs>();
  Command demo = app.subcommand(
      "bvh-demo", "Write a seeded synthetic motion-capture clip of a human upper body (BVH, centimetres, 120 Hz)");
  demo.option("--out", d->out, "output BVH file").required();
  demo.option("--height", d->options.height, "body height, m (segment lengths scale with it)").show_default();
  demo.option("--rate", d->options.rate, "frames per second").show_default();
  demo.option("--duration", d->options.duration, "s").show_default();
  demo.option("--peak-speed", d->options.peak_speed, "peak hand speed of the fast swing, m/s").show_default();
  demo.option("--twist", d->options.twist_deg, "wrist twist, deg").show_default();
  demo.option("--twist-frames", d->options.twist_frames, "frames the twist takes").show_default();
  demo.option("--stretch", d->options.stretch, "relative bone stretch at full reach").show_default();
  demo.option("--noise-deg", d->options.noise_deg, "std of every rotation channel, deg").show_default();
  demo.option("--noise-pos", d->options.noise_pos, "std of the root position, m").show_default();
  demo.option("--seed", d->options.seed, "random seed (std::mt19937_64)").show_default();
  demo.option("--decimals", d->decimals, "digits after the point in the file").show_default();
  demo.callback([d] { run_bvh_demo(*d); });

  auto t = std::make_shared<BvhTargetsArgs>();
  Command targets = app.subcommand(
      "bvh-targets", "Map a BVH skeleton motion onto a robot's frames (map file) and write the target-motion CSV");
  targets.option("--bvh", t->bvh, "BVH motion").required();
  targets.option("--map", t->map, "human-to-robot map (JSON, e.g. data/robots/hrp4_upper.map.json)").required();
  targets.option("--urdf", t->urdf, "robot description").required();
  targets.option("--out", t->out, "output target-motion CSV").required();
  targets.callback([t] { run_bvh_targets(*t); });
}

}  // namespace predik::cli
