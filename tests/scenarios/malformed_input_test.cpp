// Malformed and hostile input (issue 15): every case exits 1 with a message naming
// the file (and line or key), the value and what is allowed; none crashes, none
// allocates absurd memory, none is silently accepted or misreported.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>

#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// Exit status 1 (not a signal, not an abort) and every expected fragment in stderr.
void expect_refused(const Result& r, std::initializer_list<std::string> fragments) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  for (const std::string& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "want '" << f << "' in: " << r.err;
}

// Two particles in a 4 mm box: a valid dump (and data file), edited per case.
const std::string good_dump =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 0.004\n0 0.004\n0 0.004\n"
    "ITEM: ATOMS id type radius mass x y z\n"
    "1 1 0.0004 6.7e-7 0.001 0.001 0.001\n"
    "2 1 0.0004 6.7e-7 0.003 0.003 0.003\n";
const std::string good_data =
    "title\n\n2 atoms\n1 atom types\n0 0.004 xlo xhi\n0 0.004 ylo yhi\n0 0.004 zlo zhi\n\nAtoms\n\n"
    "1 1 0.0008 2500 0.001 0.001 0.001\n2 1 0.0008 2500 0.003 0.003 0.003\n";

Result box_with_dump(const ScratchDir& dir, const std::string& dump, const std::string& extra = "") {
  write(dir / "in.dump", dump);
  return run(dir, "dilatant-box",
             "--out " + (dir / "out") + " --quiet --steps 10 --set box.import=" + (dir / "in.dump") + " " + extra);
}

Result box_with_data(const ScratchDir& dir, const std::string& data) {
  write(dir / "in.data", data);
  return run(dir, "dilatant-box", "--out " + (dir / "out") + " --quiet --steps 10 --set box.import_data=" + (dir / "in.data"));
}

std::string edited(std::string s, const std::string& from, const std::string& to) {
  replace_all(s, from, to);
  return s;
}

TEST(MalformedInput, TheValidDumpAndDataFileRun) {
  ScratchDir dir;
  EXPECT_EQ(box_with_dump(dir, good_dump).exit_code, 0);
  std::filesystem::remove_all(dir / "out");
  EXPECT_EQ(box_with_data(dir, good_data).exit_code, 0);
}

TEST(MalformedInput, EmptyParticleSets) {
  ScratchDir dir;
  expect_refused(box_with_dump(dir, edited(good_dump, "ATOMS\n2\n", "ATOMS\n0\n")),
                 {"in.dump:4: the atom count '0' must be a whole number from 1"});
  expect_refused(box_with_dump(dir, edited(good_dump, "ITEM: NUMBER OF ATOMS\n2\n", "")), {"in.dump: no atoms"});
  expect_refused(box_with_data(dir, edited(good_data, "2 atoms", "0 atoms")), {"in.data:3: atom count 0 must be from 1"});
}

// Any id from 0 to 2^63 - 1 is legitimate (the engine's id index is dense whatever
// the ids): the run goes and the export keeps the id. Non-integers, negatives and ids
// beyond 64 bits are refused.
TEST(MalformedInput, HugeSparseOrNonIntegerIds) {
  ScratchDir dir;
  for (const char* id : {"1000000000000000", "2147483648", "9223372036854775807"}) {
    const Result r = box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", std::string("\n") + id + " 1 0.0004"),
                                   "--overwrite --set box.export=final.dump");
    ASSERT_EQ(r.exit_code, 0) << id << ": " << r.err;
    EXPECT_NE(read_text(dir / "out/final.dump").find(std::string("\n") + id + " 1 "), std::string::npos) << id;
  }
  std::filesystem::remove_all(dir / "out");
  expect_refused(box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", "\n9223372036854775808 1 0.0004")),
                 {"in.dump:11: atom id '9223372036854775808' must be a whole number from 0 to 9223372036854775807"});
  expect_refused(box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", "\n1e30 1 0.0004")),
                 {"in.dump:11: atom id '1e30' must be a whole number from 0 to"});
  expect_refused(box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", "\n-2 1 0.0004")),
                 {"in.dump:11: atom id '-2' must be a whole number from 0 to"});
  expect_refused(box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", "\n2.5 1 0.0004")),
                 {"in.dump:11: atom id '2.5' must be a whole number from 0 to"});
  expect_refused(box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", "\n1 1 0.0004")),
                 {"in.dump:11: atom id 1 appears twice (first on line 10)"});
  EXPECT_EQ(box_with_data(dir, edited(good_data, "\n2 1 0.0008", "\n100000000 1 0.0008")).exit_code, 0);
  std::filesystem::remove_all(dir / "out");
  expect_refused(box_with_data(dir, edited(good_data, "\n2 1 0.0008", "\n0 1 0.0008")),
                 {"in.data:12: atom id 0 must be positive"});
}

