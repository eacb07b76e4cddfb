// LIGGGHTS data files (atom_style granular): read exactly, errors name file and line,
// the repository's LIGGGHTS check inputs parse, and dilatant-box starts from one.
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/scenarios/lammps_data.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

// Values that a decimal printout rounds: only %.17g text brings them back exactly.
struct Atom {
  long long id;
  int type;
  double diameter, density, x, y, z, vx, vy, vz, wx, wy, wz;
};

const Atom atoms[] = {
    {7, 1, 0.8e-3 / 3, 2500, 1.0 / 3e3, 2.0 / 7e3, 1e-3 * std::sqrt(2.0), 0.1 / 3, -1.0 / 7, 1e-17, 3.0, -2.5, 1.0 / 9},
    {2, 2, 0.96e-3, 2500, 0.004, 0.005, 0.009, 0, 0, 0, 0, 0, 0},
    {11, 1, 0.64e-3, 1250.5, 5.9e-3, 1e-9, 0.0095, -0.25, 0.5, -1.0 / 3, 0, 7.5, -1e-3},
};

void write_data(const std::string& path, bool velocities) {
  FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "LIGGGHTS data file written by lammps_data_test\n\n%zu atoms\n2 atom types\n\n",
               std::size(atoms));
  std::fprintf(f, "0 0.006 xlo xhi\n-0.001 0.006 ylo yhi  # a comment\n0 0.012 zlo zhi\n\nAtoms # granular\n\n");
  for (const Atom& a : atoms)
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", a.id, a.type, a.diameter, a.density, a.x, a.y, a.z);
  if (velocities) {
    std::fprintf(f, "\nVelocities\n\n");
    for (const Atom& a : atoms)
      std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", a.id, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz);
  }
  std::fclose(f);
}

TEST(LammpsData, ReadsEveryValueExactly) {
  ScratchDir dir;
  write_data(dir / "s.data", true);
  const DumpFrame f = read_data_file(dir / "s.data");
  EXPECT_EQ(f.step, 0);
  EXPECT_EQ(f.domain.lo.y, -0.001);
  EXPECT_EQ(f.domain.hi.z, 0.012);
  ASSERT_EQ(f.particles.size(), std::size(atoms));
  for (std::size_t k = 0; k < std::size(atoms); ++k) {
    const Atom& a = atoms[k];
    const DumpParticle& d = f.particles[k];
    EXPECT_EQ(d.particle.id, a.id);
    EXPECT_EQ(d.type, a.type);
    EXPECT_EQ(d.particle.radius, 0.5 * a.diameter);
    const double r = 0.5 * a.diameter;
    EXPECT_EQ(d.mass, 4.0 * pi / 3.0 * r * r * r * a.density);  // LAMMPS's expression, bit for bit
    EXPECT_EQ(d.particle.position.x, a.x);
    EXPECT_EQ(d.particle.position.y, a.y);
    EXPECT_EQ(d.particle.position.z, a.z);
    EXPECT_EQ(d.particle.velocity.x, a.vx);
    EXPECT_EQ(d.particle.velocity.y, a.vy);
    EXPECT_EQ(d.particle.velocity.z, a.vz);
    EXPECT_EQ(d.particle.angular_velocity.x, a.wx);
    EXPECT_EQ(d.particle.angular_velocity.y, a.wy);
    EXPECT_EQ(d.particle.angular_velocity.z, a.wz);
  }
  write_data(dir / "still.data", false);  // no Velocities section: at rest
  for (const DumpParticle& d : read_data_file(dir / "still.data").particles) {
    EXPECT_EQ(d.particle.velocity.x, 0.0);
    EXPECT_EQ(d.particle.angular_velocity.z, 0.0);
  }
}

TEST(LammpsData, ReadsTheLiggghtsCheckInputs) {
  const std::string dir = std::string(DILATANT_TEST_DATA_DIR) + "/liggghts/checks/";
  const DumpFrame one = read_data_file(dir + "one.data");
  ASSERT_EQ(one.particles.size(), 3u);
  EXPECT_EQ(one.domain.hi.z, 0.012);
  EXPECT_EQ(one.particles[2].particle.position.z, 0.005799);
  EXPECT_EQ(one.particles[0].particle.radius, 0.0004);
  EXPECT_EQ(one.particles[2].particle.velocity.x, 0.001);
  EXPECT_EQ(read_data_file(dir + "two.data").particles.size(), 2u);
  EXPECT_EQ(read_data_file(dir + "wall1.data").particles.size(), 1u);
}

// A LIGGGHTS run's own dump, as a data file (the way tests/data/liggghts/dump2data.py
// writes one: diameter 2r, density 2500), gives back LIGGGHTS's masses bit for bit.
TEST(LammpsData, MassesAreLiggghtsMasses) {
  ScratchDir dir;
  const DumpFrame ref = read_dump(std::string(DILATANT_TEST_DATA_DIR) + "/liggghts/final.dump");
  ASSERT_GT(ref.particles.size(), 300u);
  FILE* f = std::fopen((dir / "ref.data").c_str(), "w");
  std::fprintf(f, "from final.dump\n\n%zu atoms\n1 atom types\n\n0 0.006 xlo xhi\n0 0.006 ylo yhi\n0 0.012 zlo zhi\n\n"
                  "Atoms\n\n", ref.particles.size());
  for (const DumpParticle& d : ref.particles)
    std::fprintf(f, "%lld %d %.17g 2500 %.17g %.17g %.17g\n", static_cast<long long>(d.particle.id), d.type,
                 2 * d.particle.radius, d.particle.position.x, d.particle.position.y, d.particle.position.z);
  std::fclose(f);
  const DumpFrame got = read_data_file(dir / "ref.data");
  ASSERT_EQ(got.particles.size(), ref.particles.size());
  for (std::size_t k = 0; k < ref.particles.size(); ++k) {
    EXPECT_EQ(got.particles[k].particle.radius, ref.particles[k].particle.radius);
    EXPECT_EQ(got.particles[k].mass, ref.particles[k].mass) << "id " << ref.particles[k].particle.id;
    EXPECT_EQ(got.particles[k].particle.position.z, ref.particles[k].particle.position.z);
  }
}

