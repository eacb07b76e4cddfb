// dilatant-analyze's options (analysis/analyze_options.hpp), in process: flags over
// --set over the TOML file, and every bad value refused with a ConfigError (or
// validate()'s std::invalid_argument) naming the source (flag, --set or file), the key,
// the value and what is allowed (issue 15: a word in --z-range said only "stod", a
// TOML value of the wrong type was silently the default).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analyze_options.hpp"
#include "dilatant/common/error.hpp"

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
  // The message of the error they give ("" if none).
  std::string error_of(std::vector<std::string> args, const std::string& toml = "") {
    try {
      resolve(std::move(args), toml);
    } catch (const InputError& e) {
      return e.what();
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
            toml_path + ": key 'analysis.cutoff_diameters' = '3': expected a number");
  EXPECT_EQ(error_of({}, "[analysis]\nthreads = 10000000000\n"),
            toml_path + ": key 'analysis.threads' = 10000000000: worker threads (0: all cores) must be an integer from 0 "
                        "to 1024");
  EXPECT_EQ(error_of({}, "[layered]\npositions = -1\n"),
            toml_path + ": key 'layered.positions' = -1: probe positions along z must be an integer from 1 to 100000");
  EXPECT_EQ(error_of({}, "analysis = 3\n"), toml_path + ": 'analysis' must be a table ([analysis])");
}

TEST_F(AnalyzeOptionsTest, UnknownKeysNameTheFileAndTheKnownOnes) {
  EXPECT_EQ(error_of({}, "[fit]\nbootstraps = 3\n"),
            toml_path + ": unknown key 'fit.bootstraps' (known keys here: fit.I_max, fit.I_min, fit.bootstrap, "
                        "fit.reference, fit.seed)");
}

TEST_F(AnalyzeOptionsTest, CountsBeyondTheirRange) {
  EXPECT_EQ(error_of({"--positions", "100000000"}),
            "--positions: key 'layered.positions' = 100000000: probe positions along z must be an integer from 1 to "
            "100000");
  EXPECT_EQ(error_of({}, "[fit]\nbootstrap = 4000000000\n"),
            toml_path + ": key 'fit.bootstrap' = 4000000000: bootstrap replicates must be an integer from 0 to 1000000");
  EXPECT_EQ(error_of({}, "[layered]\npoints_x = 0\n"),
            toml_path + ": key 'layered.points_x' = 0: probe points per position along x must be an integer from 1 to "
                        "1000");
}

TEST_F(AnalyzeOptionsTest, SetBetweenTheFileAndTheFlags) {
  const AnalysisConfig c = resolve({"--set", "fit.seed=9", "--set", "layered.points_x=4", "--bootstrap", "30"},
                                   "[fit]\nbootstrap = 20\nseed = 7\n");
  EXPECT_EQ(c.bootstrap.seed, 9u);
  EXPECT_EQ(c.layered.points_x, 4);
  EXPECT_EQ(c.bootstrap.replicates, 30u);
  EXPECT_EQ(error_of({"--set", "fit.seed=-1"}).rfind("--set: key 'fit.seed' = -1: ", 0), 0u);
}

}  // namespace
}  // namespace dilatant::analysis::test
