/// \file
/// liedyn/core/status.hpp: the one error type of liedyn.
/// Nothing in liedyn throws. Every call that can fail on user data returns a Status (marked
/// [[nodiscard]]: ignoring it warns) and writes its result only when the status is kOk.
/// Usable under -fno-exceptions -fno-rtti; message() is a constexpr lookup (no allocation).
#pragma once

#include <cstdint>

/// `[[nodiscard]]`, as a macro because clang-format 14 mangles
/// `enum class [[nodiscard]] Status : ...` (docs/style.md#build-hygiene).
#define LIEDYN_NODISCARD [[nodiscard]]

namespace liedyn {

/// The result of every liedyn call that can fail on user data (nothing in liedyn throws).
/// [[nodiscard]]: ignoring a returned Status warns. A call that returns anything but kOk
/// leaves its outputs untouched, except where its documentation says otherwise (kSaturated,
/// and reports such as TrimReport that are always written).
enum class LIEDYN_NODISCARD Status : std::uint8_t {
  kOk = 0,             ///< Success: the outputs are written.
  kNotFinite,          ///< a NaN or an infinity in a state, an input or a parameter
  kNotOnManifold,      ///< a group element off the group beyond the tolerance (R not a rotation)
  kNearSingular,       ///< a matrix to be inverted or factorised is (numerically) singular
  kInvalidArgument,    ///< a value out of its documented range (dt <= 0, m <= 0, ...)
  kNotSymmetric,       ///< an inertia or added-mass matrix that is not symmetric
  kNotPositiveDefinite,  ///< an inertia that is not positive definite
  kSaturated,          ///< a command was clipped to its limits (the result is still usable)
  kNoSolution,         ///< a solver (trim, ...) found no solution
  kDiverged,           ///< a step gave a non-finite state, or an iterative solver did not converge
};

/// True when `s` is Status::kOk.
constexpr bool ok(Status s) noexcept { return s == Status::kOk; }

/// A fixed, human-readable description of `s` (static storage, never allocates).
constexpr const char* message(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNotFinite: return "non-finite value (NaN or infinity) in the input";
    case Status::kNotOnManifold: return "group element is off the group beyond the tolerance";
    case Status::kNearSingular: return "matrix is numerically singular";
    case Status::kInvalidArgument: return "argument out of its valid range";
    case Status::kNotSymmetric: return "matrix is not symmetric";
    case Status::kNotPositiveDefinite: return "matrix is not positive definite";
    case Status::kSaturated: return "command saturated at its limits";
    case Status::kNoSolution: return "no solution exists for the request";
    case Status::kDiverged:
      return "diverged: a step gave a non-finite state (step too large, or the model blew up), "
             "or an iterative solver did not converge";
  }
  return "unknown status";
}

}  // namespace liedyn
