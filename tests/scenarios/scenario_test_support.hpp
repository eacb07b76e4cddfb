#pragma once
// Runs scenario executables in a fresh directory per test and reads what they wrote.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace dilatant::test {

/// A scratch directory named after the running test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("dilatant_scen_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct Result {
  int exit_code = -1;
  std::string err;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string program_path(const std::string& program) { return std::string(DILATANT_BIN_DIR) + "/" + program; }

/// Runs a shell command; captures stderr.
inline Result run_command(const ScratchDir& dir, const std::string& command) {
  const std::string err = dir / "stderr.txt";
  const std::string cmd = command + " > /dev/null 2> " + err;
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err);
  return r;
}

/// Runs bin/<program> with arguments; captures stderr.
/// The bed cache is the scratch directory's own (never the user's ~/.cache/dilatant).
inline Result run(const ScratchDir& dir, const std::string& program, const std::string& args) {
  return run_command(dir, "DILATANT_CACHE_DIR=" + (dir / "cache") + " " + program_path(program) + " " + args);
}

// Tiny cases: a 4 x 4 mm cell of 400 particles settles and runs in about a second.
inline const char* small_cell(const std::string& name) {
  static std::string s;
  s = "--set particles.count=400 --set " + name + ".length_x=4e-3 --set " + name + ".length_y=4e-3 --quiet";
  return s.c_str();
}

}  // namespace dilatant::test
