#pragma once
// Numbers in text input files (LAMMPS dumps and data files): the whole word must be
// the number, finite; every failure is an InputError "FILE:LINE: ..." naming the word.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "dilatant/common/error.hpp"

namespace dilatant::text {

/// Throws InputError "PATH:LINE: WHAT".
[[noreturn]] inline void fail(const std::string& path, std::size_t line, const std::string& what,
                              const std::string& value = "") {
  throw InputError(path + ":" + std::to_string(line) + ": " + what, {path, "", line, value});
}

/// `word` as a finite double; `what` names it in the message ("mass '-x' is not a
/// number"), or is empty ("'-x' is not a number").
inline double number(const std::string& path, std::size_t line, const std::string& word, const std::string& what = "") {
  const std::string quoted = (what.empty() ? "'" : what + " '") + word + "'";
  try {
    std::size_t used = 0;
    const double v = std::stod(word, &used);
    if (used == word.size()) {
      if (!std::isfinite(v)) fail(path, line, quoted + " is not a finite number", word);
      return v;
    }
  } catch (const std::out_of_range&) {
    fail(path, line, quoted + " is not a finite number", word);
  } catch (const std::invalid_argument&) {
  }
  fail(path, line, quoted + " is not a number", word);
}

/// `word` as a whole integer (decimal digits, an optional sign).
inline long long integer(const std::string& path, std::size_t line, const std::string& word, const std::string& what) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(word, &used);
    if (used == word.size()) return v;
  } catch (const std::exception&) {
  }
  fail(path, line, what + " '" + word + "' is not an integer", word);
}

}  // namespace dilatant::text