std::string error_of(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  try {
    read_data_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LammpsData, ErrorsNameTheFileAndLine) {
  ScratchDir dir;
  const std::string p = dir / "bad.data";
  const std::string head = "t\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n";
  EXPECT_EQ(error_of(p, head + "1 1 0.001 2500 0.5 0.5 0.5\n2 1 0.001 2500 0.5 0.5 abc\n"),
            p + ":12: z 'abc' is not a number");
  EXPECT_EQ(error_of(p, head + "1 1 0.001 2500 0.5 0.5 0.5\n2 1 0.001 2500 0.5 0.5\n"),
            p + ":12: Atoms line has 6 values; atom_style granular needs 7 (id type diameter density x y z) or 10 "
                "(with image flags)");
  EXPECT_EQ(error_of(p, head + "1 1 0.001 2500 0.5 0.5 0.5\n"), p + ":11: file ends in the Atoms section after 1 of 2 lines");
  EXPECT_EQ(error_of(p, head + "1 2 0.001 2500 0.5 0.5 0.5\n"),
            p + ":11: atom type 2 outside 1..1 (header: 1 atom types)");
  EXPECT_EQ(error_of(p, head + "1 1 0.001 2500 0.5 0.5 0.5\n1 1 0.001 2500 0.2 0.5 0.5\n"),
            p + ":12: atom id 1 appears twice");
  EXPECT_EQ(error_of(p, head + "1 1 0.001 2500 0.5 0.5 0.5\n2 1 0.001 2500 0.2 0.5 0.5\n\nVelocities\n\n3 0 0 0 0 0 0\n"
                                "1 0 0 0 0 0 0\n"),
            p + ":16: Velocities line of atom id 3, which is not in Atoms");
  EXPECT_EQ(error_of(p, "t\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 zlo zhi\n\nAtoms\n\n"),
            p + ":8: the header has no 'ylo yhi' line");
  EXPECT_EQ(error_of(p, "t\n\n2 atoms\n5 bonds\n"),
            p + ":4: '5 bonds' is not a header line of an atom_style granular data file (N atoms, N atom types, lo hi "
                "xlo xhi/ylo yhi/zlo zhi) nor a section (Atoms, Velocities)");
  EXPECT_EQ(error_of(p, head + "1 1 0.001 2500 0.5 0.5 0.5\n2 1 0.001 2500 0.2 0.5 0.5\n\nMasses\n\n1 1\n"),
            p + ":14: 'Masses': only the sections Atoms and Velocities are read (atom_style granular)");
  EXPECT_EQ(error_of(p, "t\n\n2 atoms\n"), p + ": no 'Atoms' section found");
  EXPECT_EQ(error_of(p, ""), p + ": empty data file (expected a title line)");
  try {
    read_data_file(dir / "missing.data");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir / "missing.data" + ": cannot open data file");
  }
}

// dilatant-box from a data file: the exported dump carries the same values, and the
// dump and data imports of one state agree.
TEST(LammpsData, BoxStartsFromADataFile) {
  ScratchDir dir;
  write_data(dir / "s.data", true);
  const Result r = run(dir, "dilatant-box",
                       "--out " + (dir / "b") + " --set box.import_data=" + (dir / "s.data") +
                           " --set 'box.periodic=[true,false,false]' --set box.import_free_type=1 --duration 0 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DumpFrame out = read_dump(dir / "b/final.dump");
  const DumpFrame in = read_data_file(dir / "s.data");
  EXPECT_TRUE(out.domain.periodic[0]);
  EXPECT_FALSE(out.domain.periodic[1]);
  EXPECT_EQ(out.domain.lo.y, -0.001);
  ASSERT_EQ(out.particles.size(), in.particles.size());
  // The export is sorted by id; the data file is not.
  const std::size_t order[] = {1, 0, 2};
  for (std::size_t k = 0; k < 3; ++k) {
    const DumpParticle &o = out.particles[k], &i = in.particles[order[k]];
    EXPECT_EQ(o.particle.id, i.particle.id);
    EXPECT_EQ(o.type, i.type);
    EXPECT_EQ(o.particle.radius, i.particle.radius);
    EXPECT_EQ(o.mass, i.mass);
    EXPECT_EQ(o.particle.position.x, i.particle.position.x);
    EXPECT_EQ(o.particle.position.z, i.particle.position.z);
    EXPECT_EQ(o.particle.velocity.y, i.particle.velocity.y);
    EXPECT_EQ(o.particle.angular_velocity.z, i.particle.angular_velocity.z);
  }
  const Result both = run(dir, "dilatant-box",
                          "--out " + (dir / "c") + " --set box.import_data=" + (dir / "s.data") + " --set box.import=" +
                              (dir / "b/final.dump") + " --duration 0 --quiet");
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("start from a dump or from a data file, not both"), std::string::npos) << both.err;
  std::ofstream(dir / "bad.data") << "t\n\n1 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n1 1 x 2500 0.5 0.5 0.5\n";
  const Result bad = run(dir, "dilatant-box", "--out " + (dir / "d") + " --set box.import_data=" + (dir / "bad.data") + " --quiet");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(dir / "bad.data" + ":11: diameter 'x' is not a number"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace dilatant::test