TEST(MalformedInput, HugeOrInvalidTypes) {
  ScratchDir dir;
  for (const char* type : {"100000", "0", "-2", "1e10", "1.5"})
    expect_refused(box_with_dump(dir, edited(good_dump, "\n2 1 0.0004", std::string("\n2 ") + type + " 0.0004")),
                   {"in.dump:11: atom type '" + std::string(type) + "' must be a whole number from 1 to 1000"});
  expect_refused(box_with_data(dir, edited(good_data, "1 atom types", "100000 atom types")),
                 {"in.data:4: atom type count 100000 must be from 1 to 1000"});
}

TEST(MalformedInput, HugeBoxes) {
  ScratchDir dir;
  expect_refused(run(dir, "dilatant-box", "--out " + (dir / "out") + " --quiet --set box.hi=[1,1,1]"),
                 {"key 'box.hi' = [1.0, 1.0, 1.0]", "shrink the box"});
  expect_refused(box_with_dump(dir, edited(good_dump, "0 0.004\n0 0.004\n0 0.004", "0 10\n0 10\n0 10")),
                 {"in.dump: domain", "far larger than its particles need"});
}

TEST(MalformedInput, WallNormalsInfiniteHugeOrNaN) {
  ScratchDir dir;
  const std::string box = "--out " + (dir / "out") + " --quiet --steps 10 --set particles.count=20 ";
  expect_refused(run(dir, "dilatant-box", box + "--set 'box.walls=[{point=[0,0,0.001], normal=[0,0,inf]}]'"),
                 {"key 'box.walls'", "must be finite numbers"});
  expect_refused(run(dir, "dilatant-box", box + "--set 'box.walls=[{point=[0,nan,0.001], normal=[0,0,1]}]'"),
                 {"key 'box.walls'", "must be finite numbers"});
  expect_refused(run(dir, "dilatant-box", box + "--set 'box.walls=[{point=[0,0,0.001], normal=[0,0,0]}]'"),
                 {"a wall normal must not be zero"});
  // A huge (or tiny) normal is legitimate: it is a direction.
  EXPECT_EQ(run(dir, "dilatant-box", box + "--set 'box.walls=[{point=[0,0,0.001], normal=[0,1e200,1e200]}]'").exit_code, 0);
}

TEST(MalformedInput, ParticleCountsBeyondTheMachine) {
  ScratchDir dir;
  for (const char* program : {"dilatant-chute", "dilatant-shear-cell", "dilatant-box"})
    expect_refused(run(dir, program, "--out " + (dir / "out") + " --quiet --set particles.count=1000000000"),
                   {"key 'particles.count' = 1000000000: needs about 2048 GB, more than this machine's"});
}

TEST(MalformedInput, BadNumbersInDumps) {
  ScratchDir dir;
  const std::string row = "\n2 1 0.0004 6.7e-7 0.003";
  expect_refused(box_with_dump(dir, edited(good_dump, row, "\n2 1 0.0004 nan 0.003")),
                 {"in.dump:11: 'nan' is not a finite number"});
  expect_refused(box_with_dump(dir, edited(good_dump, row, "\n2 1 0.0004 0 0.003")), {"in.dump:11: mass must be positive"});
  expect_refused(box_with_dump(dir, edited(good_dump, row, "\n2 1 0.0004 -1 0.003")), {"in.dump:11: mass must be positive"});
  expect_refused(box_with_dump(dir, edited(good_dump, row, "\n2 1 0 6.7e-7 0.003")),
                 {"in.dump:11: radius/diameter must be positive"});
  expect_refused(box_with_dump(dir, edited(good_dump, row, "\n2 1 nan 6.7e-7 0.003")), {"in.dump:11: 'nan'"});
  expect_refused(box_with_dump(dir, edited(good_dump, "ATOMS\n2\n", "ATOMS\n2.5\n")),
                 {"in.dump:4: the atom count '2.5' must be a whole number"});
  expect_refused(box_with_dump(dir, edited(good_dump, "id type radius mass x y z", "id type radius x x y z")),
                 {"in.dump:9: ITEM: ATOMS names the column 'x' twice"});
  expect_refused(box_with_dump(dir, edited(good_dump, "0 0.004\n0 0.004", "0 0.004\n0 -0.004")),
                 {"in.dump:7: box bounds 0 -0.004: hi must exceed lo"});
  expect_refused(box_with_data(dir, edited(good_data, "0.003 0.003 0.003", "0.003 inf 0.003")),
                 {"in.data:12: y 'inf' is not a finite number"});
}

