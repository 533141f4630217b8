#include "cli/render.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "cli/analyze.h"
#include "physics/motion.h"
#include "physics/rng.h"
#include "rules/game.h"
#include "rules/names.h"
#include "rules/nine_ball.h"
#include "server-sim/db.h"
#include "server-sim/game_store_reads.h"
#include "server-sim/viewer/recorded_shot.h"

namespace ghostball::cli {

namespace {

using rules::ShotReplay;

physics::ShotParams parseParams(const std::string& text) {
  std::istringstream in(text);
  physics::ShotParams p;
  std::string extra;
  if (!(in >> p.a >> p.b >> p.theta >> p.phi >> p.v) || (in >> extra)) {
    throw std::runtime_error("--params wants five numbers \"a b theta phi v\" (mm mm deg deg m/s)");
  }
  return p;
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string paramsText(const physics::ShotParams& p) {
  return "a " + fixed(p.a, 1) + " mm, b " + fixed(p.b, 1) + " mm, θ " + fixed(p.theta, 1) +
         "°, φ " + fixed(p.phi, 1) + "°, v " + fixed(p.v, 2) + " m/s";
}

void addZones(TableSvg& svg, const rules::GameState& state) {
  agent::position::ShapeZoneOptions zo;
  zo.pocketable = playerMask(state);
  agent::position::ShapeZones zones;
  zones.compute(state.table, zo);
  svg.shapeZones(zones);
}

void addHeat(TableSvg& svg, const rules::GameState& state, double cell) {
  agent::position::PixelOptions po;
  po.cell = cell;
  po.pocketable = playerMask(state);
  svg.heatMap(agent::position::pixelRating(state.table, po));
}

}  // namespace

void drawTrajectories(TableSvg& svg, const ShotReplay& replay, double step_s) {
  if (!replay.simulated) return;
  // Rolling balls move in straight lines (spec §4), so only event times and the sliding (curved)
  // stretches need points: (time, is an event time).
  std::vector<std::pair<double, bool>> times;
  for (double t = 0.0; t < replay.summary.duration; t += step_s) times.emplace_back(t, false);
  for (const physics::Event& e : replay.events) times.emplace_back(e.time, true);
  times.emplace_back(replay.summary.duration, true);
  std::sort(times.begin(), times.end());
  std::vector<std::vector<physics::Vec2>> paths(static_cast<std::size_t>(replay.start.count));
  for (const auto& [t, event] : times) {
    const physics::TableState at = rules::positionsAt(replay, t);
    for (int i = 0; i < at.count; ++i) {
      const physics::Ball& b = at.balls[i];
      if (!physics::isInPlay(b.state) && !physics::isPocketed(b.state)) continue;
      if (!event && b.state != physics::BallState::kSliding) continue;
      auto& path = paths[static_cast<std::size_t>(i)];
      if (path.empty() || path.back().x != b.pos.x || path.back().y != b.pos.y) {
        path.push_back(b.pos);
      }
    }
  }
  for (int i = 0; i < replay.start.count; ++i) {
    const auto& path = paths[static_cast<std::size_t>(i)];
    if (path.size() < 2) continue;
    const physics::Ball& end = replay.end.balls[i];
    svg.trajectory(end.id, path);
    if (physics::isInPlay(end.state)) svg.restingPlace(end.id, end.pos);
  }
}

namespace {

// A 9-ball position: the lowest ball ringed, a caption line with it and the fouls in a row
// (spec §10.5: the third loses).
void markNineBall(TableSvg& svg, const rules::GameState& s) {
  if (s.game_type != rules::GameType::kNineBall) return;
  const physics::BallId lowest = rules::nine_ball::lowestBall(s.table);
  svg.markLowest(lowest);
  std::string line = "9-ball: ";
  line += lowest == physics::kUnknownBall ? std::string("no object ball left")
                                          : "lowest ball " + std::to_string(lowest);
  line += ", fouls in a row: " + std::to_string(s.fouls) + " (to move), " +
          std::to_string(s.fouls_opp) + " (opponent)";
  if (s.turn_type == rules::TurnType::kNineBallFirstShot) line += ", push-out allowed";
  if (s.turn_type == rules::TurnType::kNineBallPushOut) line += ", answer the push-out";
  svg.caption(line);
}

}  // namespace

CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o) {
  auto* r = app.add_subcommand(
      "render", "SVG of a GameState (optionally a shot from it) or of a recorded game's shot");
  r->add_option("state", o.state, "FastFiz GameState string, or a file with one");
  r->add_option("--params", o.params, "Simulate this shot from STATE: \"a b theta phi v\"");
  r->add_option("--cue", o.cue, "Cue placement \"x y\" (m) if STATE needs one (default: as is)");
  r->add_option("--game", o.game,
                "eight | nine: without STATE, draw that game's rack; with it, STATE's game");
  r->add_option("--seed", o.seed, "The rack's dither seed (with --game and no STATE)")
      ->capture_default_str();
  r->add_option("--db", o.db, "The server's SQLite records");
  r->add_option("--game-id", o.game_id, "Game id in --db");
  r->add_option("--shot", o.shot, "Shot number K in the game (from 1, as the viewer counts)");
  r->add_flag("--heat", o.heat, "Add the position rating heat map for the player to move");
  r->add_flag("--zones", o.zones, "Add the shape zones of the player to move (before the shot)");
  r->add_option("--cell", o.cell, "Heat map grid (m)")->capture_default_str();
  r->add_option("--scale", o.px_per_m, "Pixels per metre")
      ->check(CLI::Range(50.0, 2000.0))
      ->capture_default_str();
  r->add_option("-o,--output", o.out, "Output SVG file (\"-\": stdout)")->required();
  return r;
}

int runRender(const RenderOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.out.empty()) throw std::runtime_error("-o FILE is required (\"-\" for stdout)");
    if (!(o.cell >= 0.002 && o.cell <= 0.2)) throw std::runtime_error("--cell: 0.002 to 0.2 m");
    std::optional<rules::GameType> game;
    if (!o.game.empty()) {
      game = rules::gameTypeFromName(o.game);
      if (!game && o.game.find_first_not_of("0123456789") == std::string::npos)
        throw std::runtime_error(
            "--game names the game (eight or nine); a recorded game is "
            "--game-id " +
            o.game);
      if (!game) throw std::runtime_error("--game: eight or nine, not '" + o.game + "'");
    }
    TableSvg svg(o.px_per_m);
    if (!o.db.empty()) {
      if (!o.state.empty() || !o.params.empty() || game)
        throw std::runtime_error(
            "give either STATE [--params], --game, or --db --game-id --shot, not two of them");
      if (o.game_id <= 0 || o.shot <= 0)
        throw std::runtime_error("--db needs --game-id ID and --shot K (from 1)");
      if (!std::ifstream(o.db)) throw std::runtime_error("cannot open " + o.db);
      server::Db db(o.db);
      auto rec = server::viewer::loadRecordedShot(db, o.game_id, o.shot);
      if (const auto* e = std::get_if<server::viewer::RecordError>(&rec))
        throw std::runtime_error(e->message);
      const auto& shot = std::get<server::viewer::RecordedShot>(rec);
      const auto by = server::readAgent(db, shot.agent_id);
      if (o.heat) addHeat(svg, shot.before, o.cell);
      if (o.zones) addZones(svg, shot.before);
      markNineBall(svg, shot.before);
      svg.caption("game " + std::to_string(o.game_id) + ", shot " + std::to_string(o.shot) +
                  (by ? " by " + by->name + ": " + shot.result : std::string()));
      if (shot.ran) {
        const ShotReplay replay = rules::replayShot(shot.before, shot.executed, shot.ruleset);
        drawTrajectories(svg, replay);
        svg.balls(replay.start, shot.executed.ball, shot.executed.pocket);
        svg.caption("called " + (shot.executed.ball == physics::kUnknownBall
                                     ? std::string("nothing")
                                     : std::to_string(shot.executed.ball) + " in " +
                                           std::string(physics::pocketName(shot.executed.pocket))));
        svg.caption("executed " + paramsText(shot.executed.params));
      } else {
        svg.balls(shot.before.table);
        svg.caption("no physics: the submission was a decision, a concession or a timeout");
      }
    } else {
      if (o.state.empty() && !game)
        throw std::runtime_error("give a STATE, --game eight|nine, or --db --game-id --shot");
      physics::Rng rack_rng(o.seed);
      const rules::GameState state =
          o.state.empty() ? rules::rackedState(*game, rack_rng) : loadGameState(o.state);
      if (game && state.game_type != *game)
        throw std::runtime_error("--game " + o.game + ", but STATE is " +
                                 std::string(rules::gameTypeName(state.game_type)) + "-ball");
      markNineBall(svg, state);
      if (o.heat) addHeat(svg, state, o.cell);
      if (o.zones) addZones(svg, state);
      if (!o.params.empty()) {
        rules::GameShot shot;
        shot.params = parseParams(o.params);
        if (!o.cue.empty()) {
          std::istringstream in(o.cue);
          std::string extra;
          if (!(in >> shot.cue_x >> shot.cue_y) || (in >> extra))
            throw std::runtime_error("--cue wants two numbers \"x y\" (m)");
        } else if (const physics::Ball* cue = state.table.find(physics::kCueBall)) {
          shot.cue_x = cue->pos.x;
          shot.cue_y = cue->pos.y;
        }
        const ShotReplay replay = rules::replayShot(state, shot, rules::Ruleset::kFastFiz);
        if (!replay.simulated)
          throw std::runtime_error("the shot cannot be played: " + replay.error);
        drawTrajectories(svg, replay);
        svg.balls(replay.start);
        svg.caption(paramsText(shot.params));
      } else {
        svg.balls(state.table);
      }
    }
    const std::string text = svg.str();
    if (o.out == "-") {
      out << text;
    } else {
      std::ofstream file(o.out);
      if (!(file << text)) throw std::runtime_error("cannot write " + o.out);
      out << "wrote " << o.out << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    err << "ghostball render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ghostball::cli
