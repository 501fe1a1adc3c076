/// \file
/// liedyn/sim/monte_carlo.hpp: seeded Monte Carlo trials on T threads, and percentiles of a
/// metric over their results (docs/simulation.md#the-monte-carlo-runner).
///
/// run_trials(seeds, T, trial, results, statuses) runs trial(seed, results[seed - seeds.first])
/// for every seed of the half-open range [first, end) on T threads (std::thread; the calling
/// thread is one of them). Seeds are handed out one at a time from an atomic counter (dynamic
/// scheduling: a slow trial does not hold a thread's share back), but each result lands at the
/// index of its seed and each trial sees only its seed, so the results are the same bits for
/// any T and any interleaving, provided the trial is a function of its seed alone (its own
/// RandomStream(seed, stream) for each random source, no state shared between trials). A
/// campaign of seeds [A, B) can therefore be cut into ranges run on different machines
/// ([0, 10) = [0, 4) + [4, 10), shard() below) and concatenated.
/// Allocation: the runner allocates nothing per trial; it keeps its T - 1 std::thread objects in
/// a fixed array on its own stack, and creating a thread allocates that thread's stack and its
/// small start-up record (the C++ library's, once per thread per call, not per trial). Creating
/// a thread can fail only if the system is out of threads; under exceptions that ends in
/// std::terminate (the function is noexcept), under -fno-exceptions in abort. Where the C++
/// library has no threads (a bare-metal newlib toolchain), every trial runs on the calling
/// thread, with the same results.
/// Percentiles (percentile_of_sorted, percentiles): nearest rank, x_(ceil(p n / 100)) with
/// p = 0 giving x_(1) (the definition of NIST's e-Handbook and of Hyndman & Fan's type 1
/// without interpolation); or linear interpolation between closest ranks, h = (n - 1) p / 100,
/// x_(floor h + 1) + (h - floor h)(x_(floor h + 2) - x_(floor h + 1)) (Hyndman & Fan type 7, the
/// default of NumPy and R). Source: R. J. Hyndman, Y. Fan, "Sample quantiles in statistical
/// packages", The American Statistician 50(4), 361-365 (1996).
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "liedyn/core/status.hpp"

// std::thread exists unless the C++ library was built without threads (libstdc++ for bare-metal
// newlib targets defines no std::thread then).
#if defined(__GLIBCXX__) && !defined(_GLIBCXX_HAS_GTHREADS)
/// 1 where std::thread exists; 0 on a bare-metal C++ library without threads, where
/// run_trials() runs every trial on the calling thread.
#define LIEDYN_HAS_THREADS 0
#else
/// 1 where std::thread exists; 0 on a bare-metal C++ library without threads, where
/// run_trials() runs every trial on the calling thread.
#define LIEDYN_HAS_THREADS 1
#include <thread>
#endif

namespace liedyn {

/// The half-open seed range [first, end) of a campaign or of one shard of it.
struct SeedRange {
  std::uint64_t first = 0;  ///< first seed
  std::uint64_t end = 0;    ///< one past the last seed
  /// The number of seeds (0 when end <= first).
  constexpr std::uint64_t size() const noexcept { return end > first ? end - first : 0; }
};

/// The most threads run_trials() takes (the calling thread included).
inline constexpr unsigned kMaxTrialThreads = 256;

/// Shard `index` of `count` contiguous, near-equal shards of `range` (the first
/// size % count shards one seed longer): shard(r, c, 0) + ... + shard(r, c, c - 1) = r.
/// kInvalidArgument for count == 0, index >= count or an empty range; out untouched then.
inline Status shard(const SeedRange& range, std::uint64_t count, std::uint64_t index,
                    SeedRange& out) noexcept {
  if (count == 0 || index >= count || range.size() == 0) return Status::kInvalidArgument;
  const std::uint64_t n = range.size();
  const std::uint64_t base = n / count;
  const std::uint64_t extra = n % count;
  const std::uint64_t begin = index * base + (index < extra ? index : extra);
  const std::uint64_t len = base + (index < extra ? 1 : 0);
  out.first = range.first + begin;
  out.end = out.first + len;
  return Status::kOk;
}

/// Runs trial(seed, results[seed - seeds.first]) for each seed of `seeds` on `threads` threads
/// (file comment). Each result is value-initialised (Result{}) before its trial, so a trial that
/// writes only part of it still gives the same bits for any T. `statuses` (may be null) receives
/// each trial's Status at the same index. The trial is called concurrently from several
/// threads: it must be safe to (it is taken by const reference; typically a lambda capturing
/// only read-only configuration).
///   Status trial(std::uint64_t seed, Result& out) noexcept   (noexcept: checked)
/// \return kInvalidArgument for threads == 0 or > kMaxTrialThreads, an empty range or a null
/// `results`, with nothing run; else kOk if every trial returned kOk, or the Status of the
/// failing trial with the lowest seed (all trials are run either way).
template <typename Result, typename Trial>
Status run_trials(const SeedRange& seeds, unsigned threads, const Trial& trial, Result* results,
                  Status* statuses = nullptr) noexcept {
  static_assert(noexcept(trial(std::declval<std::uint64_t>(), std::declval<Result&>())),
                "run_trials: the trial must be noexcept: "
                "Status trial(std::uint64_t seed, Result& out) noexcept");
  if (threads == 0 || threads > kMaxTrialThreads || seeds.size() == 0 || results == nullptr) {
    return Status::kInvalidArgument;
  }
  const std::uint64_t n = seeds.size();
  // The lowest failing index and its Status, packed as (index << 8) | status so that one
  // atomic minimum keeps both; indices beyond 2^56 trials are not expected.
  constexpr std::uint64_t kNone = ~std::uint64_t{0};
  std::atomic<std::uint64_t> next{0};
  std::atomic<std::uint64_t> first_failure{kNone};
  const auto work = [&]() noexcept {
    for (;;) {
      const std::uint64_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= n) return;
      Result& r = results[static_cast<std::size_t>(i)];
      r = Result{};
      const Status st = trial(seeds.first + i, r);
      if (statuses != nullptr) statuses[static_cast<std::size_t>(i)] = st;
      if (!ok(st)) {
        const std::uint64_t packed = (i << 8) | static_cast<std::uint64_t>(st);
        std::uint64_t seen = first_failure.load(std::memory_order_relaxed);
        while (packed < seen &&
               !first_failure.compare_exchange_weak(seen, packed, std::memory_order_relaxed)) {
        }
      }
    }
  };
#if LIEDYN_HAS_THREADS
  const std::uint64_t useful = n < threads ? n : threads;  // no idle threads
  const unsigned extra = static_cast<unsigned>(useful) - 1U;
  std::thread pool[kMaxTrialThreads - 1];
  for (unsigned k = 0; k < extra; ++k) pool[k] = std::thread(work);
  work();
  for (unsigned k = 0; k < extra; ++k) pool[k].join();
#else
  work();
#endif
  const std::uint64_t f = first_failure.load(std::memory_order_relaxed);
  if (f == kNone) return Status::kOk;
  return static_cast<Status>(static_cast<std::uint8_t>(f & 0xffU));
}

