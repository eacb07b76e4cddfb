#pragma once
// The build's identity for --version: the project version and the `git describe` of
// the tree it was built from ("unknown" for a tree without git, e.g. a tarball).
#include <string>

namespace dilatant {

/// `git describe --tags --always --dirty` at build time, or "unknown".
const char* git_describe();

/// "PROGRAM VERSION (git DESCRIBE)", the line every executable prints for --version.
std::string version_line(const std::string& program);

/// For mains without CLI11 (Google Benchmark's): prints version_line and returns true
/// when an argument is --version.
bool print_version_if_asked(int argc, char** argv, const std::string& program);

}  // namespace dilatant
