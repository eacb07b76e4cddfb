#pragma once
// Numbers in text input files (LAMMPS dumps and data files): the whole word must be
// the number, finite; every failure is an InputError "FILE:LINE: ..." naming the word.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>

#include "dilatant/common/error.hpp"

namespace dilatant::text {

/// Throws InputError "PATH:LINE: WHAT".
[[noreturn]] inline void fail(const std::string& path, std::size_t line, const std::string& what,
                              const std::string& value = "") {
  throw InputError(path + ":" + std::to_string(line) + ": " + what, {path, "", line, value});
}

namespace detail {
// The number std::stod / std::stoll would read from the whole of `word`, with
// std::from_chars (no locale, no allocation: a 53,125-particle data file has
// 690,000 numbers). Same results: both round correctly. stod's extras are kept: a
// leading '+' (not before a sign) and hexadecimal; it skips leading whitespace,
// which a whole word never has. ok: parsed the whole word; range: too large.
struct Parsed {
  bool ok, range;
};
inline std::string_view unsigned_part(std::string_view w) {
  if (w.size() > 1 && w[0] == '+' && w[1] != '-' && w[1] != '+') w.remove_prefix(1);
  return w;
}
inline Parsed parse(std::string_view w, double& v) {
  const std::string_view u = unsigned_part(w);
  const bool negative = !u.empty() && u[0] == '-';
  const std::string_view digits = negative ? u.substr(1) : u;
  if (digits.size() > 1 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
    // Hexadecimal, which from_chars reads only without its "0x".
    const std::string_view hex = digits.substr(2);
    if (hex.empty() || hex[0] == '-' || hex[0] == '+') return {false, false};
    const auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), v, std::chars_format::hex);
    if (negative) v = -v;
    return {end == hex.data() + hex.size() && ec != std::errc::invalid_argument, ec == std::errc::result_out_of_range};
  }
  const auto [end, ec] = std::from_chars(u.data(), u.data() + u.size(), v);
  return {end == u.data() + u.size() && ec != std::errc::invalid_argument, ec == std::errc::result_out_of_range};
}
}  // namespace detail

/// `word` as a finite double; `what` names it in the message ("mass '-x' is not a
/// number"), or is empty ("'-x' is not a number").
inline double number(const std::string& path, std::size_t line, const std::string& word, const std::string& what = "") {
  double v = 0;
  const detail::Parsed r = detail::parse(word, v);
  if (r.ok && !r.range && std::isfinite(v)) return v;
  const std::string quoted = (what.empty() ? "'" : what + " '") + word + "'";
  fail(path, line, quoted + (r.ok ? " is not a finite number" : " is not a number"), word);
}

/// `word` as a whole integer (decimal digits, an optional sign).
inline long long integer(const std::string& path, std::size_t line, const std::string& word, const std::string& what) {
  const std::string_view u = detail::unsigned_part(word);
  long long v = 0;
  const auto [end, ec] = std::from_chars(u.data(), u.data() + u.size(), v);
  if (ec == std::errc{} && end == u.data() + u.size()) return v;
  fail(path, line, what + " '" + word + "' is not an integer", word);
}

}  // namespace dilatant::text
