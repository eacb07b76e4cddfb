// The command line: frames -> profiles, fits and figures in one call.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>

#include "lattice_shear_cell.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

bool have_matplotlib() {
  return std::filesystem::exists("/usr/bin/python3") &&
         std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

TEST(Cli, FramesToFiguresInOneCommand) {
  ScratchDir dir;
  std::string inputs;
  for (int r = 0; r < 3; ++r) {
    LatticeCell cell;
    cell.phi = 0.58 - 0.03 * r;
    cell.gdot = 5.0 + 20.0 * r;
    cell.shear_stress = 35.0 + 10.0 * r;
    const std::string file = dir.file("run" + std::to_string(r) + ".h5");
    write_lattice_run(file, cell, 2);
    inputs += " '" + file + "'";
  }
  std::ofstream(dir.file("analysis.toml")) << "[analysis]\ncutoff_diameters = 3.0\n[fit]\nbootstrap = 20\n";
  const bool plot = have_matplotlib();
  const std::string out = dir.file("out");
  const std::string command = std::string("'") + DILATANT_ANALYZE + "'" + inputs + " --out '" + out +
                              "' --config '" + dir.file("analysis.toml") + "' --window 0: --threads 2" +
                              (plot ? " --plot" : "") + " > '" + dir.file("log.txt") + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << std::ifstream(dir.file("log.txt")).rdbuf();
  for (const char* f : {"profiles.csv", "profiles.h5", "fits.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  if (plot) {
    EXPECT_GT(std::filesystem::file_size(out + "/phi_I.png"), 10000u);
    EXPECT_GT(std::filesystem::file_size(out + "/mu_I.png"), 10000u);
  }
  // A typo in the config is an error, not a silent default.
  std::ofstream(dir.file("bad.toml")) << "[analysis]\ncutof_diameters = 3.0\n";
  const std::string bad = std::string("'") + DILATANT_ANALYZE + "'" + inputs + " --out '" + out + "-bad' --config '" +
                          dir.file("bad.toml") + "' > /dev/null 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
}

}  // namespace
}  // namespace dilatant::analysis::test
