/// \file
/// liedyn/core/assert.hpp: debug-only precondition checks (like DRAKE_ASSERT).
/// LIEDYN_ASSERT(cond) aborts in debug builds (NDEBUG undefined) and compiles to nothing
/// otherwise. Run-time failures that depend on user data are reported with a Status instead.
#pragma once

#include <cassert>

/// \def LIEDYN_ASSERT(cond)
/// Debug-only precondition check: assert(cond) when NDEBUG is not defined, nothing (not even
/// an evaluation of cond) when it is. Not for failures that depend on user data: those return
/// a Status.
#ifdef NDEBUG
#define LIEDYN_ASSERT(cond) static_cast<void>(0)
#else
#define LIEDYN_ASSERT(cond) assert(cond)
#endif
