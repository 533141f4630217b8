#include "server-sim/match_secret.h"

#include <sodium.h>

#include <stdexcept>

namespace ghostball::server {
namespace {

void init() {
  static const bool ok = sodium_init() >= 0;
  if (!ok) throw std::runtime_error("libsodium failed to initialise");
}

// Distinct and none a prefix of another, so (tag, fixed-width fields) is an unambiguous input.
constexpr std::string_view kPinnedTag = "ghostball-pinned-seed-v1";
constexpr std::string_view kCommitTag = "ghostball-noise-commit-v1";

std::string_view drawTag(Draw d) {
  switch (d) {
    case Draw::kRack:
      return "ghostball-draw-rack-v1";
    case Draw::kNoise:
      return "ghostball-draw-noise-v1";
    case Draw::kRules:
      return "ghostball-draw-rules-v1";
  }
  return "ghostball-draw-?";
}

void update(crypto_generichash_state& h, std::string_view bytes) {
  crypto_generichash_update(&h, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

void updateLe64(crypto_generichash_state& h, std::uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
  crypto_generichash_update(&h, b, sizeof b);
}

}  // namespace

MatchSecret randomSecret() {
  init();
  MatchSecret s;
  randombytes_buf(s.data(), s.size());
  return s;
}

MatchSecret pinnedSecret(std::uint64_t seed) {
  init();
  crypto_generichash_state h;
  crypto_generichash_init(&h, nullptr, 0, 32);
  update(h, kPinnedTag);
  updateLe64(h, seed);
  MatchSecret s;
  crypto_generichash_final(&h, s.data(), s.size());
  return s;
}

std::string commitmentHex(const MatchSecret& secret) {
  init();
  crypto_generichash_state h;
  crypto_generichash_init(&h, nullptr, 0, 32);
  update(h, kCommitTag);
  crypto_generichash_update(&h, secret.data(), secret.size());
  MatchSecret digest;
  crypto_generichash_final(&h, digest.data(), digest.size());
  return secretHex(digest);
}

std::string secretHex(const MatchSecret& s) {
  char hex[2 * 32 + 1];
  sodium_bin2hex(hex, sizeof hex, s.data(), s.size());
  return std::string(hex, 2 * 32);
}

std::optional<MatchSecret> secretFromHex(std::string_view hex) {
  if (hex.size() != 64) return std::nullopt;
  for (const char c : hex)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return std::nullopt;
  MatchSecret s;
  std::size_t len = 0;
  if (sodium_hex2bin(s.data(), s.size(), hex.data(), hex.size(), nullptr, &len, nullptr) != 0 ||
      len != s.size())
    return std::nullopt;
  return s;
}

std::uint64_t drawSeed(const MatchSecret& secret, Draw draw, int game_no, int seq, int attempt) {
  init();
  crypto_generichash_state h;
  crypto_generichash_init(&h, secret.data(), secret.size(), 16);
  update(h, drawTag(draw));
  updateLe64(h, static_cast<std::uint64_t>(game_no));
  updateLe64(h, static_cast<std::uint64_t>(seq));
  updateLe64(h, static_cast<std::uint64_t>(attempt));
  unsigned char out[16];
  crypto_generichash_final(&h, out, sizeof out);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t(out[i]) << (8 * i);
  return v;
}

}  // namespace ghostball::server
