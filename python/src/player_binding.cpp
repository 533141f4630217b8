// The players from Python: random, greedy and jpool (the planner of agent/planner) deciding a
// GameState as the agents do over the network, with the GIL released while they think.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "agent/planner/jpool_player.h"
#include "agent/planner/params.h"
#include "agent/player.h"
#include "bindings.h"
#include "rules/game.h"

namespace ghostball::python {

namespace {

// A player of agent::makePlayer's names. jpool takes its parameters as JSON text (the package's
// Python side turns a dict or a file into it), the others none.
class PyPlayer {
 public:
  PyPlayer(const std::string& name, std::uint64_t seed, const std::string& params_json,
           int threads) {
    if (threads < 1 || threads > 256) throw py::value_error("threads: 1 to 256");
    if (!params_json.empty() && name != "jpool")
      throw py::value_error("params: only jpool takes parameters");
    try {
      if (name == "jpool" && !params_json.empty()) {
        player_ = std::make_unique<agent::planner::JPoolPlayer>(
            agent::planner::paramsFromJson(nlohmann::json::parse(params_json)), threads, seed);
      } else {
        agent::PlayerOptions options;
        options.threads = threads;
        player_ = agent::makePlayer(name, seed, options);
      }
    } catch (const std::exception& e) {  // a bad key or value in the parameters
      throw py::value_error(e.what());
    }
    if (!player_) throw py::value_error("player: one of random, greedy, jpool, conceder");
    name_ = name;
  }

  // `clock_s`: the player's remaining game clock, as a server reports it (None: the state's own
  // clocks; inf: no limit, so jpool plans for params.unlimited_shot_seconds).
  rules::GameShot decide(const rules::GameState& state, py::handle noise_arg,
                         std::optional<double> clock_s) {
    if (rules::isTerminal(state)) throw py::value_error("the state is terminal: nothing to decide");
    const physics::Noise noise = noiseFrom(noise_arg);
    if (clock_s && !(*clock_s > 0.0)) throw py::value_error("clock: seconds > 0 (inf: no limit)");
    py::gil_scoped_release release;
    const agent::Clock clock = !clock_s               ? agent::Clock::fromState(state)
                               : std::isinf(*clock_s) ? agent::Clock::unlimited()
                                                      : agent::Clock::in(*clock_s);
    return player_->decide(state, noise, clock);
  }

  // jpool's own account of its last decision; None for the other players.
  py::object lastPlan() const {
    const auto* jpool = dynamic_cast<const agent::planner::JPoolPlayer*>(player_.get());
    if (jpool == nullptr) return py::none();
    const agent::planner::Plan& p = jpool->lastPlan();
    py::dict d;
    d["kind"] = p.kind;
    d["success"] = p.success;
    d["foul"] = p.foul;
    d["value"] = p.value;
    d["samples"] = p.samples;
    d["variants"] = p.variants;
    d["candidates"] = p.candidates;
    d["total_samples"] = p.total_samples;
    d["lookahead_outcomes"] = p.lookahead_outcomes;
    d["widened"] = p.widened;
    d["position"] = p.position;
    d["deadline_hit"] = p.deadline_hit;
    d["seconds"] = p.seconds;
    // The candidates the selection rated, best estimate first.
    py::list rated;
    std::vector<const agent::planner::RatedVariant*> order;
    for (const auto& v : p.rated) order.push_back(&v);
    std::stable_sort(order.begin(), order.end(),
                     [](const auto* a, const auto* b) { return a->value > b->value; });
    for (const auto* v : order) {
      py::dict c;
      c["shot"] = v->shot;
      c["safety"] = v->safety;
      c["position"] = v->position;
      c["samples"] = v->samples;
      c["value"] = v->value;
      c["success"] = v->success;
      c["foul"] = v->foul;
      rated.append(std::move(c));
    }
    d["rated"] = rated;
    return d;
  }

  const std::string& name() const { return name_; }

 private:
  std::unique_ptr<agent::Player> player_;
  std::string name_;
};

}  // namespace

void bindPlayers(py::module_& m) {
  py::class_<PyPlayer>(m, "Player",
                       "A built-in player: 'random', 'greedy', 'jpool' (JPool's planner) or "
                       "'conceder'. The same seed (and threads) give the same decisions.")
      .def(py::init<const std::string&, std::uint64_t, const std::string&, int>(), py::arg("name"),
           py::arg("seed") = 1, py::arg("params_json") = "", py::arg("threads") = 1)
      .def("decide", &PyPlayer::decide, py::arg("state"), py::arg("noise") = 1.0,
           py::arg("clock") = py::none(),
           "The player's answer to a non-terminal GameState under `noise` (None, a Noise or a "
           "factor of E_FastFiz): a Shot. clock: the player's remaining game time in seconds, "
           "as a server reports it (None: the state's clocks; inf: no limit). jpool spreads it "
           "over the shots it expects to play.")
      .def_property_readonly("last_plan", &PyPlayer::lastPlan,
                             "jpool: its estimates for the last decision (kind, success, foul, "
                             "samples, candidates, ...); None for other players")
      .def_property_readonly("name", &PyPlayer::name);
}

}  // namespace ghostball::python
