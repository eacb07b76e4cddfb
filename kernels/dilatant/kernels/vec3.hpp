#pragma once
// Vec3<T> lives in common/ (the lowest layer); kept so kernel code includes it from here.
#include "dilatant/common/vec3.hpp"  // IWYU pragma: export
