// tests/core/status_test.cpp: core/status.hpp — ok(), message() for every enumerator, and that
// both are usable in constant expressions (no allocation, no exceptions).
#include "liedyn/core/status.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

namespace liedyn {
namespace {

// Every enumerator, in declaration order (kOk = 0 ... kDiverged).
constexpr Status kAll[] = {
    Status::kOk,
    Status::kNotFinite,
    Status::kNotOnManifold,
    Status::kNearSingular,
    Status::kInvalidArgument,
    Status::kNotSymmetric,
    Status::kNotPositiveDefinite,
    Status::kSaturated,
    Status::kNoSolution,
    Status::kDiverged,
};

static_assert(std::is_same_v<std::underlying_type_t<Status>, std::uint8_t>);
static_assert(ok(Status::kOk), "ok() is constexpr");
static_assert(!ok(Status::kDiverged), "ok() is constexpr");
static_assert(message(Status::kOk)[0] != '\0', "message() is constexpr");

TEST(Status, OkOnlyForKOk) {
  for (const Status s : kAll) {
    SCOPED_TRACE(static_cast<int>(s));
    EXPECT_EQ(ok(s), s == Status::kOk);
  }
}

TEST(Status, EnumeratorsAreContiguousFromZero) {
  for (std::size_t i = 0; i < std::size(kAll); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kAll[i]), i);
  }
}

TEST(Status, EveryEnumeratorHasItsOwnNonEmptyMessage) {
  const char* unknown = message(static_cast<Status>(std::size(kAll)));
  for (std::size_t i = 0; i < std::size(kAll); ++i) {
    SCOPED_TRACE(i);
    const char* m = message(kAll[i]);
    ASSERT_NE(m, nullptr);
    EXPECT_GT(std::strlen(m), 1u);
    EXPECT_STRNE(m, unknown);  // every enumerator has a case of its own
    for (std::size_t j = 0; j < i; ++j) EXPECT_STRNE(m, message(kAll[j]));
  }
}

// kDiverged says what happened in a step, not only "did not converge" (a user reading it after an
// integrator blew up must learn that the step gave a non-finite state).
TEST(Status, DivergedMessageNamesTheStepAndTheSolver) {
  const std::string m = message(Status::kDiverged);
  EXPECT_NE(m.find("a step gave a non-finite state"), std::string::npos) << m;
  EXPECT_NE(m.find("step too large"), std::string::npos) << m;
  EXPECT_NE(m.find("did not converge"), std::string::npos) << m;
}

TEST(Status, OutOfRangeValueHasAFallbackMessage) {
  const char* m = message(static_cast<Status>(200));
  ASSERT_NE(m, nullptr);
  EXPECT_GT(std::strlen(m), 0u);
}

}  // namespace
}  // namespace liedyn
