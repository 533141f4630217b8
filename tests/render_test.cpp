// `ghostball render` end to end: the real executable writes SVG files, a real XML parser
// (libxml2's xmllint) reads them back, and what they show is compared with independent data —
// the state that was rendered, and the server's records of a game played by real processes.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "physics/rng.h"
#include "process_support.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "server-sim/db.h"

namespace {

namespace fs = std::filesystem;
using namespace ghostball;

using test_support::Run;
using test_support::run;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("ghostball-render-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const std::string kCli = GHOSTBALL_CLI_EXE;

// xmllint parses the whole file (a malformed document fails) and evaluates the XPath; an empty
// node set gives "".
std::string xpath(const fs::path& svg, const std::string& expr) {
  const Run r = run("xmllint --xpath \"" + expr + "\" " + svg.string());
  if (r.output.find("XPath set is empty") != std::string::npos) return "";
  INFO(r.output);
  REQUIRE(r.status == 0);
  return r.output;
}

int countBalls(const fs::path& svg) {
  REQUIRE(run("xmllint --noout " + svg.string()).status == 0);
  return std::stoi(xpath(svg, "count(//*[local-name()='g'][@class='ball'])"));
}

// data-id -> (cx, cy) of the elements an XPath selects (each printed as one XML element).
std::map<int, std::pair<double, double>> centres(const fs::path& svg, const std::string& expr) {
  std::map<int, std::pair<double, double>> out;
  const std::string text = xpath(svg, expr);
  const std::regex element(R"re(data-id="(\d+)" cx="([-0-9.]+)" cy="([-0-9.]+)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), element), end; it != end; ++it) {
    out[std::stoi((*it)[1])] = {std::stod((*it)[2]), std::stod((*it)[3])};
  }
  return out;
}

// The picture's mapping (cli/table_svg.cpp): a 30 px rail, 300 px/m, north at the top.
double pxOf(double x_m) {
  return 30.0 + 300.0 * x_m;
}
double pyOf(double y_m) {
  return 30.0 + 300.0 * (2.236 - y_m);
}

}  // namespace

TEST_CASE("render: a state's SVG is well-formed XML with one ball group per ball in play",
          "[render]") {
  if (run("xmllint --version").status != 0) FAIL("xmllint is missing (scripts/setup.sh)");
  TempDir tmp;
  physics::Rng rng(5);
  rules::GameState state = rules::rackedState(rules::GameType::kEightBall, rng);
  const fs::path racked = tmp.path / "racked.txt";
  std::ofstream(racked) << rules::formatGameState(state) << "\n";
  const fs::path svg = tmp.path / "racked.svg";
  REQUIRE(run(kCli + " render " + racked.string() + " -o " + svg.string()).status == 0);
  CHECK(countBalls(svg) == 16);

  // Three balls pocketed and one off the table: 12 drawn, exactly those ids, where the state
  // has them.
  state.table.balls[3].state = physics::BallState::kPocketedSW;
  state.table.balls[7].state = physics::BallState::kPocketedNE;
  state.table.balls[11].state = physics::BallState::kPocketedE;
  state.table.balls[14].state = physics::BallState::kNotInPlay;
  // Three balls out of the rack, in the open, so the player has direct shots (shape zones).
  state.table.balls[1].pos = {0.25, 1.00};
  state.table.balls[2].pos = {0.85, 1.30};
  state.table.balls[5].pos = {0.50, 1.90};
  const fs::path some = tmp.path / "some.txt";
  std::ofstream(some) << rules::formatGameState(state) << "\n";
  const fs::path svg2 = tmp.path / "some.svg";
  REQUIRE(run(kCli + " render " + some.string() + " --heat -o " + svg2.string()).status == 0);
  CHECK(countBalls(svg2) == 12);
  const std::string ids = xpath(svg2, "//*[local-name()='g'][@class='ball']/@data-id");
  for (const physics::Ball& b : state.table) {
    const bool shown = ids.find("data-id=\"" + std::to_string(b.id) + "\"") != std::string::npos;
    CHECK(shown == physics::isInPlay(b.state));
  }
  // The heat map is there (cells are rects inside g#heat).
  CHECK(std::stoi(xpath(svg2, "count(//*[@id='heat']/*)")) > 10);

  // --zones: shape zones drawn as polygons, each tagged with a ball the state has in play (not
  // the cue ball), every vertex on the cloth.
  const fs::path svg3 = tmp.path / "zones.svg";
  REQUIRE(run(kCli + " render " + some.string() + " --zones -o " + svg3.string()).status == 0);
  REQUIRE(run("xmllint --noout " + svg3.string()).status == 0);
  CHECK(std::stoi(xpath(svg3, "count(//*[@id='shape-zones']/*[local-name()='polygon'])")) > 10);
  const std::string zone_balls = xpath(svg3, "//*[@id='shape-zones']/*/@data-ball");
  const std::regex ball_attr(R"re(data-ball="(\d+)")re");
  int tagged = 0;
  for (std::sregex_iterator it(zone_balls.begin(), zone_balls.end(), ball_attr), end; it != end;
       ++it) {
    const int id = std::stoi((*it)[1]);
    const physics::Ball* b = state.table.find(static_cast<physics::BallId>(id));
    REQUIRE(b != nullptr);
    CHECK(id != 0);
    CHECK(physics::isInPlay(b->state));
    ++tagged;
  }
  CHECK(tagged > 10);
  const std::string zone_points = xpath(svg3, "//*[@id='shape-zones']/*/@points");
  const std::regex point(R"re(([-0-9.]+),([-0-9.]+))re");
  for (std::sregex_iterator it(zone_points.begin(), zone_points.end(), point), end; it != end;
       ++it) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    CHECK(x >= pxOf(0.0) - 1e-6);
    CHECK(x <= pxOf(1.116) + 1e-6);
    CHECK(y >= pyOf(2.236) - 1e-6);
    CHECK(y <= pyOf(0.0) + 1e-6);
  }
}

