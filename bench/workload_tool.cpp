// dilatant-bench-workload: prepares the cached steady states of dilatant_bench's
// BM_Scenario benchmarks ahead of a run, and exports them for LIGGGHTS.
//
//   dilatant-bench-workload prepare [NAME...] [--threads N]   # default: every workload
//   dilatant-bench-workload export NAME DATA [--stl FILE]     # LIGGGHTS data file (+ walls as STL)
//   dilatant-bench-workload box-insertion DATA                # box_planar before settling
//   dilatant-bench-workload info NAME                         # particles, box, walls, origin
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/scenarios/scenario.hpp"
#include "dilatant/version.hpp"
#include "workloads.hpp"

namespace {

void print_info(const dilatant::bench::Workload& w) {
  const auto& d = w.setup.domain;
  std::printf("workload %s: %zu particles, %s state (%s)\n", w.name.c_str(), w.setup.particles.size(),
              w.origin.c_str(), w.cache_path.c_str());
  std::printf("box %.17g %.17g  %.17g %.17g  %.17g %.17g  periodic %d %d %d\n", d.lo.x, d.hi.x, d.lo.y, d.hi.y,
              d.lo.z, d.hi.z, d.periodic[0], d.periodic[1], d.periodic[2]);
  std::printf("gravity %.17g %.17g %.17g\n", w.setup.gravity.x, w.setup.gravity.y, w.setup.gravity.z);
  for (const auto& wall : w.setup.walls)
    std::printf("wall shape %d origin %.17g %.17g %.17g normal %g %g %g velocity %g %g %g\n",
                static_cast<int>(wall.shape), wall.origin.x, wall.origin.y, wall.origin.z, wall.normal.x,
                wall.normal.y, wall.normal.z, wall.velocity.x, wall.velocity.y, wall.velocity.z);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"prepare and export the cached workloads of dilatant_bench (bench/README.md)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", dilatant::version_line("dilatant-bench-workload"));
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> names;
  auto* prepare = app.add_subcommand("prepare", "prepare (or check) the cached states");
  prepare->add_option("names", names, "workloads (default: all)");
  prepare->add_option("--threads", threads, "threads for preparing")->capture_default_str();
  std::string name, data, stl;
  auto* exp = app.add_subcommand("export", "write a workload's state as a LIGGGHTS data file");
  exp->add_option("name", name)->required();
  exp->add_option("data", data)->required();
  exp->add_option("--stl", stl, "also write its walls as an ASCII STL (mesh/surface)");
  exp->add_option("--threads", threads, "threads if it must be prepared first")->capture_default_str();
  auto* ins = app.add_subcommand("box-insertion", "write box_planar's inserted bed (before settling)");
  ins->add_option("data", data)->required();
  auto* info = app.add_subcommand("info", "print a workload's box and walls");
  info->add_option("name", name)->required();
  CLI11_PARSE(app, argc, argv);

  try {
    using namespace dilatant::bench;
    if (*prepare) {
      if (names.empty()) names = workload_names();
      for (const std::string& n : names) print_info(load_or_prepare(n, threads));
    } else if (*exp) {
      const Workload w = load_or_prepare(name, threads);
      export_workload(w, data, stl);
      print_info(w);
      std::printf("wrote %s%s%s\n", data.c_str(), stl.empty() ? "" : " and ", stl.c_str());
    } else if (*ins) {
      export_box_insertion(data);
      std::printf("wrote %s\n", data.c_str());
    } else if (*info) {
      print_info(load_or_prepare(name, threads));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dilatant-bench-workload: %s\n", e.what());
    return 1;
  }
  return 0;
}
