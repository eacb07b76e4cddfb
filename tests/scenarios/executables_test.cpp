// Each executable end to end on a tiny case: it runs, writes frames the analysis
// reads, and its geometry behaves (wall pressure, hopper count, dump round trip).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

// Column `name` of series.csv, row by row.
std::vector<double> series_column(const std::string& path, const std::string& name, std::vector<double>* time) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::size_t col = 0, k = 0;
  bool found = false;
  std::istringstream header(line);
  for (std::string h; std::getline(header, h, ','); ++k)
    if (h == name) col = k, found = true;
  EXPECT_TRUE(found) << name << " not in " << line;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string v;
    for (std::size_t c = 0; std::getline(row, v, ','); ++c) {
      if (c == 0 && time) time->push_back(std::stod(v));
      if (c == col) out.push_back(std::stod(v));
    }
  }
  return out;
}

// The frame file is complete and holds what the analysis stage needs.
void expect_valid_frames(const std::string& path, const std::string& scenario, std::size_t particles,
                         std::size_t frames) {
  const io::FrameReader r(path);
  EXPECT_EQ(r.metadata().scenario, scenario);
  EXPECT_NE(r.metadata().config.find("[material]"), std::string::npos);
  EXPECT_EQ(r.metadata().domain.density, 2500);
  EXPECT_EQ(r.metadata().domain.mean_diameter, 0.8e-3);
  ASSERT_EQ(r.steps().size(), frames);
  const io::Frame f = r.read(r.steps().back());
  EXPECT_EQ(f.particle_count(), particles);
  EXPECT_GT(f.contact_count(), 0u);
  for (std::size_t k = 1; k < f.id.size(); ++k) ASSERT_LT(f.id[k - 1], f.id[k]);  // id order
}

TEST(Executables, ShearCellSmokeAndWallPressureSettlesToPw) {
  ScratchDir dir;
  // 60 ms of a 4 x 4 mm cell of 500 particles: the top wall finds its height within
  // about 10 ms (damping time 1 ms). The wall pressure fluctuates by tens of per cent
  // from one 2 ms window to the next (some 25 particles touch the wall), so its mean
  // over the last 40 ms is compared with Pw to 10 %.
  const Result r = run(dir, "dilatant-shear-cell",
                       "--out " + (dir / "out") +
                           " --set particles.count=500 --set shear_cell.length_x=4e-3 --set shear_cell.length_y=4e-3"
                           " --duration 0.06 --frame-every 0.01 --set run.series_every=0.002 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid_frames(dir / "out/frames.h5", "shear_cell", 500, 7);
  std::vector<double> t;
  const std::vector<double> p = series_column(dir / "out/series.csv", "top_pressure", &t);
  double sum = 0, n = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (t[k] > 0.02 + 1e-9) sum += p[k], n += 1;
  ASSERT_GT(n, 10);
  EXPECT_NEAR(sum / n, 300.0, 30.0);
  // The per-slab profiles (8 slabs between the walls): a sheared bed's phi lies between
  // loose random packing and close packing in the middle slabs (a few hundred particles
  // per slab, fluctuations of about 0.01), and vx grows from the fixed to the moving wall
  // (the linear start at Vw = 1.5 m/s: about 1.3 m/s between the end slabs).
  const std::vector<double> phi = series_column(dir / "out/series.csv", "phi_slab_3", nullptr);
  const std::vector<double> v0 = series_column(dir / "out/series.csv", "vx_slab_0", nullptr);
  const std::vector<double> v7 = series_column(dir / "out/series.csv", "vx_slab_7", nullptr);
  ASSERT_EQ(phi.size(), p.size());
  EXPECT_GT(phi.back(), 0.5);
  EXPECT_LT(phi.back(), 0.66);
  EXPECT_GT(v7.back() - v0.back(), 0.5);
}

TEST(Executables, ShearCellGravityHertzSmoke) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-shear-cell-gravity",
                       "--out " + (dir / "out") + " " + small_cell("shear_cell_gravity") +
                           " --set contact.model=hertz --steps 2000 --frame-every 0.001");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid_frames(dir / "out/frames.h5", "shear_cell_gravity", 400, 3);
  EXPECT_NE(io::FrameReader(dir / "out/frames.h5").metadata().config.find("model = 'hertz'"), std::string::npos);
}

