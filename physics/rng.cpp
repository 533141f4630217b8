#include "physics/rng.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <new>

namespace ghostball::physics {

Rng::Rng(std::uint64_t seed) : rng_(gsl_rng_alloc(gsl_rng_mt19937)) {
  if (!rng_) throw std::bad_alloc();
  gsl_rng_set(rng_, static_cast<unsigned long>(seed));
}

Rng::~Rng() {
  gsl_rng_free(rng_);
}

Rng::Rng(const Rng& other) : rng_(gsl_rng_clone(other.rng_)) {
  if (!rng_) throw std::bad_alloc();
}

Rng& Rng::operator=(const Rng& other) {
  if (this != &other) gsl_rng_memcpy(rng_, other.rng_);
  return *this;
}

void Rng::seed(std::uint64_t seed) {
  gsl_rng_set(rng_, static_cast<unsigned long>(seed));
}

double Rng::gaussian(double sigma) {
  return gsl_ran_gaussian(rng_, sigma);
}

double Rng::uniform() {
  return gsl_rng_uniform(rng_);
}

}  // namespace ghostball::physics
