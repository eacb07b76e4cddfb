#include "dilatant/version.hpp"

#include <cstdio>
#include <cstring>

namespace dilatant {

std::string version_line(const std::string& program) {
  return program + " " + DILATANT_VERSION + " (git " + git_describe() + ")";
}

bool print_version_if_asked(int argc, char** argv, const std::string& program) {
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--version") == 0) {
      std::printf("%s\n", version_line(program).c_str());
      return true;
    }
  }
  return false;
}

}  // namespace dilatant