TEST(MalformedInput, BadNumbersInDataFiles) {
  ScratchDir dir;
  const std::string row = "\n2 1 0.0008 2500";
  expect_refused(box_with_data(dir, edited(good_data, row, "\n2 1 0 2500")), {"in.data:12: diameter 0 must be positive"});
  expect_refused(box_with_data(dir, edited(good_data, row, "\n2 1 nan 2500")), {"in.data:12: diameter 'nan' is not a finite number"});
  expect_refused(box_with_data(dir, edited(good_data, row, "\n2 1 0.0008 -5")), {"in.data:12: density -5 must be positive"});
  expect_refused(box_with_data(dir, edited(good_data, row, "\n-1 1 0.0008 2500")), {"in.data:12: atom id -1 must be positive"});
  expect_refused(box_with_data(dir, edited(good_data, row, "\n1 1 0.0008 2500")), {"in.data:12: atom id 1 appears twice"});
}

TEST(MalformedInput, ConfigValuesMisreportedBefore) {
  ScratchDir dir;
  const std::string out = "--out " + (dir / "out") + " --quiet ";
  expect_refused(run(dir, "dilatant-box", out + "--config " + dir.path().string()),
                 {dir.path().string() + ": not a regular file"});
  expect_refused(run(dir, "dilatant-box", out + "--set run.duration=1e300"),
                 {"key 'run.duration' = 1e+300: is 1e+306 timesteps", "at most"});
  expect_refused(run(dir, "dilatant-box", out + "--set run.frame_every=1e13"),
                 {"key 'run.frame_every' = 1e+13: is 1e+19 timesteps of 1e-06 s; at most 4.6e+18"});
  expect_refused(run(dir, "dilatant-box", out + "--set particles.diameter_min_ratio=1e-300"),
                 {"key 'particles.diameter_min_ratio' = 1e-300"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out/frames.h5"));
}

// run.steps = 0 in a config means "from run.duration"; on the command line a 0 would
// silently run the default 25 s, so it is refused there.
TEST(MalformedInput, ZeroStepsOnTheCommandLine) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-box", "--out " + (dir / "out") + " --quiet --steps 0");
  expect_refused(r, {"--steps 0: give at least 1 step"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out/frames.h5"));
}

TEST(MalformedInput, ExportIntoAMissingDirectoryFailsBeforeTheRun) {
  ScratchDir dir;
  const Result r = run(dir, "dilatant-box",
                       "--out " + (dir / "out") + " --quiet --set particles.count=20 --set box.export=nowhere/final.dump");
  expect_refused(r, {"key 'box.export' = 'nowhere/final.dump': no directory", "out/nowhere to write it in"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out/frames.h5"));
}

TEST(MalformedInput, AnalyserCountsAreBounded) {
  ScratchDir dir;
  ASSERT_EQ(run(dir, "dilatant-box", "--out " + (dir / "out") + " --quiet --set particles.count=20 --steps 10").exit_code, 0);
  const std::string analyze = std::string(DILATANT_ANALYZE) + " " + (dir / "out/frames.h5") + " --out " + (dir / "a");
  // The analysis reads its flags, --set and TOML through the scenarios' Config: the
  // messages name the source, the key, the value and what is allowed.
  expect_refused(run_command(dir, analyze + " --positions 100000000"),
                 {"--positions: key 'layered.positions' = 100000000: probe positions along z must be an integer from 1 "
                  "to 100000"});
  expect_refused(run_command(dir, analyze + " --bootstrap 4000000000"),
                 {"--bootstrap: key 'fit.bootstrap' = 4000000000: bootstrap replicates must be an integer from 0 to "
                  "1000000"});
  expect_refused(run_command(dir, analyze + " --set layered.points_x=0"),
                 {"--set: key 'layered.points_x' = 0: ", "must be an integer from 1 to 1000"});
  expect_refused(run_command(dir, analyze + " --layout funnel"), {"--layout: key 'analysis.layout' = 'funnel'",
                                                                  "allowed: layered, hopper"});
}

}  // namespace
}  // namespace dilatant::test