TEST_CASE("render: a recorded shot shows its balls and trajectories ending where the records say",
          "[render]") {
  if (run("xmllint --version").status != 0) FAIL("xmllint is missing (scripts/setup.sh)");
  TempDir tmp;
  const fs::path db_path = tmp.path / "games.db";
  // A real game: a server process and two agent processes (random vs random, seed 1).
  const Run match =
      run(kCli + " match --games 1 --p1 random --p2 random --seed 1 --db " + db_path.string());
  INFO(match.output);
  REQUIRE(match.status == 0);

  ghostball::server::Db db(db_path.string());
  int checked = 0;
  int compared = 0;  // resting places checked
  for (int k = 1; k <= 40 && checked < 6; ++k) {
    // The shot's recorded states before and after, straight from the records.
    auto q = db.prepare(
        "SELECT s.result, s.na IS NOT NULL, st.state_json, "
        "(SELECT state_json FROM states n WHERE n.game_id=st.game_id AND n.seq=st.seq+1) "
        "FROM shots s JOIN states st ON st.id=s.state_id WHERE s.game_id=1 ORDER BY s.id "
        "LIMIT 1 OFFSET ?1");
    q.args(k - 1);
    REQUIRE(q.step());
    if (q.integer(1) == 0 || q.isNull(3)) continue;
    const auto before = nlohmann::json::parse(q.text(2));
    const auto after = nlohmann::json::parse(q.text(3));
    // The balls in play before the strike; after a scratch the recorded state has the cue ball
    // pocketed and the shooter's placement puts it back, so it is drawn too.
    int in_play = 0;
    for (const auto& b : before["balls"]) {
      in_play += (b["state"] >= 1 && b["state"] <= 4) || b["id"] == 0;
    }

    const fs::path svg = tmp.path / ("shot" + std::to_string(k) + ".svg");
    const Run r = run(kCli + " render --db " + db_path.string() + " --game-id 1 --shot " +
                      std::to_string(k) + " -o " + svg.string());
    INFO("shot " << k << ": " << r.output);
    REQUIRE(r.status == 0);
    CHECK(countBalls(svg) == in_play);
    CHECK(std::stoi(xpath(svg, "count(//*[local-name()='polyline'][@data-id='0'])")) == 1);

    // Every resting place drawn is the ball's recorded position after the shot (the SVG keeps
    // two decimals of a pixel; a re-spotted ball would differ and is not expected here).
    const auto rests = centres(svg, "//*[local-name()='circle'][@class='rest']");
    compared += static_cast<int>(rests.size());
    for (const auto& b : after["balls"]) {
      const int id = b["id"];
      const auto it = rests.find(id);
      if (it == rests.end()) continue;
      CHECK(b["state"] >= 1);
      CHECK(b["state"] <= 4);
      CHECK(std::fabs(it->second.first - pxOf(b["x"])) <= 0.006);
      CHECK(std::fabs(it->second.second - pyOf(b["y"])) <= 0.006);
    }
    ++checked;
  }
  CHECK(checked == 6);
  CHECK(compared >= 6);
}

