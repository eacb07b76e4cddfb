// libFuzzer target: the TOML configuration (every scenario's keys, the box's here),
// read as a scenario reads --config, then the derived run parameters. Any exception
// but ConfigError is a bug; so is a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dilatant/scenarios/box.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/scenarios/run_parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dilatant;
  static const auto box = make_box();
  Config config;
  add_common_keys(config);
  box->add_keys(config);
  try {
    config.load_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    const RunParameters params = derive_run_parameters(config);
    box->check(config, params);
    Config again;  // the resolved TOML reads back
    add_common_keys(again);
    box->add_keys(again);
    again.load_text(config.to_toml(), "resolved.toml");
  } catch (const ConfigError&) {
  }
  return 0;
}
