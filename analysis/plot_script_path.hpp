#pragma once
// Where dilatant-analyze finds plot_profiles.py by default: ../share/dilatant/ next to
// the executable's directory. That is the install prefix's share/ for an installed
// bin/dilatant-analyze, and the build tree's copy (analysis/CMakeLists.txt) for
// build/analysis/dilatant-analyze; no source-tree path is compiled in.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dilatant::analysis {

inline std::string default_plot_script() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "plot_profiles.py";  // no /proc: the working directory's, or --plot-script
  return std::filesystem::weakly_canonical(exe.parent_path() / ".." / "share" / "dilatant" / "plot_profiles.py",
                                           error)
      .string();
}

}  // namespace dilatant::analysis
