// dilatant-analyze's options (analysis/app/analyze_options.hpp), in process: flags over
// the TOML file, and every bad value refused with std::invalid_argument naming the
// option (flag, or file and key), the value and what is allowed (issue 15: a word in
// --z-range said only "stod", a TOML value of the wrong type was silently the default).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analyze_options.hpp"

namespace dilatant::analysis::test {
namespace {

class AnalyzeOptionsTest : public ::testing::Test {
 protected:
  void TearDown() override { std::remove(toml_path.c_str()); }

  // The configuration from these arguments (after "frames --out out") and TOML text.
  AnalysisConfig resolve(std::vector<std::string> args, const std::string& toml = "") {
    std::vector<std::string> words{"dilatant-analyze", "/dev/null", "--out", "out"};
    if (!toml.empty()) {
      std::ofstream(toml_path) << toml;
      words.push_back("--config");
      words.push_back(toml_path);
    }
    words.insert(words.end(), args.begin(), args.end());
    std::vector<const char*> argv;
    for (const std::string& w : words) argv.push_back(w.c_str());
    CLI::App app{"test"};
    const AnalyzeOptions options(app, "plot_profiles.py");
    app.parse(static_cast<int>(argv.size()), argv.data());
    return options.resolve();
  }
  // The message of the std::invalid_argument they give ("" if none).
  std::string error_of(std::vector<std::string> args, const std::string& toml = "") {
    try {
      resolve(std::move(args), toml);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }

  std::string toml_path = (std::filesystem::temp_directory_path() /
                           ("dilatant_options_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                            "_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".toml"))
                              .string();
};

TEST_F(AnalyzeOptionsTest, FlagsOverTheTomlFile) {
  const AnalysisConfig c = resolve({"--positions", "12", "--z-range", "0.001:0.009", "--seed", "5"},
                                   "[layered]\npositions = 40\npoints_x = 3\n[fit]\nbootstrap = 20\nseed = 7\n");
  EXPECT_EQ(c.layered.positions, 12u);
  EXPECT_EQ(c.layered.points_x, 3);
  EXPECT_EQ(c.bootstrap.replicates, 20u);
  EXPECT_EQ(c.bootstrap.seed, 5u);
  EXPECT_EQ(*c.layered.z_min, 0.001);
  EXPECT_EQ(*c.layered.z_max, 0.009);
}

TEST_F(AnalyzeOptionsTest, ZRangeThatIsNotTwoFiniteNumbers) {
  EXPECT_EQ(error_of({"--z-range", "abc:2"}), "--z-range 'abc:2': 'abc' is not a finite number (want z_min:z_max in m)");
  EXPECT_EQ(error_of({"--z-range", "0:1e999"}), "--z-range '0:1e999': '1e999' is not a finite number (want z_min:z_max in m)");
  EXPECT_EQ(error_of({"--z-range", "0:1x"}), "--z-range '0:1x': '1x' is not a finite number (want z_min:z_max in m)");
  EXPECT_EQ(error_of({"--z-range", "0.5"}), "--z-range '0.5' is not z_min:z_max (in m)");
}

TEST_F(AnalyzeOptionsTest, TomlValuesOfTheWrongTypeAreNamed) {
  EXPECT_EQ(error_of({}, "[analysis]\ncutoff_diameters = \"3\"\n"),
            "config " + toml_path + ": [analysis] cutoff_diameters = '3': must be a number");
  EXPECT_EQ(error_of({}, "[analysis]\nthreads = 10000000000\n"),
            "config " + toml_path + ": [analysis] threads = 10000000000: must be an integer from -2147483648 to 2147483647");
  EXPECT_EQ(error_of({}, "[layered]\npositions = -1\n"),
            "config " + toml_path + ": [layered] positions = -1: must be a non-negative integer");
  EXPECT_EQ(error_of({}, "analysis = 3\n"), "config " + toml_path + ": 'analysis' must be a table ([analysis])");
}

TEST_F(AnalyzeOptionsTest, UnknownKeysNameTheFileAndTheKnownOnes) {
  EXPECT_EQ(error_of({}, "[fit]\nbootstraps = 3\n"),
            "config " + toml_path + ": unknown key 'bootstraps' in [fit] (known: I_max, I_min, bootstrap, reference, seed)");
}

TEST_F(AnalyzeOptionsTest, CountsBeyondTheirRange) {
  EXPECT_EQ(error_of({"--positions", "100000000"}), "--positions ([layered] positions) = 100000000: allowed 1 to 100000");
  EXPECT_EQ(error_of({}, "[fit]\nbootstrap = 4000000000\n"),
            "--bootstrap ([fit] bootstrap) = 4000000000: allowed 0 to 1000000");
  EXPECT_EQ(error_of({}, "[layered]\npoints_x = 0\n"), "[layered] points_x = 0: allowed 1 to 1000");
}

}  // namespace
}  // namespace dilatant::analysis::test
