#pragma once
// SimulationError is one of the project's errors (common/dilatant/common/error.hpp).
#include "dilatant/common/error.hpp"  // IWYU pragma: export
