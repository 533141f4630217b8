// The planner's hot path allocates nothing: Simulator::simulate without an event log.
//
// This file replaces the global operator new/delete (every usual overload) with counting
// versions. They apply to the whole test executable, which is harmless: they forward to
// malloc/free. On glibc (and without AddressSanitizer, which owns malloc itself) malloc, calloc
// and realloc are interposed too, so C allocations — GSL's workspaces, for example — count.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "agent/position/pixel_rating.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "physics/simulator.h"

namespace {

std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};

void* countedNew(std::size_t size) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  if (void* p = std::malloc(size)) return p;
  throw std::bad_alloc();
}

void* countedAlignedNew(std::size_t size, std::align_val_t align) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  std::size_t a = static_cast<std::size_t>(align);
  if (a < sizeof(void*)) a = sizeof(void*);
  std::size_t rounded = (size + a - 1) / a * a;
  if (rounded == 0) rounded = a;
  if (void* p = std::aligned_alloc(a, rounded)) return p;
  throw std::bad_alloc();
}

}  // namespace

// ---- Replaceable global allocation functions ([new.delete]) ----
void* operator new(std::size_t size) {
  return countedNew(size);
}
void* operator new[](std::size_t size) {
  return countedNew(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return countedNew(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return countedNew(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t align) {
  return countedAlignedNew(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return countedAlignedNew(size, align);
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return countedAlignedNew(size, align);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return countedAlignedNew(size, align);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define GHOSTBALL_COUNT_MALLOC 1
// glibc supports replacing malloc in the executable; forward to its own implementation.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  __libc_free(p);
}
}
#endif

using namespace ghostball::physics;

namespace {

struct Job {
  TableState table;
  ShotParams shot;
};

std::vector<Job> makeJobs() {
  std::vector<Job> jobs;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Rng rng(seed);
    const TableState rack = rackEightBall(rng);
    // Breaks at several speeds and spins (theta = 5 clears the north cushion).
    jobs.push_back({rack, ShotParams{0.0, 0.0, 5.0, 270.0, 10.0}});
    jobs.push_back(
        {rack, ShotParams{3.0, -6.0, 8.0, 268.5 + 0.4 * static_cast<double>(seed), 7.0}});
  }
  // Typical shots on an open table: a cut, a draw shot, a follow shot, side spin off a cushion.
  TableState open;
  open.setBall(kCueBall, BallState::kStationary, {0.40, 1.50});
  open.setBall(1, BallState::kStationary, {0.60, 1.00});
  open.setBall(3, BallState::kStationary, {0.90, 0.40});
  open.setBall(8, BallState::kStationary, {0.20, 0.60});
  open.setBall(12, BallState::kStationary, {0.75, 1.90});
  jobs.push_back({open, ShotParams{0.0, 0.0, 10.0, 290.0, 2.0}});
  jobs.push_back({open, ShotParams{0.0, -15.0, 12.0, 292.0, 3.5}});
  jobs.push_back({open, ShotParams{0.0, 12.0, 12.0, 288.0, 1.5}});
  jobs.push_back({open, ShotParams{14.0, 0.0, 20.0, 20.0, 4.0}});
  jobs.push_back({open, ShotParams{-10.0, 5.0, 30.0, 170.0, 6.0}});
  return jobs;
}

}  // namespace

TEST_CASE("Simulator::simulate without a log allocates nothing after one warm-up call",
          "[allocation]") {
  const std::vector<Job> jobs = makeJobs();
  Simulator sim;
  {
    TableState warm = jobs.front().table;
    REQUIRE(sim.simulate(warm, jobs.front().shot).ok());
  }
  int failures = 0;
  int events = 0;
  const long new_before = g_new_calls.load();
  const long malloc_before = g_malloc_calls.load();
  for (int round = 0; round < 5; ++round) {
    for (const Job& job : jobs) {
      TableState copy = job.table;
      const ShotOutcome out = sim.simulate(copy, job.shot);
      failures += out.ok() ? 0 : 1;
      events += out.summary.num_events;
    }
  }
  const long new_calls = g_new_calls.load() - new_before;
  const long malloc_calls = g_malloc_calls.load() - malloc_before;
  CHECK(failures == 0);
  CHECK(events > 1000);  // the shots really ran
  CHECK(new_calls == 0);
#ifdef GHOSTBALL_COUNT_MALLOC
  CHECK(malloc_calls == 0);
#else
  (void)malloc_calls;
#endif
}

TEST_CASE("the allocation counter sees the event log's allocations", "[allocation]") {
  const std::vector<Job> jobs = makeJobs();
  Simulator sim;
  TableState copy = jobs.front().table;
  EventLog log;
  const long new_before = g_new_calls.load();
  const long malloc_before = g_malloc_calls.load();
  const ShotOutcome out = sim.simulate(copy, jobs.front().shot, &log);
  const long new_calls = g_new_calls.load() - new_before;
  const long malloc_calls = g_malloc_calls.load() - malloc_before;
  REQUIRE(out.ok());
  CHECK(log.size() > 10);
  CHECK(new_calls > 0);
#ifdef GHOSTBALL_COUNT_MALLOC
  CHECK(malloc_calls >= new_calls);  // operator new forwards to the interposed malloc
#else
  (void)malloc_calls;
#endif
}

// The planner rates every Monte-Carlo sample's resting position with a PixelRater reset on the
// post-shot table (agent/planner/rating.cpp): that path must not allocate once warm either.
TEST_CASE("PixelRater::reset and rate allocate nothing after one warm-up call", "[allocation]") {
  const std::vector<Job> jobs = makeJobs();
  Simulator sim;
  std::vector<TableState> after;
  for (const Job& job : jobs) {
    TableState copy = job.table;
    REQUIRE(sim.simulate(copy, job.shot).ok());
    after.push_back(copy);
  }
  ghostball::agent::position::PixelOptions options;
  ghostball::agent::position::PixelRater rater;
  rater.reset(after.front(), options);  // warm-up: the way list reaches its capacity
  for (const TableState& t : after) rater.reset(t, options);
  int with_shot = 0;
  const long new_before = g_new_calls.load();
  for (int round = 0; round < 3; ++round) {
    for (const TableState& t : after) {
      rater.reset(t, options);
      for (double x = 0.1; x < 1.0; x += 0.2)
        for (double y = 0.2; y < 2.0; y += 0.3)
          with_shot += rater.rate({x, y}).margin_deg > 0.0f ? 1 : 0;
    }
  }
  const long new_calls = g_new_calls.load() - new_before;
  CHECK(with_shot > 100);  // the ratings really ran
  CHECK(new_calls == 0);
}
