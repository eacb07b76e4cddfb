// libFuzzer target: the LIGGGHTS data file reader (box.import_data). Any exception
// but dilatant::InputError is a bug; so is a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "dilatant/common/error.hpp"
#include "dilatant/scenarios/lammps_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    dilatant::read_data_file(in, "fuzz.data");
  } catch (const dilatant::InputError&) {
  }
  return 0;
}