TEST_CASE("render: --game nine draws the 9-ball rack with the lowest ball ringed",
          "[render][nine]") {
  if (run("xmllint --version").status != 0) FAIL("xmllint is missing (scripts/setup.sh)");
  TempDir tmp;
  const fs::path svg = tmp.path / "nine.svg";
  const Run r = run(kCli + " render --game nine --seed 4 -o " + svg.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  // The rack of spec §9 drawn where rackedState(GT_NINEBALL) with the same seed puts it: ten
  // balls, and only the 1 (the lowest) marked as the ball to hit first.
  CHECK(countBalls(svg) == 10);
  physics::Rng rng(4);
  const rules::GameState rack = rules::rackedState(rules::GameType::kNineBall, rng);
  const auto attr = [&](int id, const char* name) {
    const std::string v = xpath(svg, "//*[local-name()='g'][@data-id='" + std::to_string(id) +
                                         "']/*[local-name()='circle'][1]/@" + name);
    std::smatch m;
    REQUIRE(std::regex_search(v, m, std::regex(R"re("([-0-9.]+)")re")));
    return std::stod(m[1]);
  };
  for (const physics::Ball& b : rack.table) {
    INFO("ball " << int(b.id));
    CHECK(std::abs(attr(b.id, "cx") - pxOf(b.pos.x)) < 0.01);
    CHECK(std::abs(attr(b.id, "cy") - pyOf(b.pos.y)) < 0.01);
  }
  CHECK(xpath(svg, "//*[local-name()='g'][@data-lowest='1']/@data-id") == " data-id=\"1\"\n");
  // A 9-ball state given as STATE: the lowest ball after the 1 and 2 are down is the 3.
  rules::GameState later = rack;
  later.turn_type = rules::TurnType::kNormal;
  later.table.balls[1].state = physics::BallState::kPocketedSW;
  later.table.balls[2].state = physics::BallState::kPocketedNE;
  later.fouls_opp = 2;
  const fs::path state = tmp.path / "later.txt";
  std::ofstream(state) << rules::formatGameState(later) << "\n";
  const fs::path svg2 = tmp.path / "later.svg";
  REQUIRE(run(kCli + " render " + state.string() + " -o " + svg2.string()).status == 0);
  CHECK(xpath(svg2, "//*[local-name()='g'][@data-lowest='1']/@data-id") == " data-id=\"3\"\n");
  CHECK(xpath(svg2, "//*[local-name()='text']").find("fouls in a row: 0 (to move), 2 (opponent)") !=
        std::string::npos);
  // An 8-ball picture marks no lowest ball, and --game must agree with STATE's game.
  const fs::path eight = tmp.path / "eight.svg";
  REQUIRE(run(kCli + " render --game eight -o " + eight.string()).status == 0);
  CHECK(xpath(eight, "//*[local-name()='g'][@data-lowest='1']") == "");
  const Run disagree =
      run(kCli + " render " + state.string() + " --game eight -o " + eight.string());
  CHECK(disagree.status == 1);
  CHECK(disagree.output.find("STATE is nine-ball") != std::string::npos);
}

TEST_CASE("render: bad input is a clear error, not a crash", "[render]") {
  TempDir tmp;
  const std::string out = " -o " + (tmp.path / "x.svg").string();
  const Run garbage = run(kCli + " render 'not a state'" + out);
  CHECK(garbage.status == 1);
  CHECK(garbage.output.find("bad game state") != std::string::npos);
  const Run no_db =
      run(kCli + " render --db " + (tmp.path / "none.db").string() + " --game-id 1 --shot 1" + out);
  CHECK(no_db.status == 1);
  CHECK(no_db.output.find("cannot open") != std::string::npos);
  const Run params = run(kCli + " render 'x' --params '1 2'" + out);
  CHECK(params.status == 1);
  // --game names the game now; a game id there says where it went.
  const Run old_flag = run(kCli + " render --db x.db --game 1 --shot 1" + out);
  CHECK(old_flag.status == 1);
  CHECK(old_flag.output.find("--game-id 1") != std::string::npos);
  CHECK_FALSE(fs::exists(tmp.path / "x.svg"));
}
