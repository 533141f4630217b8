// A match's secret (issue 15): where its racks and noise come from, kept so that nothing an agent
// or the public can see predicts a future draw, yet anyone can check the match afterwards.
//
//  * 32 bytes from libsodium's CSPRNG when the match is created, unless the operator pins a seed
//    for a test (pinnedSecret(N): a plain BLAKE2b of a domain tag and N — not secret at all, and
//    the records say so);
//  * every draw (a game's rack, an attempt's noise, the rules' generator) is seeded by BLAKE2b
//    *keyed* with the secret over (domain, game number, state seq, attempt): a PRF, so past
//    draws — the records show intended and executed parameters — tell nothing of the next one.
//    The state's seq, not its global id, is hashed: it survives a restart and is the same when the
//    engine is run in process (tests/engine_identity_test.cpp);
//  * commit–reveal: the commitment BLAKE2b-256("ghostball-noise-commit-v1" || secret) is published
//    at creation, the secret once the match has finished; verify_match.h re-derives every draw.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ghostball::server {

using MatchSecret = std::array<std::uint8_t, 32>;

MatchSecret randomSecret();                       // libsodium's randombytes_buf
MatchSecret pinnedSecret(std::uint64_t seed);     // deterministic; for tests and old records
std::string commitmentHex(const MatchSecret& s);  // BLAKE2b-256 of tag || secret, hex

std::string secretHex(const MatchSecret& s);  // 64 lower-case hex digits
std::optional<MatchSecret> secretFromHex(std::string_view hex);

// What a draw seeds; each has its own tag, so no two draws share a seed.
enum class Draw : std::uint8_t { kRack, kNoise, kRules };

// The 64-bit physics::Rng seed of one draw: the first 8 bytes (little-endian) of
// BLAKE2b-128(key = secret, tag(draw) || le64(game_no) || le64(seq) || le64(attempt)).
std::uint64_t drawSeed(const MatchSecret& secret, Draw draw, int game_no, int seq, int attempt);

}  // namespace ghostball::server
