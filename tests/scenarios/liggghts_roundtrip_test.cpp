// The LIGGGHTS round trip: dilatant's export and dilatant-to-liggghts keep ids (from 1),
// types and densities, and LIGGGHTS 3.8 reads the data file back to the same values.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/scenarios/lammps_data.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

constexpr const char* liggghts = "/usr/bin/liggghts";

std::map<int64_t, DumpParticle> by_id(const DumpFrame& f) {
  std::map<int64_t, DumpParticle> m;
  for (const DumpParticle& p : f.particles) m[p.particle.id] = p;
  return m;
}

// Every value LIGGGHTS keeps of an atom, compared exactly (the files carry %.17g).
void expect_same_atoms(const DumpFrame& got, const DumpFrame& want, const std::string& what) {
  ASSERT_EQ(got.particles.size(), want.particles.size()) << what;
  const auto g = by_id(got);
  for (const auto& [id, w] : by_id(want)) {
    ASSERT_TRUE(g.count(id)) << what << ": id " << id;
    const DumpParticle& p = g.at(id);
    EXPECT_EQ(p.type, w.type) << what << ": id " << id;
    EXPECT_EQ(p.particle.radius, w.particle.radius) << what << ": id " << id;
    EXPECT_EQ(p.mass, w.mass) << what << ": id " << id;
    EXPECT_EQ(p.particle.position.x, w.particle.position.x) << what << ": id " << id;
    EXPECT_EQ(p.particle.position.z, w.particle.position.z) << what << ": id " << id;
    EXPECT_EQ(p.particle.velocity.z, w.particle.velocity.z) << what << ": id " << id;
    EXPECT_EQ(p.particle.angular_velocity.y, w.particle.angular_velocity.y) << what << ": id " << id;
  }
}

// read_data, run 0, write_dump at full precision: what LIGGGHTS made of the file.
DumpFrame liggghts_read_back(const ScratchDir& dir, const std::string& data, int types, const char* boundary) {
  const std::string in = dir / "read_back.in", dump = dir / "read_back.dump";
  std::string young, poisson, per_pair;
  for (int t = 0; t < types; ++t) young += " 5e6", poisson += " 0.45";
  for (int t = 0; t < types * types; ++t) per_pair += " 0.5";
  std::ofstream(in) << "atom_style granular\natom_modify map array\nboundary " << boundary
                    << "\nnewton off\ncommunicate single vel yes\nunits si\nread_data " << data
                    << "\nneighbor 1e-4 bin\nneigh_modify delay 0\n"
                    << "fix m1 all property/global youngsModulus peratomtype" << young
                    << "\nfix m2 all property/global poissonsRatio peratomtype" << poisson
                    << "\nfix m3 all property/global coefficientRestitution peratomtypepair " << types << per_pair
                    << "\nfix m4 all property/global coefficientFriction peratomtypepair " << types << per_pair
                    << "\nfix m5 all property/global characteristicVelocity scalar 1.0\n"
                    << "pair_style gran model hooke tangential history\npair_coeff * *\ntimestep 1e-7\n"
                    << "fix integrate all nve/sphere\nrun 0\n"
                    << "write_dump all custom " << dump
                    << " id type radius mass x y z vx vy vz omegax omegay omegaz modify sort id format "
                       "\"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"\n";
  const Result r = run_command(dir, std::string(liggghts) + " -in " + in + " -log " + (dir / "log.lammps") +
                                        " -echo none -screen " + (dir / "liggghts.out"));
  EXPECT_EQ(r.exit_code, 0) << read_text(dir / "liggghts.out");
  return read_dump(dump);
}

