// Where a force pass's contacts read their state: against a brute-force search of the
// previous table, for random changes of the touching set, and the batch whose sources
// only look consecutive (a started and a separated contact inside it).
#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <vector>

#include "dilatant/engine/contact_sources.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {
namespace {

struct Sources {
  std::vector<int32_t> source, gone;
  std::vector<uint8_t> plain;
};

Sources sources_of(const std::vector<int32_t>& old_slots, const std::vector<int32_t>& new_slots) {
  std::vector<int32_t> separated, started;
  std::set_difference(old_slots.begin(), old_slots.end(), new_slots.begin(), new_slots.end(),
                      std::back_inserter(separated));
  std::set_difference(new_slots.begin(), new_slots.end(), old_slots.begin(), old_slots.end(),
                      std::back_inserter(started));
  Sources s;
  s.source.assign(new_slots.size(), -7);
  s.plain.assign(new_slots.size() / simd::width + 1, 9);
  contact_sources(old_slots.data(), old_slots.size(), separated.data(), separated.size(), started.data(),
                  started.size(), new_slots.size(), s.source.data(), s.plain.data(),
                  [&](std::size_t o) { s.gone.push_back(old_slots[o]); });
  return s;
}

TEST(ContactSources, EveryContactFindsItsPreviousEntryOrItsSlot) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    // A task's slots 0..299; the previous pass touched about a third, this one changes
    // a few (or, every tenth trial, most) of them.
    const double change = trial % 10 == 0 ? 0.6 : 0.03;
    std::vector<int32_t> old_slots, new_slots;
    std::bernoulli_distribution touching(0.35), flips(change);
    for (int32_t k = 0; k < 300; ++k) {
      const bool before = touching(rng);
      const bool now = flips(rng) ? !before : before;
      if (before) old_slots.push_back(k);
      if (now) new_slots.push_back(k);
    }
    const Sources s = sources_of(old_slots, new_slots);
    std::vector<int32_t> expected_gone;
    for (std::size_t c = 0; c < new_slots.size(); ++c) {
      const auto it = std::lower_bound(old_slots.begin(), old_slots.end(), new_slots[c]);
      const int32_t expected = it != old_slots.end() && *it == new_slots[c] ? static_cast<int32_t>(it - old_slots.begin()) : -1;
      ASSERT_EQ(s.source[c], expected) << "trial " << trial << ", contact " << c;
    }
    std::set_difference(old_slots.begin(), old_slots.end(), new_slots.begin(), new_slots.end(),
                        std::back_inserter(expected_gone));
    EXPECT_EQ(s.gone, expected_gone);
    for (std::size_t b = 0; (b + 1) * simd::width <= new_slots.size(); ++b) {
      bool consecutive = true;
      for (std::size_t l = 0; l < simd::width; ++l)
        consecutive = consecutive && s.source[b * simd::width + l] == s.source[b * simd::width] + static_cast<int32_t>(l) &&
                      s.source[b * simd::width + l] >= 0;
      EXPECT_EQ(s.plain[b] != 0, consecutive) << "trial " << trial << ", batch " << b;
    }
  }
}

TEST(ContactSources, ABatchThatOnlyLooksConsecutiveIsNotPlain) {
  if (simd::width < 4) GTEST_SKIP() << "needs batches of four or more";
  // Previous table: slots 0, 2, 4, ..., 2w. Now slot 1 starts (source -1) and slot 2
  // has separated, so the first batch's sources are 0, -1, 2, 3, ..., w - 1: its ends
  // differ by w - 1, as a run's would.
  const int w = static_cast<int>(simd::width);
  std::vector<int32_t> old_slots, new_slots;
  for (int32_t k = 0; k <= w; ++k) old_slots.push_back(2 * k);  // 0, 2, 4, ...
  new_slots.push_back(0);
  new_slots.push_back(1);  // starts now: between the entries of slots 0 and 2
  for (int32_t k = 2; k <= w; ++k) new_slots.push_back(2 * k);  // slot 2 separated
  const Sources s = sources_of(old_slots, new_slots);
  ASSERT_EQ(s.source[0], 0);
  ASSERT_EQ(s.source[1], -1);
  ASSERT_EQ(s.source[static_cast<std::size_t>(w - 1)], w - 1);  // the ends look like a run of w
  EXPECT_EQ(s.plain[0], 0);
  EXPECT_EQ(s.gone, std::vector<int32_t>{2});
}

}  // namespace
}  // namespace dilatant
