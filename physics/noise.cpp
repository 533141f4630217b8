#include "physics/noise.h"

namespace ghostball::physics {

void Noise::apply(ShotParams& shot, Rng& rng) const {
  if (kind != Kind::kGaussian) return;
  // Separate statements: the draws must happen in this order.
  shot.a += rng.gaussian(sigma.a);
  shot.b += rng.gaussian(sigma.b);
  shot.theta += rng.gaussian(sigma.theta);
  shot.phi += rng.gaussian(sigma.phi);
  shot.v += rng.gaussian(sigma.v);
}

namespace {

std::string formatWith(const Noise& noise, int precision, const char* none) {
  if (noise.kind != Noise::Kind::kGaussian) return none;
  std::string s = "2";
  for (double v : {noise.sigma.a, noise.sigma.b, noise.sigma.theta, noise.sigma.phi,
                   noise.sigma.v}) {
    s += ' ';
    appendNumber(s, v, precision);
  }
  return s;
}

}  // namespace

std::string formatNoise(const Noise& noise) { return formatWith(noise, kStickyPrecision, "1"); }

std::string formatNoiseServer(const Noise& noise) {
  return formatWith(noise, kServerPrecision, "1 ");
}

bool readNoise(TokenReader& in, Noise& out) {
  out = Noise{};
  int type = 0;
  if (!in.readInt(type, "noise type")) return false;
  if (type == static_cast<int>(Noise::Kind::kNone)) return true;
  if (type != static_cast<int>(Noise::Kind::kGaussian)) {
    return in.fail(CodecError::kUnknownNoiseType, in.lastTokenStart(),
                   "noise type " + std::to_string(type) +
                       " is not 1 (none) or 2 (Gaussian): Noise::Factory returns NULL");
  }
  NoiseSigmas s;
  static constexpr const char* kNames[] = {"sigma a", "sigma b", "sigma theta", "sigma phi",
                                           "sigma v"};
  double* fields[] = {&s.a, &s.b, &s.theta, &s.phi, &s.v};
  for (int k = 0; k < 5; ++k) {
    if (!in.readDouble(*fields[k], kNames[k])) return false;
    if (*fields[k] < 0) {
      return in.fail(CodecError::kOutOfRange, in.lastTokenStart(),
                     std::string(kNames[k]) + ": " + formatNumber(*fields[k], kStickyPrecision) +
                         " is negative");
    }
  }
  out = Noise::gaussian(s);
  return true;
}

Parsed<Noise> parseNoise(std::string_view text) {
  TokenReader in(text);
  Noise n;
  if (!readNoise(in, n) || !in.finish()) return in.error();
  return n;
}

}  // namespace ghostball::physics
