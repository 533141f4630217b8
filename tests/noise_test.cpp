// Shot noise (physics/noise.h): FastFiz's magnitudes, draw order and units, and its strings.
#include <catch2/catch.hpp>

#include <cmath>

#include "physics/noise.h"

using namespace ghostball::physics;

TEST_CASE("FastFiz's default sigmas, scaled by a factor", "[noise]") {
  CHECK(Noise::fastfiz().sigma == NoiseSigmas{0.5, 0.5, 0.1, 0.125, 0.075});
  CHECK(Noise::fastfiz(2).sigma == NoiseSigmas{1.0, 1.0, 0.2, 0.25, 0.15});
  CHECK(Noise::fastfiz(0.5).kind == Noise::Kind::kGaussian);
  CHECK(Noise::none().kind == Noise::Kind::kNone);
  CHECK(formatNoise(Noise::fastfiz()) ==
        "2 0.5 0.5 0.10000000000000000555 0.125 0.074999999999999997224");
  CHECK(formatNoise(Noise::fastfiz(0.5)) ==
        "2 0.25 0.25 0.050000000000000002776 0.0625 0.037499999999999998612");
  CHECK(formatNoise(Noise::none()) == "1");
  CHECK(formatNoiseServer(Noise::none()) == "1 ");
  CHECK(formatNoiseServer(Noise::fastfiz()) == "2 0.5 0.5 0.1 0.125 0.075");
}

TEST_CASE("apply draws a, b, theta, phi, v in that order with gsl_ran_gaussian", "[noise]") {
  const Noise n = Noise::gaussian({0.8, 0.7, 0.03, 0.185, 0.085});
  const ShotParams base{1, -2, 10, 45, 2};
  Rng rng(77), manual(77);
  for (int k = 0; k < 50; ++k) {
    const ShotParams got = n.applied(base, rng);
    ShotParams want = base;
    want.a += manual.gaussian(0.8);
    want.b += manual.gaussian(0.7);
    want.theta += manual.gaussian(0.03);
    want.phi += manual.gaussian(0.185);
    want.v += manual.gaussian(0.085);
    REQUIRE(got == want);
  }
  // FastFiz's first noisy shot for seed 1003 (codec.json, gaussian_default_1.0).
  Rng seeded(1003);
  const ShotParams first = Noise::fastfiz().applied(base, seeded);
  CHECK(first == ShotParams{1.8884727865931716, -2.152465281655555, 9.952985629710875,
                            45.03601006340684, 2.0481536689656963});
}

TEST_CASE("no noise draws nothing and changes nothing", "[noise]") {
  Rng a(5), b(5);
  ShotParams s{1, 2, 3, 4, 5};
  Noise::none().apply(s, a);
  CHECK(s == ShotParams{1, 2, 3, 4, 5});
  CHECK(a.uniform() == b.uniform());
}

TEST_CASE("noise statistics: zero mean, sigma per parameter in its own unit", "[noise]") {
  const Noise n = Noise::fastfiz(3);
  const double sig[5] = {n.sigma.a, n.sigma.b, n.sigma.theta, n.sigma.phi, n.sigma.v};
  Rng rng(2024);
  const int samples = 40000;
  double sum[5] = {}, sum2[5] = {};
  const ShotParams base{0, 0, 20, 90, 3};
  for (int k = 0; k < samples; ++k) {
    const ShotParams s = n.applied(base, rng);
    const double d[5] = {s.a, s.b, s.theta - 20, s.phi - 90, s.v - 3};
    for (int i = 0; i < 5; ++i) sum[i] += d[i], sum2[i] += d[i] * d[i];
  }
  for (int i = 0; i < 5; ++i) {
    const double mean = sum[i] / samples;
    const double sd = std::sqrt(sum2[i] / samples - mean * mean);
    INFO(i);
    CHECK(std::abs(mean) < 5 * sig[i] / std::sqrt(samples));
    CHECK(std::abs(sd / sig[i] - 1) < 0.02);
  }
}

TEST_CASE("noise strings parse, with typed errors", "[noise][errors]") {
  REQUIRE(parseNoise("1").ok());
  REQUIRE(parseNoise("1 ").ok());
  const auto g = parseNoise("2 0.5 0.5 0.1 0.125 0.075");
  REQUIRE(g.ok());
  CHECK(g.value() == Noise::gaussian({0.5, 0.5, 0.1, 0.125, 0.075}));
  CHECK(parseNoise(formatNoise(Noise::fastfiz(3))).value() == Noise::fastfiz(3));
  CHECK(parseNoise("2 0 0 0 0 0").ok());
  CHECK(parseNoise("0").error().code == CodecError::kUnknownNoiseType);
  CHECK(parseNoise("3 1 1 1 1 1").error().code == CodecError::kUnknownNoiseType);
  CHECK(parseNoise("-1").error().code == CodecError::kUnknownNoiseType);
  CHECK(parseNoise("").error().code == CodecError::kTruncated);
  CHECK(parseNoise("2 0.5 0.5").error().code == CodecError::kTruncated);
  CHECK(parseNoise("2 0.5 0.5 0.1 0.125 nan").error().code == CodecError::kNotANumber);
  CHECK(parseNoise("2 0.5 0.5 0.1 0.125 1e999").error().code == CodecError::kOutOfRange);
  CHECK(parseNoise("2 0.5 -0.5 0.1 0.125 0.075").error().code == CodecError::kOutOfRange);
  CHECK(parseNoise("2 0.5 -0.5 0.1 0.125 0.075").error().position == 6);
  CHECK(parseNoise("1 0.5").error().code == CodecError::kTrailingGarbage);
  CHECK(parseNoise("one").error().code == CodecError::kNotAnInteger);
}
