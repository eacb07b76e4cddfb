// --reference-fits reads any valid JSON layout of the constants: dilatant-analyze's own
// fits.json, the campaign's constants.json, a flat object; errors name file and key.
#include <exception>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

#include "dilatant/analysis/pipeline.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis {
namespace {
using test::ScratchDir;

std::string message_of(const std::string& path) {
  try {
    read_reference_fits(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ReferenceFits, ReadsTheCampaignConstants) {
  // The committed file the README points users to (value/uncertainty objects).
  const ReferenceConstants r = read_reference_fits(DILATANT_SOURCE_DIR "/docs/reproduction/constants.json");
  EXPECT_NEAR(r.phi_c, 0.594, 0.01);
  EXPECT_NEAR(r.mu_s, 0.38, 0.02);
  EXPECT_GT(r.mu_2, r.mu_s);
  EXPECT_GT(r.I_0, 0.0);
}

TEST(ReferenceFits, AnyWhitespaceAndLayout) {
  ScratchDir dir;
  std::ofstream(dir.file("flat.json")) << "{ \"phi_c\" :0.6,\n\t\"A\"\n:\n0.1 , \"mu_s\" : 3e-1, \"mu_2\":1, \"I_0\" : 0.5 }";
  const ReferenceConstants r = read_reference_fits(dir.file("flat.json"));
  EXPECT_DOUBLE_EQ(r.phi_c, 0.6);
  EXPECT_DOUBLE_EQ(r.A, 0.1);
  EXPECT_DOUBLE_EQ(r.mu_s, 0.3);
  EXPECT_DOUBLE_EQ(r.mu_2, 1.0);
  EXPECT_DOUBLE_EQ(r.I_0, 0.5);
  // fits.json nests the constants per fit; "A" elsewhere in the file must not be taken.
  std::ofstream(dir.file("fits.json"))
      << R"({"series": [{"name": "A"}], "phi_I": {"status": "ok", "phi_c": 0.59, "A": 0.13},
            "mu_I": {"mu_s": 0.37, "mu_2": 1.1, "I_0": 0.8}})";
  const ReferenceConstants f = read_reference_fits(dir.file("fits.json"));
  EXPECT_DOUBLE_EQ(f.A, 0.13);
  EXPECT_DOUBLE_EQ(f.I_0, 0.8);
}

TEST(ReferenceFits, ErrorsNameTheFileAndTheKey) {
  ScratchDir dir;
  const std::string missing = dir.file("missing.json"), text = dir.file("text.json"), bad = dir.file("bad.json"),
                    null = dir.file("null.json");
  std::ofstream(missing) << R"({"phi_c": 0.6, "A": 0.1, "mu_s": 0.3, "mu_2": 1})";
  std::ofstream(text) << R"({"phi_c": "0.6", "A": 0.1, "mu_s": 0.3, "mu_2": 1, "I_0": 0.5})";
  std::ofstream(bad) << R"({"phi_c": 0.6,)";
  std::ofstream(null) << R"({"phi_I": {"phi_c": 0.6, "A": 0.1}, "mu_I": {"mu_s": null, "mu_2": 1, "I_0": 1}})";
  EXPECT_NE(message_of(missing).find(missing + ": no \"I_0\""), std::string::npos) << message_of(missing);
  EXPECT_NE(message_of(text).find("\"phi_c\" is string \"0.6\", expected a number"), std::string::npos)
      << message_of(text);
  EXPECT_NE(message_of(bad).find(bad + ": not valid JSON"), std::string::npos) << message_of(bad);
  EXPECT_NE(message_of(null).find("\"mu_I.mu_s\" is null"), std::string::npos) << message_of(null);
  EXPECT_NE(message_of(dir.file("absent.json")).find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace dilatant::analysis