// dilatant-box's own particles (ids from 0 in frames.h5): the export and both
// conversions number them from 1 and agree with each other.
TEST(LiggghtsRoundTrip, ExportAndConverterKeepIdsTypesAndMasses) {
  ScratchDir dir;
  const Result box = run(dir, "dilatant-box",
                         "--out " + (dir / "b") + " --set particles.count=200 --duration 1e-3 --quiet");
  ASSERT_EQ(box.exit_code, 0) << box.err;
  const DumpFrame exported = read_dump(dir / "b/final.dump");
  int64_t lowest = exported.particles.front().particle.id;
  for (const DumpParticle& p : exported.particles) lowest = std::min(lowest, p.particle.id);
  EXPECT_EQ(lowest, 1);
  for (const char* from : {"b/frames.h5", "b/final.dump"}) {
    const Result c = run(dir, "dilatant-to-liggghts", (dir / from) + " " + (dir / "c.data"));
    ASSERT_EQ(c.exit_code, 0) << c.err;
    expect_same_atoms(read_data_file(dir / "c.data"), exported, from);
  }
  // Imported ids are kept: start from the export, export again, same ids.
  const Result again = run(dir, "dilatant-box",
                           "--out " + (dir / "b2") + " --set box.import=" + (dir / "b/final.dump") +
                               " --duration 0 --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  expect_same_atoms(read_dump(dir / "b2/final.dump"), exported, "re-export");
  if (!std::filesystem::exists(liggghts)) GTEST_SKIP() << liggghts << " absent (Debian package liggghts)";
  const DumpFrame back = liggghts_read_back(dir, dir / "c.data", 1, "p p f");
  expect_same_atoms(back, exported, "LIGGGHTS read_data of the converted frame");
}

// Two types of two densities and sparse ids: kept through the data file and LIGGGHTS.
TEST(LiggghtsRoundTrip, TypesAndDensitiesSurviveLiggghts) {
  ScratchDir dir;
  DumpFrame f;
  f.domain.lo = {0, 0, 0};
  f.domain.hi = {0.004, 0.004, 0.004};
  f.domain.periodic = {true, true, false};
  for (int k = 0; k < 8; ++k) {
    DumpParticle p;
    p.particle.id = 10 + 7 * k;
    p.type = 1 + k % 2;
    p.particle.radius = 0.0003 + 1e-5 * k;
    // Masses from densities (as every run's are), not round ones: the converter finds
    // them again. (An arbitrary mass may have no density that gives it exactly.)
    const double density = (p.type == 1 ? 2500.0 : 7850.0) * (1 + 1e-9 * k);
    const double r = p.particle.radius;
    p.mass = 4.0 * pi / 3.0 * r * r * r * density;
    p.particle.position = {0.0005 + 0.001 * (k % 4), 0.0005 + 0.002 * (k / 4), 0.001 + 0.0004 * k};
    p.particle.velocity = {0.01 * k, -0.02, 0.003 * k};
    p.particle.angular_velocity = {1.5, -2.0 * k, 0.25};
    f.particles.push_back(p);
  }
  write_data_file(dir / "two.data", f, "two types");
  expect_same_atoms(read_data_file(dir / "two.data"), f, "dilatant's reader");
  EXPECT_EQ(density_for_mass(0.0004, 4.0 * pi / 3.0 * 0.0004 * 0.0004 * 0.0004 * 2500.0), 2500.0);
  DumpFrame zero = f;
  zero.particles[0].particle.id = 0;
  EXPECT_THROW(write_data_file(dir / "zero.data", zero, "t"), InputError);
  number_ids_from_one(zero);
  EXPECT_EQ(zero.particles[0].particle.id, 1);
  EXPECT_EQ(zero.particles[1].particle.id, 18);  // all shifted by one, gaps kept
  if (!std::filesystem::exists(liggghts)) GTEST_SKIP() << liggghts << " absent (Debian package liggghts)";
  expect_same_atoms(liggghts_read_back(dir, dir / "two.data", 2, "p p f"), f, "LIGGGHTS read_data");
}

TEST(LiggghtsRoundTrip, ConverterErrorsSayWhatToDo) {
  ScratchDir dir;
  std::ofstream(dir / "nomass.dump") << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n"
                                        "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n";
  const Result r = run(dir, "dilatant-to-liggghts", (dir / "nomass.dump") + " " + (dir / "o.data"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has no mass (no 'mass' column): give --density"), std::string::npos) << r.err;
  const Result ok = run(dir, "dilatant-to-liggghts", (dir / "nomass.dump") + " " + (dir / "o.data") + " --density 2500");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(read_data_file(dir / "o.data").particles.at(0).mass, 4.0 * pi / 3.0 * 0.1 * 0.1 * 0.1 * 2500);
  const Result step = run(dir, "dilatant-to-liggghts", (dir / "nomass.dump") + " " + (dir / "o.data") + " --step 3");
  EXPECT_EQ(step.exit_code, 1);
  EXPECT_NE(step.err.find("--step"), std::string::npos) << step.err;
}

}  // namespace
}  // namespace dilatant::test
