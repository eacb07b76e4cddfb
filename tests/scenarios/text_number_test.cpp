// text::number and text::integer read with std::from_chars; they must accept and
// return exactly what std::stod / std::stoll over the whole word did (the readers'
// behaviour before), and refuse the rest with the message naming the word.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "dilatant/common/text_number.hpp"

namespace dilatant {
namespace {

// The previous implementation, as the reference: the whole word through stod.
bool stod_whole(const std::string& w, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(w, &used);
    return used == w.size() && std::isfinite(v);
  } catch (const std::exception&) {
    return false;
  }
}

std::string message_of(const std::string& w) {
  try {
    text::number("f.data", 3, w, "x");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TextNumber, AgreesWithStodBitForBit) {
  const char* words[] = {"0", "-0", "1", "+1", "0.0008", "-2.5e-3", "1E5", ".5", "5.", "1e-5", "+.25",
                         "0x1p3", "-0x1.8p1", "6.02214076e23", "0.1", "0.30000000000000004",
                         "1.7976931348623157e308", "2.2250738585072014e-308", "123456789012345678901234567890"};
  for (const char* w : words) {
    double expected = 0;
    ASSERT_TRUE(stod_whole(w, expected)) << w;
    const double got = text::number("f.data", 1, w);
    EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << w << ": " << got << " vs " << expected;
  }
}

// The one difference: stod refused subnormal values (glibc's strtod reports ERANGE
// for them); they are finite numbers, and from_chars reads them exactly.
TEST(TextNumber, SubnormalsAreNumbers) {
  double reference = 0;
  EXPECT_FALSE(stod_whole("4.9406564584124654e-324", reference));
  EXPECT_EQ(text::number("f.data", 1, "4.9406564584124654e-324"), std::nextafter(0.0, 1.0));
}

TEST(TextNumber, RefusesWhatStodRefusedNamingTheWord) {
  EXPECT_EQ(message_of("nan"), "f.data:3: x 'nan' is not a finite number");
  EXPECT_EQ(message_of("-inf"), "f.data:3: x '-inf' is not a finite number");
  EXPECT_EQ(message_of("1e400"), "f.data:3: x '1e400' is not a finite number");
  for (const char* w : {"", "1e", "1.5x", "abc", "+-1", "++1", "--1", "-+1", "0x", "1,5", "1 2", "+", "-", "0x-1"}) {
    double ignored = 0;
    EXPECT_FALSE(stod_whole(w, ignored)) << w;  // the reference refused it too
    EXPECT_EQ(message_of(w), std::string("f.data:3: x '") + w + "' is not a number") << w;
  }
}

TEST(TextNumber, IntegersAsStoll) {
  EXPECT_EQ(text::integer("f", 1, "42", "id"), 42);
  EXPECT_EQ(text::integer("f", 1, "+42", "id"), 42);
  EXPECT_EQ(text::integer("f", 1, "-7", "id"), -7);
  EXPECT_EQ(text::integer("f", 1, "9223372036854775807", "id"), 9223372036854775807LL);
  for (const char* w : {"", "1.5", "1e3", "+-1", "9223372036854775808", "0x10", "12a", " 1"}) {
    try {
      text::integer("f", 9, w, "atom id");
      ADD_FAILURE() << "accepted '" << w << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("f:9: atom id '") + w + "' is not an integer");
    }
  }
}

}  // namespace
}  // namespace dilatant
