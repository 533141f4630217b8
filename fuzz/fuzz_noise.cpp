// parseNoise on arbitrary bytes: never a crash or sanitizer report. A parsed noise prints
// (Noise::toString, 20 digits) to a string that parses back to the same value; the server form
// (15 digits) is a fixpoint after one round; applying it draws finite or infinite values but
// never traps.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/fuzz_common.h"
#include "physics/noise.h"
#include "physics/rng.h"

using namespace ghostball;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = physics::parseNoise(text);
  if (!parsed.ok()) {
    fuzz::check(parsed.error().position <= size, "error position beyond the input");
    return 0;
  }
  const physics::Noise& n = parsed.value();
  const std::string s1 = physics::formatNoise(n);
  const auto again = physics::parseNoise(s1);
  fuzz::check(again.ok() && again.value() == n, "canonical string does not round-trip", s1);
  const std::string server = physics::formatNoiseServer(n);
  const auto from_server = physics::parseNoise(server);
  fuzz::check(from_server.ok(), "server string does not parse", server);
  fuzz::check(physics::formatNoiseServer(from_server.value()) == server,
              "server string is not a fixpoint", server);
  static physics::Rng rng(1);
  physics::ShotParams shot{1.0, -2.0, 10.0, 45.0, 2.0};
  n.apply(shot, rng);
  return 0;
}
