// A measured proportion (successes out of trials) with its 95% confidence interval, shared by
// the break search and the evaluation tools.
#pragma once

#include <algorithm>
#include <cmath>

namespace ghostball::agent {

struct Proportion {
  int hits = 0;
  int trials = 0;

  double rate() const { return trials > 0 ? static_cast<double>(hits) / trials : 0.0; }
  // The Wilson score interval at 95% (z = 1.96): unlike the normal approximation it stays inside
  // [0, 1] and is usable at rates of 0 or 1, which breaks and off-break wins reach.
  double low() const { return bound(-1.0); }
  double high() const { return bound(1.0); }

 private:
  double bound(double sign) const {
    if (trials <= 0) return sign < 0 ? 0.0 : 1.0;
    constexpr double z = 1.959963984540054;
    const double n = trials;
    const double p = rate();
    const double centre = p + z * z / (2 * n);
    const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
    return std::clamp((centre + sign * half) / (1 + z * z / n), 0.0, 1.0);
  }
};

}  // namespace ghostball::agent
