// The one seed-mixing function: SplitMix64's finaliser, so that neighbouring inputs (game 3 and
// game 4, attempt 0 and attempt 1) give unrelated generator streams. Every derived seed in the
// project (the server's racks and noise, eval's games and players, the planner's tasks, the
// break search's samples) is built from it, so one seed reproduces a whole match anywhere.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>

namespace ghostball::physics {

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// splitmix64(… splitmix64(splitmix64(base) ^ parts[0]) ^ parts[1] …): a seed for the tuple
// (base, parts...), each part mixed in turn.
constexpr std::uint64_t mixSeed(std::uint64_t base, std::span<const std::uint64_t> parts) {
  std::uint64_t h = splitmix64(base);
  for (const std::uint64_t p : parts) h = splitmix64(h ^ p);
  return h;
}
constexpr std::uint64_t mixSeed(std::uint64_t base, std::initializer_list<std::uint64_t> parts) {
  return mixSeed(base, std::span<const std::uint64_t>(parts.begin(), parts.size()));
}

}  // namespace ghostball::physics