// The first frame (step 0) shows the start the key asks for: free particles at rest, or
// on the linear profile (vx = Vw at the top wall, 0 at the bottom: slope Vw / height).
TEST(Executables, ShearCellGravityStartsAtRestOrOnTheLinearProfile) {
  for (const std::string start : {"rest", "linear"}) {
    ScratchDir dir;
    const Result r = run(dir, "dilatant-shear-cell-gravity",
                         "--out " + (dir / "out") + " " + small_cell("shear_cell_gravity") +
                             " --set shear_cell_gravity.initial_velocity=" + start + " --steps 1 --frame-every 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const io::FrameReader fr(dir / "out/frames.h5");
    const io::Frame f = fr.read(fr.steps().front());
    double vmax = 0, sxz = 0, szz = 0, zmean = 0, n = 0;
    for (std::size_t k = 0; k < f.id.size(); ++k)
      if (f.group[k] == io::group_free) zmean += f.position[k][2], n += 1;
    zmean /= n;
    for (std::size_t k = 0; k < f.id.size(); ++k) {
      if (f.group[k] != io::group_free) continue;
      vmax = std::max(vmax, std::abs(f.velocity[k][0]));
      sxz += f.velocity[k][0] * (f.position[k][2] - zmean);
      szz += (f.position[k][2] - zmean) * (f.position[k][2] - zmean);
    }
    if (start == "rest") {
      EXPECT_EQ(vmax, 0.0) << "free particles move at the start";
    } else {
      // 4 m/s over a bed about 6 mm between the wall layers: about 700 1/s (the
      // exact height depends on the packing; a factor 2 either way still tells a
      // linear profile from rest).
      EXPECT_GT(vmax, 2.0);
      EXPECT_LE(vmax, 4.0);
      EXPECT_GT(sxz / szz, 300.0);
    }
  }
}

TEST(Executables, ChuteSmokeFlowsAlongGravity) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-chute",
                       "--out " + (dir / "out") + " " + small_cell("chute") +
                           " --set chute.prepare_time=0.01 --steps 3000 --frame-every 0.001");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid_frames(dir / "out/frames.h5", "chute", 400, 4);
  const std::vector<double> vx = series_column(dir / "out/series.csv", "mean_velocity_x", nullptr);
  ASSERT_FALSE(vx.empty());
  EXPECT_GT(vx.back(), 0.0);  // gravity +x accelerates the bed between the fixed walls
}

// The chute prepared under a floating top wall keeps flowing between its fixed walls,
// faster in the middle than at the walls. 800 particles in 4 x 4 mm (a free bed about
// 21 mm = 26 d tall, so each wall carries some 75 Pa of weight). Without the
// preparation (prepare_pressure_ratio = 0) this bed stick-slips: the mean vx falls
// below 0.01 m/s within 20 ms and the bed stops repeatedly (docs/scenarios.md). With
// it the mean vx stays near or above 0.1 m/s and grows slowly. The checks: every row
// from 10 ms on above 0.05 m/s (five times the stalled bed, half the prepared flow's
// start), the last 10 ms not slower than 0.9 x the first 10 ms (not slowing to rest),
// and at the last frame the middle third at least 1.5 x as fast as the free
// particles within 3 d of the walls (about 2.5 x in this run).
TEST(Executables, ChuteKeepsFlowingWithAShearProfile) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-chute",
                       "--out " + (dir / "out") +
                           " --set particles.count=800 --set chute.length_x=4e-3 --set chute.length_y=4e-3"
                           " --set chute.settle_gravity=100 --duration 0.06 --frame-every 0.01"
                           " --set run.series_every=0.002 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<double> t;
  const std::vector<double> vx = series_column(dir / "out/series.csv", "mean_velocity_x", &t);
  ASSERT_EQ(vx.size(), 31u);
  double first = 0, last = 0;
  for (std::size_t k = 0; k < vx.size(); ++k) {
    if (t[k] > 0.01 - 1e-9) {
      EXPECT_GT(vx[k], 0.05) << "t = " << t[k];
    }
    if (t[k] < 0.01 + 1e-9) first += vx[k] / 6;
    if (t[k] > 0.05 - 1e-9) last += vx[k] / 6;
  }
  EXPECT_GT(last, 0.9 * first);
  const io::FrameReader frames(dir / "out/frames.h5");
  const io::Frame f = frames.read(frames.steps().back());
  double zb = -1e308, zt = 1e308, zmid = 0;
  for (std::size_t i = 0; i < f.id.size(); ++i) zmid += f.position[i][2] / static_cast<double>(f.id.size());
  for (std::size_t i = 0; i < f.id.size(); ++i) {  // the inner faces: innermost wall-particle centres
    if (f.group[i] == 0) continue;
    if (f.position[i][2] < zmid) zb = std::max(zb, f.position[i][2]);
    else zt = std::min(zt, f.position[i][2]);
  }
  const double h = zt - zb, d = 0.8e-3;
  double centre = 0, nc = 0, wall = 0, nw = 0;
  for (std::size_t i = 0; i < f.id.size(); ++i) {
    if (f.group[i] != 0) continue;
    const double z = f.position[i][2];
    if (std::abs(z - 0.5 * (zb + zt)) < h / 6) centre += f.velocity[i][0], nc += 1;
    if (z - zb < 3 * d || zt - z < 3 * d) wall += f.velocity[i][0], nw += 1;
  }
  ASSERT_GT(nc, 10);
  ASSERT_GT(nw, 10);
  EXPECT_GT(centre / nc, 1.5 * (wall / nw)) << "centre " << centre / nc << " m/s, walls " << wall / nw << " m/s";
}

