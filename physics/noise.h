// Shot noise as FastFiz applies it (spec §11): none, or independent Gaussian errors on the five
// cue parameters, and its string form (spec §12).
#pragma once

#include <string>
#include <string_view>

#include "physics/rng.h"
#include "physics/shot_params.h"
#include "physics/table_codec.h"

namespace ghostball::physics {

// Standard deviations in the shot parameters' own units.
struct NoiseSigmas {
  double a = 0.0;      // mm
  double b = 0.0;      // mm
  double theta = 0.0;  // degrees
  double phi = 0.0;    // degrees
  double v = 0.0;      // m/s

  constexpr bool operator==(const NoiseSigmas&) const = default;
};

// E_FastFiz: GaussianNoise(1), the tournament default (init-db.sql).
inline constexpr NoiseSigmas kFastFizSigmas{0.5, 0.5, 0.1, 0.125, 0.075};

struct Noise {
  // FastFiz's Noise type ids, the first token of the string form.
  enum class Kind : int { kNone = 1, kGaussian = 2 };

  Kind kind = Kind::kNone;
  NoiseSigmas sigma{};  // meaningful for kGaussian only (zero for kNone)

  static constexpr Noise none() { return Noise{}; }
  static constexpr Noise gaussian(const NoiseSigmas& s) { return Noise{Kind::kGaussian, s}; }
  // GaussianNoise(factor): each default sigma times `factor`, multiplied in double as FastFiz
  // does (so factor 3 gives θ σ = 0.30000000000000004; the server's SQL writes 0.3).
  static constexpr Noise fastfiz(double factor = 1.0) {
    return gaussian({kFastFizSigmas.a * factor, kFastFizSigmas.b * factor,
                     kFastFizSigmas.theta * factor, kFastFizSigmas.phi * factor,
                     kFastFizSigmas.v * factor});
  }

  // applyNoise: adds gsl_ran_gaussian(σ) to a, b, θ, φ, v in that order (five draws); kNone
  // draws nothing. Nothing is clipped, so the result can violate the preconditions.
  void apply(ShotParams& shot, Rng& rng) const;
  ShotParams applied(ShotParams shot, Rng& rng) const {
    apply(shot, rng);
    return shot;
  }

  // True when applying it leaves every shot as it is (kNone, or Gaussian with every σ zero).
  constexpr bool isZero() const { return kind == Kind::kNone || sigma == NoiseSigmas{}; }

  constexpr bool operator==(const Noise&) const = default;
};

// Noise::toString: "1", or "2 a b theta phi v" with 20 significant digits (no trailing space).
std::string formatNoise(const Noise& noise);
// The server's noise_strings view: "1 " or "2 0.5 0.5 0.1 0.125 0.075" (15 significant digits).
std::string formatNoiseServer(const Noise& noise);

// Noise::Factory: the type, then five sigmas for type 2. Errors: other types (FastFiz's Factory
// returns NULL) are kUnknownNoiseType; a negative sigma is kOutOfRange (a standard deviation
// cannot be negative; gsl_ran_gaussian would silently mirror the draws); plus the common
// number, truncation and trailing-garbage errors of table_codec.h.
bool readNoise(TokenReader& in, Noise& out);
Parsed<Noise> parseNoise(std::string_view text);

}  // namespace ghostball::physics
