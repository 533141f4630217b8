// The 8-ball rack (spec §9): ball order, ideal positions, dither, reproducibility.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "physics/preconditions.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "spec_reference.h"

using namespace ghostball::physics;
using spec::R;

namespace {

struct Slot {
  int id;
  int row;
  int col;  // x offset in units of dx
};

// §9's table, in FastFiz vector order 1..15.
constexpr Slot kSlots[] = {{1, 0, 0},   {2, 1, -1},  {3, 1, 1},  {4, 2, -2}, {5, 2, 0},
                           {6, 2, 2},   {7, 3, -3},  {8, 3, -1}, {9, 3, 1},  {10, 3, 3},
                           {11, 4, -4}, {12, 4, -2}, {13, 4, 0}, {14, 4, 2}, {15, 4, 4}};

Vec2 idealPosition(int index) {
  if (index == 0) return {spec::W / 2.0, 3.0 * spec::L / 4.0};  // cue on the head string
  const Slot& s = kSlots[index - 1];
  const double dx = R * (1.0 + 5e-5);
  const double dy = std::sqrt(3.0) * R * (1.0 + 5e-5);
  return {spec::W / 2.0 + s.col * dx, spec::L / 4.0 - s.row * dy};
}

// GSL's mt19937 (same seeding as std::mt19937 for a non-zero seed) with gsl_rng_uniform_pos and
// gsl_ran_gaussian's polar Box–Muller, written out from the GSL algorithm.
class GslGaussian {
 public:
  explicit GslGaussian(std::uint32_t seed) : mt_(seed) {}
  double uniformPos() {
    double x;
    do {
      x = static_cast<double>(mt_()) / 4294967296.0;
    } while (x == 0.0);
    return x;
  }
  double gaussian(double sigma) {
    double x, y, r2;
    do {
      x = -1.0 + 2.0 * uniformPos();
      y = -1.0 + 2.0 * uniformPos();
      r2 = x * x + y * y;
    } while (r2 > 1.0 || r2 == 0.0);
    return sigma * y * std::sqrt(-2.0 * std::log(r2) / r2);
  }

 private:
  std::mt19937 mt_;
};

}  // namespace

TEST_CASE("the ideal rack has FastFiz's order and geometry", "[rack]") {
  const TableState ideal = idealEightBallRack();
  REQUIRE(ideal.count == 16);
  for (int i = 0; i < 16; ++i) {
    INFO("index " << i);
    CHECK(ideal.balls[i].id == i);
    CHECK(ideal.balls[i].state == BallState::kStationary);
    const Vec2 want = idealPosition(i);
    CHECK(ideal.balls[i].pos.x == Approx(want.x).epsilon(0).margin(1e-15));
    CHECK(ideal.balls[i].pos.y == Approx(want.y).epsilon(0).margin(1e-15));
  }
  // The 8 is in row 4 (index 3), second from the left, not the rack centre; both back corners
  // are stripes.
  CHECK(ideal.balls[8].pos.x < spec::W / 2.0);
  CHECK(ideal.balls[11].pos.x < ideal.balls[12].pos.x);
  CHECK(ideal.balls[15].pos.x > ideal.balls[14].pos.x);
  // Touching neighbours are 2R(1 + 5e-5) apart: 2.86 µm gaps.
  const double gap = norm(ideal.balls[1].pos - ideal.balls[2].pos) - 2.0 * R;
  CHECK(gap == Approx(2.0 * R * 5e-5).epsilon(1e-9));
  CHECK(gap == Approx(2.86e-6).epsilon(0).margin(0.01e-6));
}

