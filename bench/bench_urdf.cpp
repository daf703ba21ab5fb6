// URDF loading time against the size of the document: generated chains of
// 1,000 to 100,000 links (one revolute joint in 20, the rest fixed), loaded
// by load_urdf_string (predik's reader and validator, then urdfdom), and
// urdfdom's parseURDF alone on the same text, side by side.
#include <benchmark/benchmark.h>
#include <urdf_parser/urdf_parser.h>

#include <string>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"

namespace {

/// l0 - l1 - ... - l_{n-1}, 1 cm apart along z; joint k is revolute about y
/// when k is a multiple of n / 20, else fixed (the chain of tests/urdf/test_urdf_hostile.cpp).
std::string chain_urdf(std::size_t links) {
  const std::size_t moving_every = links / 20;
  std::string x = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  for (std::size_t l = 0; l < links; ++l) x += "<link name=\"l" + std::to_string(l) + "\"/>\n";
  for (std::size_t l = 1; l < links; ++l) {
    const bool moving = l % moving_every == 0;
    x += "<joint name=\"j" + std::to_string(l) + "\" type=\"" + (moving ? "revolute" : "fixed") +
         "\"><parent link=\"l" + std::to_string(l - 1) + "\"/><child link=\"l" + std::to_string(l) +
         "\"/><origin xyz=\"0 0 0.01\"/>" +
         (moving ? "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>" : "") +
         "</joint>\n";
  }
  return x + "</robot>\n";
}

void BM_urdf_load_chain(benchmark::State& state) {
  const auto links = static_cast<std::size_t>(state.range(0));
  const std::string xml = chain_urdf(links);
  for (auto _ : state) {
    auto tree = predik::load_urdf_string(xml, "chain.urdf");
    benchmark::DoNotOptimize(tree.nv());
  }
  state.counters["links"] = static_cast<double>(links);
  state.counters["MB"] = static_cast<double>(xml.size()) / 1e6;
}
BENCHMARK(BM_urdf_load_chain)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_urdf_urdfdom_parse_chain(benchmark::State& state) {
  const std::string xml = chain_urdf(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto model = urdf::parseURDF(xml);
    benchmark::DoNotOptimize(model.get());
    // urdfdom's links own their children: cut them so that the release does not recurse once per link
    for (auto& entry : model->links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
  }
}
BENCHMARK(BM_urdf_urdfdom_parse_chain)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