TEST(Executables, HopperKeepsItsParticlesWhileDischarging) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-hopper",
                       "--out " + (dir / "out") +
                           " --set particles.count=300 --set hopper.wall_height=0.03 --set hopper.depth=4e-3"
                           " --duration 0.03 --frame-every 0.005 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid_frames(dir / "out/frames.h5", "hopper", 300, 7);
  const io::FrameReader frames(dir / "out/frames.h5");
  for (int64_t step : frames.steps()) EXPECT_EQ(frames.read(step).particle_count(), 300u);
  const std::vector<double> count = series_column(dir / "out/series.csv", "particles", nullptr);
  const std::vector<double> rate = series_column(dir / "out/series.csv", "discharge_rate", nullptr);
  for (double c : count) EXPECT_EQ(c, 300.0);
  double discharged = 0;
  for (double q : rate) discharged += q * 1e-3;  // kg per 1 ms row
  EXPECT_GT(discharged, 0.0);
  // The column above the outlet (8 slabs of 1.9 mm up to 15 mm, half the walls; the
  // fill is about 5 mm tall): the bottom slab drains downwards once the outlet opens,
  // and the second holds a bed (phi well above 0.3).
  const std::vector<double> vz = series_column(dir / "out/series.csv", "vz_slab_0", nullptr);
  const std::vector<double> phi = series_column(dir / "out/series.csv", "phi_slab_1", nullptr);
  ASSERT_EQ(vz.size(), count.size());
  EXPECT_LT(vz.back(), 0.0);
  EXPECT_GT(phi.front(), 0.3);
}

TEST(Executables, BoxDumpImportThenExportIsExact) {
  ScratchDir dir;
  const Result a = run(dir, "dilatant-box",
                       "--out " + (dir / "a") + " --set particles.count=200 --set 'box.hi=[0.005,0.005,0.01]'" +
                           " --duration 0.03 --frame-every 0.01 --quiet");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  expect_valid_frames(dir / "a/frames.h5", "box", 200, 4);  // the particles have landed: contacts
  const Result b =
      run(dir, "dilatant-box", "--out " + (dir / "b") + " --set box.import=" + (dir / "a/final.dump") + " --duration 0 --quiet");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string in = read_text(dir / "a/final.dump"), out = read_text(dir / "b/final.dump");
  EXPECT_GT(in.size(), 1000u);
  EXPECT_EQ(in, out);
}

TEST(Executables, ConfigErrorsExitNonZeroWithTheirMessage) {
  ScratchDir dir;
  const Result bad = run(dir, "dilatant-shear-cell", "--out " + (dir / "out") + " --set material.restitution=0");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err,
            "dilatant-shear-cell: --set: key 'material.restitution' = 0.0: coefficient of restitution must be "
            "(0.0, 1.0]\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));  // nothing written
  const Result threads = run(dir, "dilatant-shear-cell", "--out " + (dir / "out") + " --threads 0");
  EXPECT_EQ(threads.exit_code, 1);
  EXPECT_EQ(threads.err,
            "dilatant-shear-cell: --threads: key 'run.threads' = 0: worker threads must be an integer from 1 to "
            "1024\n");
  std::ofstream(dir / "in.toml") << "[hopper]\noutlet_width = 0.002\n";
  const Result file = run(dir, "dilatant-hopper", "--config " + (dir / "in.toml") + " --out " + (dir / "out"));
  EXPECT_EQ(file.exit_code, 1);
  EXPECT_NE(file.err.find(dir / "in.toml" + ": key 'hopper.outlet_width' = 0.002: must be at least 5 mean diameters"),
            std::string::npos)
      << file.err;
}

TEST(Executables, ResolvedConfigRoundTripsThroughTheCommandLine) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-box",
                       "--out " + (dir / "a") + " --set particles.count=50 --set material.friction=0.25 --duration 0.001 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string resolved = read_text(dir / "a/config.toml");
  EXPECT_EQ(resolved, io::FrameReader(dir / "a/frames.h5").metadata().config);
  const std::string again = dir / "again.toml";
  const std::string cmd = std::string(DILATANT_BIN_DIR) + "/dilatant-box --print-config --config " +
                          (dir / "a/config.toml") + " > " + again;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read_text(again), resolved);
}

}  // namespace
}  // namespace dilatant::test
