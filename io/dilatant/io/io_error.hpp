#pragma once
// Every failure of the frame reader and writer is an IoError (common/dilatant/common/error.hpp):
// the message names the file and, where one is involved, the HDF5 object
// (e.g. "run.h5: /frames/0000000100/mass: ...").
#include "dilatant/common/error.hpp"  // IWYU pragma: export

namespace dilatant::io {

using IoError = dilatant::IoError;

}  // namespace dilatant::io
