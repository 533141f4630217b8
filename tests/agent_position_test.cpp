// JPool planner part 1 (issue 5 item 5): the pixelwise position rating of thesis §2.3.1.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "agent/position/pixel_rating.h"
#include "agent/shots/step_tree.h"
#include "cli/analyze.h"
#include "physics/constants.h"
#include "rules/game_codec.h"

using namespace ghostball;
using namespace ghostball::agent;
using physics::BallState;
using physics::kBallRadius;
using physics::Pocket;
using physics::Vec2;

namespace {

constexpr double R = kBallRadius;

Vec2 polar(double deg, double len) {
  const double a = physics::degreesToRadians(deg);
  return {len * std::cos(a), len * std::sin(a)};
}

}  // namespace

TEST_CASE("pixel rating: straight in behind the ball beats a steep cut", "[agent][position]") {
  // Ball 1 on the south-west corner pocket's diagonal; the pocket lies at 225° from it.
  const Vec2 ball{0.40, 0.40};
  physics::TableState t;
  t.setBall(0, BallState::kStationary, {0.9, 1.8});
  t.setBall(1, BallState::kStationary, ball);
  position::PixelOptions options;
  options.pocketable = 0x2u;
  position::PixelRater rater;
  rater.reset(t, options);
  // Straight behind (at 45°) and at a 70° cut, both 0.3 m from the ghost ball.
  const Vec2 ghost = ball - polar(225.0, 2.0 * R);
  const position::PixelCell straight = rater.rate(ghost + polar(45.0, 0.3));
  const position::PixelCell steep = rater.rate(ghost - polar(225.0 - 70.0, 0.3));
  CHECK(straight.ball == 1);
  CHECK(straight.pocket == Pocket::kSW);
  CHECK(straight.margin_deg > 0.0f);
  CHECK(straight.margin_deg > steep.margin_deg);

  // On the grid as well.
  const position::PixelGrid grid = position::pixelRating(t, options);
  int si = 0, sj = 0, ci = 0, cj = 0;
  REQUIRE(grid.cellOf(ghost + polar(45.0, 0.3), si, sj));
  REQUIRE(grid.cellOf(ghost - polar(225.0 - 70.0, 0.3), ci, cj));
  CHECK(grid.at(si, sj).margin_deg > grid.at(ci, cj).margin_deg);
}

TEST_CASE("pixel rating: cells overlapping a ball are not rated", "[agent][position]") {
  const physics::TableState t = agent::shots::randomTable(7, 15);
  position::PixelOptions options;
  options.pocketable = 0xFEu;
  const position::PixelGrid grid = position::pixelRating(t, options);
  REQUIRE(grid.nx == static_cast<int>((physics::kTableWidth - 2.0 * R) / 0.01));
  REQUIRE(grid.ny == static_cast<int>((physics::kTableLength - 2.0 * R) / 0.01));
  int unrated = 0;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Vec2 c = grid.centre(i, j);
      bool overlaps = false;
      for (const physics::Ball& b : t) {
        if (b.id != physics::kCueBall && physics::isInPlay(b.state) && norm(b.pos - c) < 2.0 * R) {
          overlaps = true;
        }
      }
      const float m = grid.at(i, j).margin_deg;
      if (overlaps) {
        ++unrated;
        CHECK(m == position::kUnrated);
      } else {
        CHECK(m >= 0.0f);
      }
    }
  }
  CHECK(unrated > 0);
  CHECK(grid.maxMargin() > 0.0f);
}

TEST_CASE("pixel rating: a cell's rating is the step trees' easiest direct shot",
          "[agent][position]") {
  shots::ShotGenerator gen;
  shots::ShotOptions so;
  so.direct = true;
  so.depth = 1;
  so.pocketable = so.first_hit = 0xFEu;
  position::PixelOptions po;
  po.pocketable = 0xFEu;
  position::PixelRater rater;
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    physics::TableState t = shots::randomTable(seed, 15);
    rater.reset(t, po);
    const physics::TableState placed = shots::randomTable(seed + 100, 0);  // a cue position
    const Vec2 cue = placed.find(physics::kCueBall)->pos;
    bool free = true;
    for (const physics::Ball& b : t) {
      if (b.id != physics::kCueBall && norm(b.pos - cue) < 2.0 * R) free = false;
    }
    if (!free) continue;
    t.setBall(physics::kCueBall, BallState::kStationary, cue);
    const auto& shots = gen.generate(t, so);
    const position::PixelCell cell = rater.rate(cue);
    const double expected = shots.empty() ? 0.0 : shots.front().margin_deg;
    CHECK(cell.margin_deg == Approx(expected).margin(1e-4));
    ++compared;
  }
  CHECK(compared >= 15);
}

TEST_CASE("analyze: the SVG has its root and one circle per ball in play", "[agent][position]") {
  rules::GameState state;
  state.turn_type = rules::TurnType::kNormal;
  state.open_table = false;
  state.solids = true;
  state.table = shots::randomTable(11, 15);
  state.table.setBall(5, BallState::kPocketedNE, state.table.find(5)->pos);
  const std::string text = rules::formatGameState(state);
  const rules::GameState loaded = cli::loadGameState(text);
  REQUIRE(loaded.table == state.table);
  CHECK(cli::playerMask(loaded) == 0xDEu);  // balls 1..7 but the pocketed 5

  shots::ShotGenerator gen;
  shots::ShotOptions so;
  so.pocketable = so.first_hit = cli::playerMask(loaded);
  REQUIRE_FALSE(gen.generate(loaded.table, so).empty());
  position::PixelOptions po;
  po.cell = 0.02;
  po.pocketable = so.pocketable;
  const std::string svg = cli::analyzeSvg(loaded, gen, 3, position::pixelRating(loaded.table, po));
  CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
  CHECK(svg.rfind("</svg>") != std::string::npos);
  auto count = [&svg](const std::string& s) {
    int n = 0;
    for (auto p = svg.find(s); p != std::string::npos; p = svg.find(s, p + 1)) ++n;
    return n;
  };
  CHECK(count("<g class=\"ball\"") == 15);  // 16 balls, one pocketed
  CHECK(count("<g") == count("</g>"));
  // The shots' legs are lines in g#paths, the heat map's cells rects in g#heat.
  const auto inside = [&svg](const std::string& group, const std::string& element) {
    const auto begin = svg.find("<g id=\"" + group + "\"");
    if (begin == std::string::npos) return 0;
    const auto end = svg.find("\n</g>", begin);
    int n = 0;
    for (auto p = svg.find(element, begin); p < end; p = svg.find(element, p + 1)) ++n;
    return n;
  };
  CHECK(inside("paths", "<line") > 0);
  CHECK(inside("heat", "<rect") > 15);
}
