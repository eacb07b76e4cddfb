// libFuzzer target: the engine checkpoint loader and the run state parser, what
// --resume reads. The input is a checkpoint without its checksum; the target appends
// the right one, so that the fuzzer explores the loaders' consistency checks rather
// than the checksum (which turns away any random corruption). The first byte picks
// the reader; the run state gets the rest as text with a valid checksum line.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/run_state.hpp"

namespace {

// The simulation a seed checkpoint came from (fuzz/make_seeds.sh): a 2 mm periodic
// box, one material, no walls.
dilatant::Simulation fresh_simulation() {
  dilatant::Domain domain;
  domain.lo = {0, 0, 0};
  domain.hi = {0.004, 0.004, 0.004};
  domain.periodic = {true, true, true};
  dilatant::SimulationSettings settings;
  settings.timestep = 1e-6;
  settings.skin = 1e-4;
  return dilatant::Simulation(domain, {dilatant::Material{}}, settings);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const char* body = reinterpret_cast<const char*>(data + 1);
  const std::size_t n = size - 1;
  try {
    if (data[0] % 2 == 0) {
      std::vector<char> bytes(body, body + n);
      const uint64_t sum = dilatant::checkpoint_checksum(bytes.data(), bytes.size());
      const char* s = reinterpret_cast<const char*>(&sum);
      bytes.insert(bytes.end(), s, s + sizeof sum);
      dilatant::BinaryReader reader(std::move(bytes), "fuzz.engine");
      dilatant::Simulation sim = fresh_simulation();
      sim.load_checkpoint(reader);
    } else {
      std::string text(body, n);
      char line[40];
      std::snprintf(line, sizeof line, "# checksum %016llx\n",
                    static_cast<unsigned long long>(dilatant::checkpoint_checksum(text.data(), text.size())));
      const dilatant::RunState state = dilatant::RunState::parse(text + line, "fuzz.state");
      state.domain();
      state.walls();
    }
  } catch (const dilatant::Error&) {
  }
  return 0;
}
