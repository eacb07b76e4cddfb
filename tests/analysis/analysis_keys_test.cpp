// dilatant-analyze's options through the shared Config: the TOML sections and --set
// reach AnalysisConfig, and a bad value is refused naming its source, key and range.
#include <gtest/gtest.h>

#include <string>

#include "dilatant/analysis/analysis_keys.hpp"

namespace dilatant::analysis::test {
namespace {

Config analysis_keys() {
  Config c;
  add_analysis_keys(c);
  return c;
}

TEST(AnalysisKeys, DefaultsAreThoseOfAnalysisConfig) {
  AnalysisConfig read;
  read.cutoff = 1.0;  // apply_keys must clear what the keys leave unset
  read.layered.z_min = 0.5;
  apply_keys(analysis_keys(), read);
  const AnalysisConfig d;
  EXPECT_EQ(read.layout, d.layout);
  EXPECT_FALSE(read.cutoff.has_value());
  EXPECT_FALSE(read.layered.z_min.has_value());
  EXPECT_EQ(read.layered.positions, d.layered.positions);
  EXPECT_EQ(read.bootstrap.replicates, d.bootstrap.replicates);
  EXPECT_EQ(read.fit_I_max, d.fit_I_max);
}

TEST(AnalysisKeys, TomlAndSetReachTheOptions) {
  Config c = analysis_keys();
  c.load_text("[analysis]\nlayout = \"hopper\"\ncutoff = 2e-3\nwindow = \"-20:\"\n"
              "[layered]\nz_min = 0.001\nz_max = 0.009\n[fit]\nbootstrap = 20\n",
              "a.toml");
  c.assign("hopper.points_y=6");
  AnalysisConfig read;
  apply_keys(c, read);
  EXPECT_EQ(read.layout, LayoutKind::hopper);
  ASSERT_TRUE(read.cutoff.has_value());
  EXPECT_EQ(*read.cutoff, 2e-3);
  EXPECT_EQ(read.window.first, -20);
  EXPECT_EQ(read.layered.z_min.value_or(0), 0.001);
  EXPECT_EQ(read.layered.z_max.value_or(0), 0.009);
  EXPECT_EQ(read.bootstrap.replicates, 20u);
  EXPECT_EQ(read.hopper.points_y, 6);
}

TEST(AnalysisKeys, RefusalsNameSourceKeyValueAndRange) {
  Config c = analysis_keys();
  try {
    c.assign("layered.points_x=0");
    FAIL() << "points_x = 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--set: key 'layered.points_x' = 0: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("from 1 to 1000"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().key, "layered.points_x");
  }
  EXPECT_THROW(c.load_text("[analysis]\ncutof_diameters = 3.0\n", "typo.toml"), ConfigError);
  c.assign("analysis.window=nonsense");
  AnalysisConfig read;
  try {
    apply_keys(c, read);
    FAIL() << "window 'nonsense' accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'analysis.window'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dilatant::analysis::test
