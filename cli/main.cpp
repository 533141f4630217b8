// ghostball: the project's tools executable (simulate, check conformance, benchmark, demo,
// a local match, offline self-play).
#include <CLI/CLI.hpp>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>

#include "agent/player.h"
#include "cli/analyze.h"
#include "cli/bench.h"
#include "cli/bench_planner.h"
#include "cli/conform.h"
#include "cli/eval_cli.h"
#include "cli/json_io.h"
#include "cli/match.h"
#include "cli/plan.h"
#include "cli/render.h"
#include "cli/selfplay.h"
#include "physics/preconditions.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "physics/simulator.h"

namespace {

using namespace ghostball;

std::string readAll(const std::string& path) {
  if (path == "-") {
    return {std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void printEvent(std::ostream& os, const physics::Event& e) {
  os << std::fixed << std::setprecision(6) << std::setw(10) << e.time << "  " << std::left
     << std::setw(15) << physics::eventTypeName(e.type) << std::right << " ball " << std::setw(2)
     << e.ball1;
  if (e.type == physics::EventType::kBallCollision) os << " with " << std::setw(2) << e.ball2;
  if (e.type == physics::EventType::kRailCollision) os << " on " << physics::railName(e.rail);
  if (e.type == physics::EventType::kPocketed) os << " in " << physics::pocketName(e.pocket);
  if (e.type == physics::EventType::kStateChange) {
    os << " -> " << physics::ballStateName(e.ball1_after.state);
  }
  os << "\n";
}

void printTable(std::ostream& os, const physics::TableState& s) {
  os << "ball  state          x (m)     y (m)\n";
  for (const physics::Ball& b : s) {
    os << std::setw(4) << b.id << "  " << std::left << std::setw(13)
       << physics::ballStateName(b.state) << std::right << std::fixed << std::setprecision(4)
       << std::setw(8) << b.pos.x << std::setw(10) << b.pos.y << "\n";
  }
}

int runDemo(std::uint64_t seed) {
  physics::Rng rng(seed);
  physics::TableState table = physics::rackEightBall(rng);
  // The FastFiz client's default break: centre ball, 5° elevation, straight at the rack.
  const physics::ShotParams shot{0.0, 0.0, 5.0, 270.0, 6.0};
  physics::EventLog log;
  physics::Simulator sim;
  const physics::ShotOutcome out = sim.simulate(table, shot, &log);
  std::cout << "Break from FastFiz's 8-ball rack (seed " << seed << "): a=0 b=0 theta=5 phi=270 "
            << "v=6\n";
  if (!out.ok()) {
    std::cout << "shot failed: " << physics::shotErrorName(out.error) << "\n";
    return 1;
  }
  for (const physics::Event& e : log) printEvent(std::cout, e);
  std::cout << "\n"
            << out.summary.num_events << " events, " << std::setprecision(3) << out.summary.duration
            << " s; pocketed:";
  for (int k = 0; k < out.summary.num_pocketed; ++k) {
    std::cout << " " << out.summary.pocketed[k].ball << " ("
              << physics::pocketName(out.summary.pocketed[k].pocket) << ")";
  }
  if (out.summary.num_pocketed == 0) std::cout << " none";
  std::cout << "\n\n";
  printTable(std::cout, table);
  return 0;
}

int runSim(const std::string& path, bool with_events) {
  const nlohmann::json in = nlohmann::json::parse(readAll(path));
  physics::TableState table =
      cli::tableStateFromJson(in.contains("input") ? in.at("input") : in.at("table"));
  const physics::ShotParams shot = cli::shotFromJson(in.at("shot"));
  physics::EventLog log;
  physics::Simulator sim;
  const physics::ShotOutcome out = sim.simulate(table, shot, with_events ? &log : nullptr);
  nlohmann::json j;
  j["outcome"] = out.ok() ? "ok" : "error";
  j["error"] =
      out.ok() ? nlohmann::json(nullptr) : nlohmann::json(physics::shotErrorName(out.error));
  j["precondition"] = {{"bits", out.precondition_bits},
                       {"flags", physics::preconditionBitNames(out.precondition_bits)}};
  j["output"] = cli::tableStateToJson(table);
  j["summary"] = cli::summaryToJson(out.summary);
  if (with_events) {
    j["events"] = nlohmann::json::array();
    for (const physics::Event& e : log) j["events"].push_back(cli::eventToJson(e));
  }
  std::cout << j.dump(2) << "\n";
  return out.ok() ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ghostball: FastFiz-exact pool physics tools"};
  app.require_subcommand(1);

  std::uint64_t demo_seed = 1;
  auto* demo = app.add_subcommand("demo", "Break from the racked state; print events and table");
  demo->add_option("--seed", demo_seed, "Seed of the rack dither")->capture_default_str();

  std::string sim_input = "-";
  bool sim_no_events = false;
  auto* sim = app.add_subcommand(
      "sim", "Simulate one shot: JSON {table|input: {balls:[...]}, shot: {a,b,theta,phi,v}}");
  sim->add_option("input", sim_input, "JSON file, or - for stdin")->capture_default_str();
  sim->add_flag("--no-events", sim_no_events, "Leave the event log out of the output");

  std::vector<std::string> conform_files;
  int conform_show = 20;
  auto* conform = app.add_subcommand("conform", "Run fixture files and compare with FastFiz");
  conform->add_option("files", conform_files, "Fixture files (shared FastFiz schema)")
      ->required()
      ->check(CLI::ExistingFile);
  conform->add_option("--show", conform_show, "How many mismatches to list")->capture_default_str();

  std::string bench_what = "physics";
  std::string bench_fixtures = "../shared/fixtures/fastfiz/physics.json";
  int bench_repeats = 3;
  int bench_count = 2000;
  std::string bench_oracle = "../shared/fixtures/fastfiz/oracle-finals.txt.gz";
  cli::PlannerBenchOptions bench_planner;
  bool bench_verbose = false;
  auto* bench = app.add_subcommand(
      "bench", "Benchmark with a signature: physics (shots/s) or planner (jpool's decisions)");
  bench->add_option("what", bench_what, "What to benchmark")
      ->check(CLI::IsMember({"physics", "planner"}))
      ->capture_default_str();
  bench
      ->add_option("--fixtures", bench_fixtures,
                   "physics: physics.json to include (skipped if absent)")
      ->capture_default_str();
  bench
      ->add_option("--oracle", bench_oracle,
                   "physics: oracle-finals.txt.gz to include (skipped if absent)")
      ->capture_default_str();
  bench->add_option("--positions", bench_planner.positions, "planner: positions file")
      ->capture_default_str();
  bench->add_option("--noise", bench_planner.noise, "planner: FastFiz noise factor")
      ->capture_default_str();
  bench->add_option("--seed", bench_planner.seed, "planner: seed")->capture_default_str();
  bench->add_option("--threads", bench_planner.threads, "planner: planning threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  bench->add_option("--params", bench_planner.params_file, "planner: parameter JSON");
  bench->add_option("--positions-count", bench_planner.count, "planner: first N positions (0: all)")
      ->capture_default_str();
  bench->add_flag("--verbose", bench_verbose, "planner: one line per decision");
  std::string bench_only;
  bench->add_option("--only", bench_only, "physics: run just this workload (profiling)")
      ->check(CLI::IsMember({"fixtures", "break", "typical", "oracle"}));
  bench->add_option("--repeats", bench_repeats, "Best of this many runs")->capture_default_str();
  bench->add_option("--count", bench_count, "Shots per generated workload")->capture_default_str();

  cli::MatchOptions match_o;
  auto* match = app.add_subcommand(
      "match", "Local match: a server, two agent processes, N games, a results table");
  match->add_option("--games", match_o.games, "Games to play")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  match->add_option("--p1", match_o.p1, "Player of agent 1 (breaks game 1)")
      ->check(CLI::IsMember(agent::playerNames()))
      ->capture_default_str();
  match->add_option("--p2", match_o.p2, "Player of agent 2")
      ->check(CLI::IsMember(agent::playerNames()))
      ->capture_default_str();
  match->add_option("--db", match_o.db, "SQLite records file (default: a temporary directory)");
  match->add_option("--clock", match_o.clock, "Seconds per player per game (0: no limit)")
      ->capture_default_str();
  match->add_option("--noise", match_o.noise, "FastFiz Gaussian noise factor (0: none)")
      ->capture_default_str();
  match->add_option("--game", match_o.game, "eight | nine (8-ball or 9-ball)")
      ->check(CLI::IsMember({"eight", "nine"}))
      ->capture_default_str();
  match->add_option("--ruleset", match_o.ruleset, "fastfiz | bca (bca: 8-ball only)")
      ->check(CLI::IsMember({"fastfiz", "bca"}))
      ->capture_default_str();
  match->add_option("--seed", match_o.seed, "Seed of the racks and the noise")
      ->capture_default_str();
  match->add_option("--timeout", match_o.timeout, "Seconds for the whole match (0: from the clock)")
      ->capture_default_str();
  match->add_option("--server-bin", match_o.server_bin, "ghostball-server to run");
  match->add_option("--agent-bin", match_o.agent_bin, "ghostball-agent to run");
  match->add_option("--log-level", match_o.log_level, "Agents' log level (logs go to files)")
      ->capture_default_str();
  match->add_flag("--view", match_o.view,
                  "Keep the server's replay viewer running after the match (until Ctrl-C)");

  cli::SelfplayOptions self_o;
  auto* selfplay = app.add_subcommand(
      "selfplay", "Games between two players in process (no network), with the server's noise");
  selfplay->add_option("--games", self_o.games, "Games to play")->capture_default_str();
  selfplay->add_option("--p1", self_o.p1, "First player (breaks the odd games)")
      ->check(CLI::IsMember(agent::playerNames()))
      ->capture_default_str();
  selfplay->add_option("--p2", self_o.p2, "Second player")
      ->check(CLI::IsMember(agent::playerNames()))
      ->capture_default_str();
  selfplay->add_option("--noise", self_o.noise, "FastFiz Gaussian noise factor (0: none)")
      ->capture_default_str();
  selfplay->add_option("--seed", self_o.seed, "Seed")->capture_default_str();
  selfplay->add_option("--game", self_o.game, "eight | nine")
      ->check(CLI::IsMember({"eight", "nine"}))
      ->capture_default_str();
  selfplay->add_flag("-v,--verbose", self_o.verbose, "A line per game");
  selfplay->add_flag("--p1-breaks", self_o.p1_breaks_all,
                     "p1 breaks every game (off-break win tests against the conceder)");
  selfplay->add_option("--params", self_o.params_file, "Planner parameter JSON for both players");
  selfplay->add_option("--threads", self_o.threads, "Planning threads per player")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();

  cli::AnalyzeOptions analyze_o;
  auto* analyze = app.add_subcommand(
      "analyze", "Candidate shots of a GameState; --svg: table, best paths, position heat map");
  analyze->add_option("state", analyze_o.state, "FastFiz GameState string, or a file with one")
      ->required();
  analyze->add_option("--svg", analyze_o.svg, "Write an SVG of the table here");
  analyze->add_option("--paths", analyze_o.paths, "Best shots drawn")->capture_default_str();
  analyze->add_option("--list", analyze_o.list, "Shots printed (0: all)")->capture_default_str();
  analyze->add_option("--cell", analyze_o.cell, "Heat map grid (m)")
      ->check(CLI::Range(0.002, 0.1))
      ->capture_default_str();
  analyze->add_flag("!--no-zones", analyze_o.zones, "Do not draw the shape zones");
  analyze
      ->add_option("--shot", analyze_o.shot,
                   "Simulate candidate K (as listed) and draw its cue path and crossing zones")
      ->check(CLI::Range(1, 1000000));
  analyze->add_option("--speed", analyze_o.speed, "Cue speed (m/s) of the --shot simulation")
      ->check(CLI::Range(0.1, 10.0))
      ->capture_default_str();

  const auto eval_cli = cli::addEvalCommands(app);

  cli::RenderOptions render_o;
  auto* render = cli::addRenderCommand(app, render_o);

  cli::PlanOptions plan_o;
  auto* plan = app.add_subcommand(
      "plan", "The jpool planner's shot for a GameState, as JSON with its estimated success");
  plan->add_option("state", plan_o.state, "FastFiz GameState string or file (default: stdin)");
  plan->add_option("--noise", plan_o.noise, "FastFiz Gaussian noise factor (0: none)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  plan->add_option("--params", plan_o.params_file, "Planner parameter JSON");
  plan->add_flag("--dump-params", plan_o.dump_params,
                 "Print the parameters in force as JSON (a template for --params) and exit");
  plan->add_option("--threads", plan_o.threads, "Planning threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  plan->add_option("--seed", plan_o.seed, "Seed of the planner's samples")->capture_default_str();
  plan->add_option("--game", plan_o.game, "eight | nine: the game the state must be")
      ->check(CLI::IsMember({"eight", "nine"}))
      ->capture_default_str();
  plan->add_option("--seconds", plan_o.seconds, "Thinking budget (0: the state's clock)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  plan->add_option("--two-shot", plan_o.two_shot,
                   "Also audit the decision two shots deep: M noisy executions of each of the "
                   "best-sampled variants, the full planner on every turn kept (0: off)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  plan->add_option("--two-shot-seed", plan_o.two_shot_seed,
                   "Seed of the audit's executions (0: --seed); another value redraws them for "
                   "the same plan")
      ->capture_default_str();
  plan->add_option("--two-shot-variants", plan_o.two_shot_variants,
                   "Variants the two-shot audit covers, most sampled first")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();

  CLI11_PARSE(app, argc, argv);

  try {
    if (const auto status = cli::runEvalCli(*eval_cli)) return *status;
    if (*demo) return runDemo(demo_seed);
    if (*analyze) return cli::runAnalyze(analyze_o, std::cout);
    if (*render) return cli::runRender(render_o, std::cout, std::cerr);
    if (*plan) return cli::runPlan(plan_o, std::cin, std::cout);
    if (*match) return cli::runMatch(match_o);
    if (*selfplay) return cli::runSelfplay(self_o);
    if (*sim) return runSim(sim_input, !sim_no_events);
    if (*conform) {
      int status = 0;
      for (const std::string& f : conform_files) {
        const cli::ConformReport r = cli::conformFile(f);
        cli::printReport(std::cout, r, conform_show);
        if (r.matched != r.total) status = 1;
      }
      return status;
    }
    if (*bench && bench_what == "planner") {
      const cli::PlannerBenchResult r =
          cli::runPlannerBench(bench_planner, bench_verbose ? &std::cout : nullptr);
      cli::printPlannerBench(std::cout, bench_planner, r);
      return 0;
    }
    if (*bench) {
      std::vector<cli::BenchResult> results;
      const auto wanted = [&](const char* name) {
        return bench_only.empty() || bench_only == name;
      };
      if (!wanted("fixtures")) {
      } else if (std::ifstream(bench_fixtures)) {
        results.push_back(cli::runWorkload(cli::fixtureWorkload(bench_fixtures), bench_repeats));
      } else {
        std::cerr << "bench: " << bench_fixtures << " not found, fixture workload skipped\n";
      }
      if (wanted("break")) {
        results.push_back(cli::runWorkload(cli::breakWorkload(bench_count, 1), bench_repeats));
      }
      if (wanted("typical")) {
        results.push_back(cli::runWorkload(cli::typicalWorkload(bench_count, 2), bench_repeats));
      }
      if (!wanted("oracle")) {
      } else if (std::ifstream(bench_oracle)) {
        results.push_back(cli::runWorkload(cli::oracleWorkload(bench_oracle), bench_repeats));
      } else {
        std::cerr << "bench: " << bench_oracle << " not found, oracle workload skipped\n";
      }
      cli::printBench(std::cout, results);
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "ghostball: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
