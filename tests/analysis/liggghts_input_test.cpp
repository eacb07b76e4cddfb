// dilatant-analyze on LIGGGHTS's own output: dump custom particles plus dump local pair
// contacts (tests/data/liggghts/cg, a bed settled by /usr/bin/liggghts, bed.in).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/frame_source.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis {
namespace {

using test::ScratchDir;

const std::string data = DILATANT_SOURCE_DIR "/tests/data/liggghts/cg/";

// The coarse-grained momentum balance of the settled bed, d sigma_zz/dz = -rho g with
// compression positive, from LIGGGHTS's contact forces and dilatant's kernel. With the
// exact line integral the balance is an identity for particles in equilibrium; what
// is left is the particles' residual accelerations (the bed's kinetic energy is
// 3e-14 J, vibrations at the contact frequency that three frames do not average
// out): measured 3.1 % between neighbouring positions and 0.5 % over the whole range.
// A force read with the wrong sign or on the wrong particle, or a branch of the wrong
// length, gives -200 % or 50 %.
TEST(LiggghtsInput, SettledBedHoldsItsWeight) {
  ScratchDir dir;
  AnalysisConfig config;
  config.inputs = {data + "bed.dump"};
  config.contact_dumps = {data + "contacts.dump"};
  config.cutoff_diameters = 2.0;  // the bed is 11 diameters deep
  config.bootstrap.replicates = 0;
  config.out_dir = dir.file("out");
  const AnalysisResult r = analyze(config);
  const Profile& p = r.profiles.at(0);
  EXPECT_EQ(p.frames, 3u);
  EXPECT_EQ(p.first_step, 200000);
  EXPECT_EQ(p.scenario, "liggghts_dump");
  std::vector<double> z;
  for (const auto& c : p.coordinate) z.push_back(c[2]);
  const auto& szz = p.values("sigma_zz");
  const auto& rho = p.values("rho");
  const double g = 9.81;
  double weight = 0;
  ASSERT_GT(p.positions(), 10u);
  for (std::size_t k = 0; k + 1 < p.positions(); ++k) {
    const double dz = z[k + 1] - z[k], mean_rho = 0.5 * (rho[k] + rho[k + 1]);
    EXPECT_NEAR((szz[k] - szz[k + 1]) / dz, g * mean_rho, 0.05 * g * mean_rho) << "z = " << z[k];
    weight += g * mean_rho * dz;
  }
  EXPECT_NEAR(szz.front() - szz.back(), weight, 0.01 * weight);
  // The stress is the contacts' (the bed is at rest) and compressive everywhere.
  for (std::size_t k = 0; k < p.positions(); ++k) {
    EXPECT_GT(p.values("P_contact")[k], 0.0);
    EXPECT_LT(p.values("P_kinetic")[k], 1e-9 * p.values("P_contact")[k]);
  }
  // Density and diameters from the dump: 2500 kg/m^3, radii 0.32 and 0.48 mm.
  EXPECT_NEAR(rho[p.positions() / 2] / p.values("phi")[p.positions() / 2], 2500.0, 1e-6);
  EXPECT_GT(p.values("d").front(), 0.64e-3);
  EXPECT_LT(p.values("d").front(), 0.96e-3);
}

// The contact columns follow LIGGGHTS's fixed order whatever the keywords' order.
TEST(LiggghtsInput, PairLocalColumnsFollowLiggghtsOrder) {
  const PairLocalColumns a = pair_local_columns({}, 9, "c.dump");
  EXPECT_EQ(a.id, 0);
  EXPECT_EQ(a.force, 3);
  EXPECT_EQ(a.contact_point, 6);
  EXPECT_EQ(a.pos, -1);
  const PairLocalColumns b = pair_local_columns({"contactPoint", "delta", "force", "id", "vel", "pos"}, 22, "c.dump");
  EXPECT_EQ(b.pos, 0);
  EXPECT_EQ(b.id, 12);
  EXPECT_EQ(b.force, 15);
  EXPECT_EQ(b.contact_point, 19);
  EXPECT_THROW(pair_local_columns({"id", "force"}, 9, "c.dump"), std::runtime_error);
  EXPECT_THROW(pair_local_columns({"id", "forces"}, 6, "c.dump"), std::runtime_error);
  EXPECT_THROW(pair_local_columns({"pos", "force"}, 9, "c.dump"), std::runtime_error);
  EXPECT_THROW(pair_local_columns({}, 7, "c.dump"), std::runtime_error);
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const char* two_atoms =
    "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.01\n"
    "ITEM: ATOMS id type x y z vx vy vz radius mass\n"
    "7 1 0.0002 0.005 0.005 0 0 0 0.0005 1.3e-6\n3 2 0.0093 0.005 0.005 0 0 0 0.0005 1.3e-6\n";

// Across the periodic x boundary: the branch by minimum image equals the one from the
// compute's pos values (x_j of the image), and ids, types and the force carry over.
TEST(LiggghtsInput, ContactsAcrossThePeriodicBoundary) {
  ScratchDir dir;
  write(dir.file("a.dump"), two_atoms);
  write(dir.file("c9.dump"), "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 "
                             "0.01\nITEM: ENTRIES c[1] c[2] c[3] c[4] c[5] c[6] c[7] c[8] c[9]\n"
                             "7 3 1 0.25 0 0 0.01 0.005 0.005\n");
  write(dir.file("c12.dump"), "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 "
                              "0.01\n0 0.01\nITEM: ENTRIES a b c d e f g h i j k l\n"
                              "0.0002 0.005 0.005 -0.0007 0.005 0.005 7 3 1 0.25 0 0\n");
  for (const char* c : {"c9.dump", "c12.dump"}) {
    const auto source = open_liggghts_dumps(dir.file("a.dump"), {dir.file(c), {}, {2}});
    ASSERT_EQ(source->steps().size(), 1u);
    const io::Frame f = source->read(10, {});
    EXPECT_EQ(f.id, (std::vector<std::int64_t>{3, 7}));  // sorted by id
    EXPECT_EQ(f.group, (std::vector<std::uint8_t>{io::group_kinematic, io::group_free}));
    ASSERT_EQ(f.contact_count(), 1u) << c;
    EXPECT_NEAR(f.contact_branch[0][0], 0.0009, 1e-15) << c;  // x_7 - x_3 through the boundary
    EXPECT_EQ(f.contact_force[0][0], 0.25);
    EXPECT_EQ(source->metadata().domain.periodic[0], 1);
    EXPECT_EQ(source->metadata().domain.periodic[2], 0);
    EXPECT_DOUBLE_EQ(source->metadata().domain.mean_diameter, 0.001);  // the free particle's
  }
}

std::string error_of(const std::string& particles, const std::string& contacts) {
  try {
    open_liggghts_dumps(particles, {contacts, {}, {}})->read(10, {});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(LiggghtsInput, ErrorsNameFileLineAndWhatIsMissing) {
  ScratchDir dir;
  const std::string a = dir.file("a.dump"), c = dir.file("c.dump"), nov = dir.file("nov.dump");
  write(a, two_atoms);
  write(nov, "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
             "ITEM: ATOMS id type x y z radius mass\n1 1 0.5 0.5 0.5 0.1 1\n");
  EXPECT_NE(error_of(nov, "").find(nov + ":9: ITEM: ATOMS has no 'vx' column"), std::string::npos) << error_of(nov, "");
  write(c, "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.01\n"
           "ITEM: ENTRIES a b c d e f\n7 5 0 0.25 0 0\n");
  EXPECT_NE(error_of(a, c).find(c + ":10: contact of atom ids 7 and 5, not both in the particle dump"),
            std::string::npos)
      << error_of(a, c);
  write(c, "ITEM: TIMESTEP\n11\nITEM: NUMBER OF ENTRIES\n0\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.01\n"
           "ITEM: ENTRIES a b c d e f\n");
  EXPECT_NE(error_of(a, c).find("no timestep is in both dumps"), std::string::npos) << error_of(a, c);
  write(c, "not a dump\n");
  EXPECT_NE(error_of(a, c).find(c + ": no 'ITEM: TIMESTEP' found"), std::string::npos) << error_of(a, c);
}

}  // namespace
}  // namespace dilatant::analysis
