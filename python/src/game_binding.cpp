// The referee from Python: FastFiz's GameState for 8- and 9-ball (its string both ways), a shot
// with its call, cue placement and decision, and rules::executeShot — the one shot pipeline the
// server runs — with the noise applied as the server applies it (only when a shot is required).
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "physics/rng.h"
#include "physics/seed_mix.h"
#include "physics/simulator.h"
#include "physics/table.h"
#include "physics/table_codec.h"
#include "python/src/bindings.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "rules/game_state.h"
#include "rules/names.h"
#include "rules/nine_ball.h"

namespace ghostball::python {

namespace {

using rules::GameShot;
using rules::GameState;

GameState parseOrRaise(const std::string& text) {
  auto parsed = rules::parseGameState(text);
  if (!parsed)
    throw py::value_error("not a FastFiz GameState: " + physics::describe(parsed.error()));
  return parsed.value();
}

rules::GameType gameFrom(const std::string& name) {
  const auto g = rules::gameTypeFromName(name);
  if (!g) throw py::value_error("game: 'eight' or 'nine', not '" + name + "'");
  return *g;
}

rules::Ruleset rulesetFrom(const std::string& name) {
  const auto r = rules::rulesetFromName(name);
  if (!r) throw py::value_error("ruleset: 'fastfiz' or 'bca', not '" + name + "'");
  return *r;
}

// What execute_shot reports: the referee's result and the state after it.
struct ExecuteResult {
  rules::ShotReport report;
  GameState next;
  physics::ShotParams executed;  // after noise
};

std::string turnTypeName(rules::TurnType t) {
  static const char* const kNames[] = {"TT_NORMAL",
                                       "TT_BALL_IN_HAND",
                                       "TT_BEHIND_LINE",
                                       "TT_RESERVED",
                                       "TT_BREAK",
                                       "TT_WIN",
                                       "TT_EIGHTBALL_FOUL_ON_BREAK",
                                       "TT_EIGHTBALL_8BALL_POCKETED_ON_BREAK",
                                       "TT_NINEBALL_FIRST_SHOT",
                                       "TT_NINEBALL_PUSH_OUT"};
  const auto i = static_cast<std::size_t>(t);
  return i < std::size(kNames) ? kNames[i] : "TT_UNKNOWN";
}

ExecuteResult executeShot(const GameState& state, const GameShot& shot, py::handle noise_arg,
                          std::uint64_t seed, const std::string& ruleset) {
  const physics::Noise noise = noiseFrom(noise_arg);
  rules::ExecuteOptions options;
  options.ruleset = rulesetFrom(ruleset);
  ExecuteResult r;
  r.next = state;
  GameShot executed = shot;
  {
    py::gil_scoped_release release;
    // Two streams from one seed, as in-process games keep them: the noise's, and the referee's
    // (re-racks and re-spotting).
    physics::Rng rules_rng(physics::mixSeed(seed, {1}));
    if (rules::isShotRequired(state)) {
      physics::Rng noise_rng(physics::mixSeed(seed, {2}));
      noise.apply(executed.params, noise_rng);
    }
    physics::Simulator sim;
    r.report = rules::executeShot(r.next, executed, sim, rules_rng, options);
  }
  r.executed = executed.params;
  return r;
}

}  // namespace

void bindGame(py::module_& m) {
  py::class_<GameShot>(m, "Shot",
                       "A submission: the cue parameters, the cue placement (ball in hand, "
                       "the break), the called ball and pocket, and a decision (spec §10).")
      .def(py::init([](double a, double b, double theta, double phi, double v, double cue_x,
                       double cue_y, int ball, int pocket, int decision, double time_spent) {
             // Out-of-range calls and decisions are FastFiz's to judge (SR_BAD_PARAMS), as the
             // rules fixtures' call_values cases do; only what the C++ types cannot hold is
             // refused here.
             if (ball < -1000 || ball > 1000) throw py::value_error("ball: an id (16: no call)");
             if (pocket < -128 || pocket > 255) throw py::value_error("pocket: 0 to 6 (6: none)");
             if (decision < -128 || decision > 255) throw py::value_error("decision: 0 to 5");
             for (double p : {a, b, theta, phi, v, cue_x, cue_y})
               if (!std::isfinite(p)) throw py::value_error("shot parameters must be finite");
             GameShot s;
             s.params = {a, b, theta, phi, v};
             s.cue_x = cue_x;
             s.cue_y = cue_y;
             s.ball = static_cast<physics::BallId>(ball);
             s.pocket = static_cast<physics::Pocket>(static_cast<std::uint8_t>(pocket));
             s.decision = static_cast<rules::Decision>(static_cast<std::uint8_t>(decision));
             s.time_spent = time_spent;
             return s;
           }),
           py::kw_only(), py::arg("a") = 0.0, py::arg("b") = 0.0, py::arg("theta") = 0.0,
           py::arg("phi") = 0.0, py::arg("v") = 0.0, py::arg("cue_x") = 0.0, py::arg("cue_y") = 0.0,
           py::arg("ball") = 16, py::arg("pocket") = 6, py::arg("decision") = 0,
           py::arg("time_spent") = 0.0)
      .def_property_readonly("a", [](const GameShot& s) { return s.params.a; })
      .def_property_readonly("b", [](const GameShot& s) { return s.params.b; })
      .def_property_readonly("theta", [](const GameShot& s) { return s.params.theta; })
      .def_property_readonly("phi", [](const GameShot& s) { return s.params.phi; })
      .def_property_readonly("v", [](const GameShot& s) { return s.params.v; })
      .def_readonly("cue_x", &GameShot::cue_x)
      .def_readonly("cue_y", &GameShot::cue_y)
      .def_property_readonly("ball", [](const GameShot& s) { return int(s.ball); })
      .def_property_readonly("pocket", [](const GameShot& s) { return int(s.pocket); })
      .def_property_readonly("decision", [](const GameShot& s) { return int(s.decision); })
      .def_readonly("time_spent", &GameShot::time_spent);

  py::class_<GameState>(m, "GameState",
                        "FastFiz's game state (8- or 9-ball): turn type, clocks, whose turn, the "
                        "table and the groups or the fouls in a row.")
      .def_static("from_string", &parseOrRaise, py::arg("text"),
                  "Parses FastFiz's GameState string (spec §12); ValueError on bad input.")
      .def("to_string", &rules::formatGameState, "FastFiz's GameState string.")
      .def_static(
          "rack",
          [](const std::string& game, std::uint64_t seed) {
            physics::Rng rng(seed);
            return rules::rackedState(gameFrom(game), rng);
          },
          py::arg("game") = "eight", py::arg("seed") = 0,
          "The racked state: TT_BREAK, player A to break (spec §9, §10).")
      .def_property_readonly(
          "game", [](const GameState& s) { return std::string(rules::gameTypeName(s.game_type)); },
          "'eight' or 'nine'")
      .def_property_readonly(
          "turn_type", [](const GameState& s) { return int(s.turn_type); },
          "FastFiz's TurnType number")
      .def_property_readonly("turn_type_name",
                             [](const GameState& s) { return turnTypeName(s.turn_type); })
      .def_readonly("time_left", &GameState::time_left, "s, the player to move (0: no limit)")
      .def_readonly("time_left_opp", &GameState::time_left_opp)
      .def_readonly("cur_player_started", &GameState::cur_player_started,
                    "the player to move is the one who broke")
      .def_readonly("open_table", &GameState::open_table, "8-ball: no groups yet")
      .def_readonly("solids", &GameState::solids, "8-ball: the player to move has 1-7")
      .def_readonly("fouls", &GameState::fouls, "9-ball: the player to move's fouls in a row")
      .def_readonly("fouls_opp", &GameState::fouls_opp)
      .def_readonly("table", &GameState::table)
      .def_property_readonly("terminal", &rules::isTerminal)
      .def_property_readonly("shot_required", &rules::isShotRequired)
      .def_property_readonly("position_required", &rules::isPositionRequired,
                             "the shooter places the cue ball (cue_x, cue_y)")
      .def_property_readonly(
          "lowest_ball",
          [](const GameState& s) {
            const auto b = rules::nine_ball::lowestBall(s.table);
            return b == physics::kUnknownBall ? py::object(py::none())
                                              : py::object(py::int_(int(b)));
          },
          "the lowest object ball on the table (9-ball's ball to hit first)")
      .def("__eq__", [](const GameState& a, const GameState& b) { return a == b; })
      .def("__repr__",
           [](const GameState& s) {
             return "<ghostball.GameState " + std::string(rules::gameTypeName(s.game_type)) +
                    "-ball " + turnTypeName(s.turn_type) + ">";
           })
      // Pickled field by field: FastFiz's string rounds the clocks to 6 digits and a 9-ball
      // string has no groups, so it would not give back an equal state.
      .def(py::pickle(
          [](const GameState& s) {
            return py::make_tuple(int(s.game_type), int(s.turn_type), s.time_left, s.time_left_opp,
                                  s.cur_player_started, physics::formatTableState(s.table),
                                  s.open_table, s.solids, s.fouls, s.fouls_opp);
          },
          [](const py::tuple& t) {
            if (t.size() != 10) throw py::value_error("not a pickled GameState");
            GameState s;
            s.game_type = static_cast<rules::GameType>(t[0].cast<int>());
            s.turn_type = static_cast<rules::TurnType>(t[1].cast<int>());
            if (!rules::isLegalTurnType(s.game_type, s.turn_type))
              throw py::value_error("not a pickled GameState: illegal turn type");
            s.time_left = t[2].cast<double>();
            s.time_left_opp = t[3].cast<double>();
            s.cur_player_started = t[4].cast<bool>();
            auto table = physics::parseTableState(t[5].cast<std::string>());
            if (!table) throw py::value_error("not a pickled GameState: bad table");
            s.table = table.value();
            s.open_table = t[6].cast<bool>();
            s.solids = t[7].cast<bool>();
            s.fouls = t[8].cast<int>();
            s.fouls_opp = t[9].cast<int>();
            return s;
          }));

  py::class_<ExecuteResult>(m, "ShotReport", "What execute_shot() returns.")
      .def_property_readonly(
          "result",
          [](const ExecuteResult& r) {
            if (r.report.error != rules::RulesError::kNone) return std::string("rules_error");
            return std::string(rules::shotResultFastFizName(r.report.result));
          },
          "FastFiz's ShotResult name ('SR_OK', 'SR_OK_LOST_TURN', ...), or "
          "'rules_error' when FastFiz would have thrown")
      .def_readonly("state", &ExecuteResult::next, "the GameState after the submission")
      .def_property_readonly(
          "executed",
          [](const ExecuteResult& r) {
            return py::make_tuple(r.executed.a, r.executed.b, r.executed.theta, r.executed.phi,
                                  r.executed.v);
          },
          "the parameters simulated, after noise")
      .def_property_readonly("simulated",
                             [](const ExecuteResult& r) { return r.report.simulated(); })
      .def_property_readonly("foul", [](const ExecuteResult& r) { return r.report.verdict.foul; })
      .def_property_readonly("turn_type",
                             [](const ExecuteResult& r) { return int(r.report.verdict.turn_type); })
      .def_property_readonly("switched_sides",
                             [](const ExecuteResult& r) { return r.report.verdict.switch_sides; })
      .def_property_readonly("game_over",
                             [](const ExecuteResult& r) { return r.report.verdict.game_over; })
      .def_property_readonly("shooter_wins",
                             [](const ExecuteResult& r) { return r.report.verdict.shooter_wins; })
      .def_property_readonly(
          "shooter_fouls",
          [](const ExecuteResult& r) { return int(r.report.verdict.shooter_fouls); },
          "9-ball: the shooter's fouls in a row after the shot")
      .def_property_readonly("pocketed",
                             [](const ExecuteResult& r) {
                               py::list out;
                               if (!r.report.simulated()) return out;
                               for (int k = 0; k < r.report.summary.num_pocketed; ++k)
                                 out.append(int(r.report.summary.pocketed[k].ball));
                               return out;
                             })
      .def_property_readonly("first_ball_hit", [](const ExecuteResult& r) {
        const auto b = r.report.summary.firstBallHit();
        return r.report.simulated() && b != physics::kUnknownBall ? py::object(py::int_(int(b)))
                                                                  : py::object(py::none());
      });

  m.def("execute_shot", &executeShot, py::arg("state"), py::arg("shot"),
        py::arg("noise") = py::none(), py::arg("seed") = 0, py::arg("ruleset") = "fastfiz",
        "The referee on one submission (rules::executeShot, the server's pipeline): `noise` "
        "(None, a Noise or a factor) is applied only when the state requires a shot, drawn "
        "from `seed`; `state` is not modified.");
}

}  // namespace ghostball::python
