#pragma once
// Convenience header: all core value types.

#include "autodrive/core/angles.hpp"
#include "autodrive/core/command.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/path.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/core/state.hpp"
#include "autodrive/core/time.hpp"