/// How a percentile is taken (file comment).
enum class PercentileMethod : std::uint8_t {
  kNearestRank,  ///< x_(ceil(p n / 100)), x_(1) for p = 0: always one of the data
  kLinear,       ///< linear between closest ranks, h = (n - 1) p / 100 (Hyndman-Fan type 7)
};

/// The p-th percentile (p in [0, 100]) of the n values of `sorted` (ascending; +-infinity
/// allowed, not NaN). kInvalidArgument for n == 0, a null pointer or p outside [0, 100]
/// (kNotFinite for a NaN p); out untouched unless kOk.
template <typename Real>
Status percentile_of_sorted(const Real* sorted, std::size_t n, const Real& p,
                            PercentileMethod method, Real& out) noexcept {
  using std::ceil;
  using std::floor;
  if (std::isnan(p)) return Status::kNotFinite;
  if (sorted == nullptr || n == 0 || !(p >= Real(0)) || !(p <= Real(100))) {
    return Status::kInvalidArgument;
  }
  if (method == PercentileMethod::kNearestRank) {
    const Real rank = ceil(p / Real(100) * static_cast<Real>(n));
    std::size_t r = rank < Real(1) ? 1 : static_cast<std::size_t>(rank);
    if (r > n) r = n;
    out = sorted[r - 1];
    return Status::kOk;
  }
  const Real h = static_cast<Real>(n - 1) * p / Real(100);
  std::size_t lo = static_cast<std::size_t>(floor(h));
  if (lo > n - 1) lo = n - 1;
  const Real frac = h - static_cast<Real>(lo);
  if (lo + 1 >= n || !(frac > Real(0)) || !(sorted[lo + 1] > sorted[lo])) {
    out = sorted[lo];  // also avoids inf - inf
  } else {
    out = sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
  }
  return Status::kOk;
}

/// Percentiles ps[0..np) of metric(results[i]) over i in [0, n) (e.g. the worst position error
/// of each flight), written to out[0..np). scratch: n values of caller storage (the sorted
/// metric is left there). kInvalidArgument for null pointers, n == 0, np == 0 or a p outside
/// [0, 100]; kNotFinite for a NaN metric (an infinite one ranks at an end) or a NaN p. out
/// untouched unless kOk.
///   Real metric(const Result& r) noexcept
template <typename Real, typename Result, typename Metric>
Status percentiles(const Result* results, std::size_t n, const Metric& metric, const Real* ps,
                   std::size_t np, PercentileMethod method, Real* scratch, Real* out) noexcept {
  static_assert(std::is_floating_point_v<Real>, "percentiles: Real is float or double");
  static_assert(noexcept(metric(std::declval<const Result&>())),
                "percentiles: the metric must be noexcept: Real metric(const Result&) noexcept");
  if (results == nullptr || ps == nullptr || scratch == nullptr || out == nullptr || n == 0 ||
      np == 0) {
    return Status::kInvalidArgument;
  }
  for (std::size_t j = 0; j < np; ++j) {
    if (std::isnan(ps[j])) return Status::kNotFinite;
    if (!(ps[j] >= Real(0)) || !(ps[j] <= Real(100))) return Status::kInvalidArgument;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Real v = static_cast<Real>(metric(results[i]));
    if (std::isnan(v)) return Status::kNotFinite;
    scratch[i] = v;
  }
  std::sort(scratch, scratch + n);  // in place, no allocation
  for (std::size_t j = 0; j < np; ++j) {
    const Status st = percentile_of_sorted(scratch, n, ps[j], method, out[j]);
    if (!ok(st)) return st;
  }
  return Status::kOk;
}

}  // namespace liedyn
