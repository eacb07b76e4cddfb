// libFuzzer target: dilatant-analyze's options, read as the program reads them
// (analysis/analyze_options.hpp). The input is a TOML file (given as --config),
// then a line "%%", then command-line arguments, one per line. Errors the program
// reports (CLI::Error from the parser, dilatant::InputError -- ConfigError -- from the
// keys, std::invalid_argument from validate()) are fine; any other exception, a crash
// or a sanitizer report is a bug.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analyze_options.hpp"
#include "dilatant/common/error.hpp"

namespace {

// The TOML part goes to a file of this process's own (--config wants a file).
const std::string& config_path() {
  static const std::string path = "/tmp/fuzz_analysis_options-" + std::to_string(::getpid()) + ".toml";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find("\n%%\n");
  std::ofstream(config_path(), std::ios::binary | std::ios::trunc) << input.substr(0, split);
  std::vector<std::string> words{"dilatant-analyze"};
  if (split != std::string::npos) {
    std::size_t at = split + 4;
    while (at <= input.size()) {
      const std::size_t end = std::min(input.find('\n', at), input.size());
      words.push_back(input.substr(at, end - at));
      at = end + 1;
    }
  }
  words.push_back("--config");
  words.push_back(config_path());
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());

  CLI::App app{"fuzz"};
  const dilatant::analysis::AnalyzeOptions options(app, "plot_profiles.py");
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    options.resolve();
  } catch (const CLI::Error&) {
  } catch (const dilatant::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
