// A seedable random generator: GSL's mt19937 with its Gaussian, the generator FastFiz uses for
// rack dither and shot noise (spec §9, §11), so the same seed gives FastFiz's own draws.
#pragma once

#include <cstdint>

#include <gsl/gsl_rng.h>

namespace ghostball::physics {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  ~Rng();
  Rng(const Rng& other);
  Rng& operator=(const Rng& other);

  void seed(std::uint64_t seed);  // gsl_rng_set
  double gaussian(double sigma);  // gsl_ran_gaussian (polar Box–Muller)
  double uniform();               // [0, 1)

 private:
  gsl_rng* rng_;
};

}  // namespace ghostball::physics
