#pragma once
// Where each of a force pass's touching contacts reads its state (PairStateView::source
// and plain in pair_kernel.hpp): the previous pass's contact table, or its slot.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "dilatant/kernels/simd.hpp"

namespace dilatant {

// Where this pass's `count` contacts find their state (PairStateView::source, plain):
// the previous table's old_slot[0, old_count) less the separated slots, with the
// started ones (source -1) merged in, all in slot order. Between those events the
// sources are runs of consecutive entries. gone(o) is called for each separated entry o.
template <class Gone>
inline void contact_sources(const int32_t* old_slot, std::size_t old_count, const int32_t* separated,
                            std::size_t separated_count, const int32_t* started, std::size_t started_count,
                            std::size_t count,
                            int32_t* source, uint8_t* plain, const Gone& gone) {
  constexpr int32_t none = std::numeric_limits<int32_t>::max();
  std::size_t o = 0, c = 0, d = 0, b = 0;
  for (;;) {
    const int32_t leaving = d < separated_count ? separated[d] : none;
    const int32_t joining = b < started_count ? started[b] : none;
    const int32_t next = std::min(leaving, joining);
    // The unchanged contacts before the next event.
    const std::size_t run = next == none ? old_count - o
                                         : static_cast<std::size_t>(
                                               std::lower_bound(old_slot + o, old_slot + old_count, next) - (old_slot + o));
    for (std::size_t q = 0; q < run; ++q) source[c + q] = static_cast<int32_t>(o + q);
    o += run, c += run;
    if (next == none) break;
    if (next == leaving) {  // old_slot[o] == leaving
      gone(o);
      ++o, ++d;
    } else {  // the contact c starts now
      source[c++] = -1;
      ++b;
    }
  }
  // A batch is plain when its sources are consecutive (a started contact, -1, and a
  // separated one between two entries could fake that: they are cleared).
  constexpr std::size_t lanes = simd::width;
  for (std::size_t q = 0; q * lanes + lanes <= count; ++q) {
    const int32_t first = source[q * lanes];
    plain[q] = first >= 0 && source[q * lanes + lanes - 1] == first + static_cast<int32_t>(lanes) - 1;
  }
  for (std::size_t q = 0; q < count; ++q)
    if (source[q] < 0) plain[q / lanes] = 0;
}

}  // namespace dilatant
