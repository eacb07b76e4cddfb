// End to end: frame files of synthetic lattice shear cells with known phi, P, tau and
// gdot -> profiles, fits and output files.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <nlohmann/json_fwd.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"
#include "lattice_shear_cell.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

constexpr double phi_c = 0.592, A = 0.127, mu_s = 0.374, I_0 = 0.767, mu_2 = 1.075;

// Runs spanning I = 0.05 .. 0.45, each with phi and mu on the paper's curves.
std::vector<std::string> write_runs(const ScratchDir& dir) {
  std::vector<std::string> files;
  for (int r = 0; r < 5; ++r) {
    const double I = 0.05 + 0.1 * r;
    LatticeCell cell;
    cell.phi = phi_c - A * I;
    cell.shear_stress = cell.pressure * mu_of_I(I, mu_s, mu_2, I_0);
    cell.gdot = I / (cell.diameter * std::sqrt(2500.0 / cell.pressure));
    files.push_back(dir.file("run" + std::to_string(r) + ".h5"));
    write_lattice_run(files.back(), cell, 3);
  }
  return files;
}

TEST(Pipeline, LatticeShearCellsGiveTheirFieldsAndConstants) {
  ScratchDir dir;
  AnalysisConfig config;
  config.inputs = write_runs(dir);
  config.out_dir = dir.file("out");
  config.bootstrap.replicates = 50;
  const AnalysisResult result = analyze(config);
  ASSERT_EQ(result.profiles.size(), 5u);
  for (std::size_t r = 0; r < 5; ++r) {
    const Profile& p = result.profiles[r];
    const double I = 0.05 + 0.1 * static_cast<double>(r);
    EXPECT_EQ(p.series, "run" + std::to_string(r));
    EXPECT_EQ(p.frames, 3u);
    ASSERT_EQ(p.positions(), 30u);
    for (std::size_t k = 0; k < p.positions(); ++k) {
      // Lattice sums at 16 points per layer with only ~3 lattice sites per cutoff: the
      // discreteness errors reach ~0.5 % (see strain_rate_test for the fine-lattice case).
      EXPECT_NEAR(p.values("phi")[k], phi_c - A * I, 2e-3) << r << "/" << k;
      EXPECT_NEAR(p.values("P")[k], 100.0, 0.3) << r << "/" << k;
      EXPECT_NEAR(p.values("mu")[k], mu_of_I(I, mu_s, mu_2, I_0), 3e-3) << r << "/" << k;
      EXPECT_NEAR(p.values("I")[k], I, 1e-2 * I) << r << "/" << k;
      EXPECT_NEAR(p.values("d")[k], 0.8e-3, 1e-12);
      // Forces scaled by 0.99, 1.00, 1.01 over the frames: SE of P = 1/sqrt(3) Pa.
      EXPECT_NEAR(p.standard_error[profile_column_index("P")][k], 100.0 * 0.01 / std::sqrt(3.0), 0.01);
    }
  }
  EXPECT_NEAR(result.phi_fit.phi_c.value, phi_c, 2e-3);
  EXPECT_NEAR(result.phi_fit.A.value, A, 0.01);
  EXPECT_NEAR(result.mu_fit.mu_s.value, mu_s, 0.01);
  EXPECT_EQ(result.reference.source, "fit");

  write_outputs(result, config);
  std::ifstream csv(dir.file("out/profiles.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("series,source,position,x,y,z,frames,phi,phi_se,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 150);
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/profiles.h5")));
  // Every fit carries its status; the lattice's exact points pin every constant.
  std::ifstream json_file(dir.file("out/fits.json"));
  const nlohmann::json fits = nlohmann::json::parse(json_file);
  EXPECT_EQ(fits["phi_I"]["status"], name_of(result.phi_fit.status));
  EXPECT_EQ(fits["mu_I"]["status"], name_of(result.mu_fit.status));
  EXPECT_EQ(fits["phi_I"]["status"], "ok") << fits["phi_I"]["status_reason"];
  EXPECT_FALSE(fits["mu_I"].contains("ok"));
  EXPECT_EQ(fits["mu_I"]["data_I_range"].size(), 2u);
  // The fits file can serve as a reference for another analysis.
  const ReferenceConstants ref = read_reference_fits(dir.file("out/fits.json"));
  EXPECT_DOUBLE_EQ(ref.phi_c, result.phi_fit.phi_c.value);
  EXPECT_DOUBLE_EQ(ref.mu_s, result.mu_fit.mu_s.value);
  EXPECT_THROW(write_outputs(result, config), std::runtime_error);  // no silent overwrite
}

TEST(Pipeline, WindowAndReferenceClassification) {
  ScratchDir dir;
  LatticeCell cell;
  cell.shear_stress = 20.0;  // mu = 0.2, below any reasonable mu_s
  const std::string file = dir.file("frames.h5");
  write_lattice_run(file, cell, 4);
  std::ofstream(dir.file("ref.json")) << "{\"phi_c\": 0.6, \"A\": 0.1, \"mu_s\": 0.3, \"mu_2\": 1.0, \"I_0\": 0.5}";
  AnalysisConfig config;
  config.inputs = {file};
  config.window = FrameWindow::parse("1:-1");
  config.reference_fits = dir.file("ref.json");
  config.bootstrap.replicates = 10;
  const AnalysisResult result = analyze(config);
  const Profile& p = result.profiles.front();
  EXPECT_EQ(p.frames, 2u);
  EXPECT_EQ(p.first_step, 1000);
  EXPECT_EQ(p.last_step, 2000);
  EXPECT_EQ(p.series, default_label(file));
  for (int below : p.below_mu_s) EXPECT_EQ(below, 1);
  EXPECT_DOUBLE_EQ(result.reference.mu_s, 0.3);
}

TEST(Pipeline, FrameWindowResolves) {
  EXPECT_EQ(FrameWindow::parse(":").resolve(10), (std::pair<std::size_t, std::size_t>{0, 10}));
  EXPECT_EQ(FrameWindow::parse("-3:").resolve(10), (std::pair<std::size_t, std::size_t>{7, 10}));
  EXPECT_EQ(FrameWindow::parse("2:5").resolve(10), (std::pair<std::size_t, std::size_t>{2, 5}));
  EXPECT_EQ(FrameWindow::parse("8:20").resolve(10), (std::pair<std::size_t, std::size_t>{8, 10}));
  EXPECT_THROW(FrameWindow::parse("3"), std::invalid_argument);
}

}  // namespace
}  // namespace dilatant::analysis::test