TEST_CASE("rack positions are within the dither bound of the ideal rack, with no overlaps",
          "[rack]") {
  // σ = R·5e-5/3; 6σ per coordinate is never exceeded in practice (p ≈ 2e-9 per draw).
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    Rng rng(seed);
    const TableState rack = rackEightBall(rng);
    REQUIRE(rack.count == 16);
    for (int i = 0; i < 16; ++i) {
      CHECK(rack.balls[i].id == i);
      CHECK(rack.balls[i].state == BallState::kStationary);
      const Vec2 want = idealPosition(i);
      CHECK(std::fabs(rack.balls[i].pos.x - want.x) < 6.0 * spec::kDitherSigma);
      CHECK(std::fabs(rack.balls[i].pos.y - want.y) < 6.0 * spec::kDitherSigma);
    }
    for (int i = 0; i < 16; ++i) {
      for (int j = i + 1; j < 16; ++j) {
        // isValidBallPlacement: 4R² − d² ≤ 1e-11.
        CHECK(4.0 * R * R - normSquared(rack.balls[i].pos - rack.balls[j].pos) <= 1e-11);
      }
    }
    CHECK(checkBallPlacement(rack) == 0u);
  }
}

TEST_CASE("the dither is Gaussian with sigma = R*5e-5/3 on every ball, cue included", "[rack]") {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  bool cue_moved = false;
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    Rng rng(seed);
    const TableState rack = rackEightBall(rng);
    for (int i = 0; i < 16; ++i) {
      const Vec2 d = rack.balls[i].pos - idealPosition(i);
      for (double e : {d.x, d.y}) {
        sum += e;
        sum2 += e * e;
        ++n;
      }
      if (i == 0 && (d.x != 0.0 || d.y != 0.0)) cue_moved = true;
    }
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  // n = 1280: the standard error of sd is ~2%, of the mean ~0.03σ.
  CHECK(sd == Approx(spec::kDitherSigma).epsilon(0.1));
  CHECK(std::fabs(mean) < 0.15 * spec::kDitherSigma);
  CHECK(cue_moved);
}

TEST_CASE("same seed gives an identical rack, different seeds a different one", "[rack]") {
  Rng a(42), b(42), c(43);
  const TableState ra = rackEightBall(a);
  const TableState rb = rackEightBall(b);
  const TableState rc = rackEightBall(c);
  CHECK(spec::sameTable(ra, rb));
  int differing = 0;
  for (int i = 0; i < 16; ++i) {
    if (ra.balls[i].pos.x != rc.balls[i].pos.x && ra.balls[i].pos.y != rc.balls[i].pos.y) {
      ++differing;
    }
  }
  CHECK(differing == 16);
  // Reseeding an existing generator reproduces the sequence too.
  c.seed(42);
  CHECK(spec::sameTable(rackEightBall(c), ra));
}

TEST_CASE("the dither draws are GSL mt19937 + gsl_ran_gaussian, x then y, in vector order",
          "[rack]") {
  // For seeds whose first draw is already a valid placement, the rack must equal the ideal rack
  // plus these draws exactly.
  int compared = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    GslGaussian ref(seed);
    TableState expected;
    for (int i = 0; i < 16; ++i) {
      const Vec2 p = idealPosition(i);
      const double dx = ref.gaussian(spec::kDitherSigma);
      const double dy = ref.gaussian(spec::kDitherSigma);
      expected.setBall(i, BallState::kStationary, {p.x + dx, p.y + dy});
    }
    bool valid = true;  // isValidBallPlacement's overlap rule, 4R² − d² ≤ 1e-11
    for (int i = 0; i < 16; ++i) {
      for (int j = i + 1; j < 16; ++j) {
        if (4.0 * R * R - normSquared(expected.balls[i].pos - expected.balls[j].pos) > 1e-11) {
          valid = false;
        }
      }
    }
    if (!valid) continue;  // FastFiz would redraw
    ++compared;
    Rng rng(seed);
    const TableState rack = rackEightBall(rng);
    for (int i = 0; i < 16; ++i) {
      CHECK(rack.balls[i].pos.x == Approx(expected.balls[i].pos.x).epsilon(0).margin(1e-15));
      CHECK(rack.balls[i].pos.y == Approx(expected.balls[i].pos.y).epsilon(0).margin(1e-15));
    }
  }
  CHECK(compared >= 10);
}
