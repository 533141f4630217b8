// The evaluation's machinery: seeds, players, the thread pool, the progress bar and the per-turn
// tallies of one game.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "agent/players.h"
#include "cli/eval.h"
#include "physics/seed_mix.h"
#include "physics/simulator.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "rules/names.h"

namespace ghostball::cli {
namespace {

// The progress line: one updating line on a terminal, a line per 10% (and at the end) otherwise.
class Progress {
 public:
  Progress(const std::string& label, int total, bool enabled)
      : label_(label), total_(total), enabled_(enabled), tty_(isatty(2) != 0) {}

  void update(int done, double seconds) {
    if (!enabled_) return;
    if (tty_) {
      constexpr int kWidth = 30;
      const int fill = total_ > 0 ? done * kWidth / total_ : kWidth;
      std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d games, %.0f s", label_.c_str(), fill,
                   "##############################", kWidth - fill, "", done, total_, seconds);
      if (done == total_) std::fputc('\n', stderr);
      std::fflush(stderr);
      return;
    }
    const int step = std::max(1, total_ / 10);
    if (done == total_ || done / step > last_ / step) {
      std::fprintf(stderr, "%s: %d/%d games, %.0f s\n", label_.c_str(), done, total_, seconds);
      last_ = done;
    }
  }

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool tty_;
  int last_ = 0;
};

TurnLoss classify(const agent::ShotRecord& r, const agent::RetryPolicy& retry) {
  if (r.timed_out) return TurnLoss::kTime;
  if (r.decided.decision == rules::Decision::kConcede || r.attempts > retry.maxSubmissions() ||
      !r.report.physics_executed) {
    return TurnLoss::kConceded;
  }
  if (r.turn_type == rules::TurnType::kBreak) return TurnLoss::kBreakFailed;
  if (r.game_over && !r.shooter_won) return TurnLoss::kEightBall;
  if (r.report.verdict.foul) return TurnLoss::kFoul;
  return TurnLoss::kMiss;
}

// The decided shot replayed on the state it was decided on, with `noise` drawn from `rng` (none:
// exactly as decided): did it keep the turn (or win)?
bool keepsTurn(const rules::GameState& before, rules::GameShot shot, rules::Ruleset ruleset,
               const physics::Noise& noise, physics::Rng& rng) {
  thread_local physics::Simulator sim;
  rules::GameState s = before;
  shot.time_spent = 0.0;
  noise.apply(shot.params, rng);
  rules::ExecuteOptions eo;
  eo.ruleset = ruleset;
  const rules::ShotReport r = rules::executeShot(s, shot, sim, rng, eo);
  if (r.error != rules::RulesError::kNone || !r.physics_executed) return false;
  if (r.result != rules::ShotResult::kOk && r.result != rules::ShotResult::kOkLostTurn) {
    return false;
  }
  // Kept the turn, or won: a TT_WIN state's current player is the winner.
  return s.cur_player_started == before.cur_player_started;
}

bool straightShotAvailable(const rules::GameState& s) {
  if (rules::isPositionRequired(s)) return true;  // ball in hand: the player chose the position
  const physics::Ball* cue = s.table.find(physics::kCueBall);
  return cue != nullptr && !agent::ghostShots(s.table, cue->pos, agent::legalTargets(s)).empty();
}

LossCause lossCause(const agent::ShotRecord& r, rules::Ruleset ruleset,
                    const physics::Noise& noise) {
  const rules::GameState& before = *r.state_before;
  physics::Rng exact(1);
  if (keepsTurn(before, r.decided, ruleset, physics::Noise::none(), exact)) {
    // The same draws for every lost turn: a fixed seed keeps the run reproducible.
    physics::Rng rng(0x68617264ull);  // "hard"
    int kept = 0;
    for (int k = 0; k < kHardShotReplays; ++k)
      kept += keepsTurn(before, r.decided, ruleset, noise, rng);
    return kept >= kSureShotSuccess * kHardShotReplays ? LossCause::kExecution
                                                       : LossCause::kHardShot;
  }
  if (!straightShotAvailable(before)) return LossCause::kPosition;
  return LossCause::kSelection;
}

}  // namespace

const char* lossCauseName(LossCause c) {
  switch (c) {
    case LossCause::kExecution:
      return "execution (a sure shot, >= 90% with noise)";
    case LossCause::kPosition:
      return "position (no straight-in shot left)";
    case LossCause::kSelection:
      return "selection (fails without noise)";
    case LossCause::kHardShot:
      return "hard shot (< 90% with noise)";
  }
  return "?";
}

std::uint64_t evalGameSeed(std::uint64_t seed, int game) {
  return physics::splitmix64(physics::splitmix64(seed) + static_cast<std::uint64_t>(game));
}

std::uint64_t evalPlayerSeed(std::uint64_t game_seed, int side) {
  return physics::splitmix64(game_seed ^
                             (0x504C4159ull + static_cast<std::uint64_t>(side)));  // "PLAY"
}

const char* turnLossName(TurnLoss l) {
  switch (l) {
    case TurnLoss::kNone:
      return "none";
    case TurnLoss::kBreakFailed:
      return "break failed";
    case TurnLoss::kMiss:
      return "later miss";
    case TurnLoss::kFoul:
      return "foul";
    case TurnLoss::kEightBall:
      return "lost on 8-ball";
    case TurnLoss::kTime:
      return "time loss";
    case TurnLoss::kConceded:
      return "conceded";
    case TurnLoss::kOther:
      return "other";
  }
  return "?";
}

const char* turnLossName(TurnLoss l, rules::GameType game) {
  if (game == rules::GameType::kNineBall && l == TurnLoss::kEightBall) return "lost the game";
  return turnLossName(l);
}

rules::GameType evalGameType(const EvalOptions& o) {
  const std::optional<rules::GameType> g = rules::gameTypeFromName(o.game);
  if (!g) throw std::invalid_argument("unknown game '" + o.game + "' (known: eight, nine)");
  return *g;
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto number = [&](const std::string& part) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(part, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (part.empty() || used != part.size()) v = -1;
    return v;
  };
  Shard s;
  if (slash != std::string::npos) {
    s.index = number(text.substr(0, slash));
    s.count = number(text.substr(slash + 1));
  }
  if (slash == std::string::npos || s.index < 0 || s.count < 1 || s.index >= s.count) {
    throw std::invalid_argument("--shard " + text + ": K/N with 0 <= K < N");
  }
  return s;
}

std::vector<int> shardGames(int total, Shard shard) {
  std::vector<int> games;
  for (int i = shard.index; i < total; i += shard.count) games.push_back(i);
  return games;
}

std::unique_ptr<agent::Player> buildPlayer(const std::string& name, std::uint64_t seed,
                                           const EvalOptions& o, int side) {
  const bool b_own = side == 1 && (!o.params_b_file.empty() || !o.params_b_text.empty());
  const std::string& file = b_own ? o.params_b_file : o.params_file;
  const std::string& text = b_own ? o.params_b_text : o.params_text;
  // The conceder and the baselines take no options; the planners read the params / threads.
  auto p = agent::makePlayer(name, seed, agent::PlayerOptions{file, o.threads, text});
  if (!p) {
    std::string names;
    for (const std::string& n : agent::playerNames()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown player '" + name + "' (known: " + names + ")");
  }
  return p;
}

agent::LocalGameOptions localOptions(const EvalOptions& o) {
  agent::LocalGameOptions lo;
  lo.game = evalGameType(o);
  lo.ruleset = o.ruleset == "bca" ? rules::Ruleset::kBca : rules::Ruleset::kFastFiz;
  lo.noise = o.noise > 0.0 ? physics::Noise::fastfiz(o.noise) : physics::Noise::none();
  lo.clock_seconds = o.clock;
  return lo;
}

std::vector<GameTally> runGames(int run_games, const EvalOptions& o, const std::string& label,
                                const std::function<GameTally(int)>& play) {
  const std::vector<int> indices = shardGames(run_games, o.shard);
  const int count = static_cast<int>(indices.size());
  std::vector<GameTally> out(indices.size());
  int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::clamp(jobs, 1, std::max(1, count));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < count;) {
      try {
        const int game = indices[static_cast<std::size_t>(i)];
        out[static_cast<std::size_t>(i)] = play(game);
        out[static_cast<std::size_t>(i)].index = game;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(count);  // stop handing out games
      }
      done.fetch_add(1);
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  Progress progress(label, count, o.progress);
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  int shown = -1;
  while (true) {
    const int d = done.load();
    if (d != shown) progress.update(d, seconds()), shown = d;
    if (d >= count) break;
    {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (error) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

GameTally playTallied(agent::Player& a, agent::Player& b, std::uint64_t seed,
                      const agent::LocalGameOptions& base, const rules::GameState* start,
                      int stop_at_turn_loss_of) {
  GameTally t;
  agent::LocalGameOptions lo = base;
  int last_shooter = -1;  // the side of the previous shot turn, for visits
  bool lost[2] = {false, false};
  // The state the side's previous shot of this visit was decided on (formatted only if lost).
  std::optional<rules::GameState> visit_previous[2];
  int shot_number[2] = {0, 0};
  // A side whose safety passed the turn, until the opponent's next shot turn answers it.
  bool safety_to_answer[2] = {false, false};
  lo.on_shot = [&](const agent::ShotRecord& r) {
    SideTally& s = t.side[r.shooter];
    s.think_s.push_back(r.think_seconds);
    if (!r.shot_required) {
      ++s.decisions;
      return true;
    }
    ++s.shots;
    if (const int other = 1 - r.shooter; safety_to_answer[other]) {
      safety_to_answer[other] = false;
      ++(r.kept_turn ? t.side[other].safeties_opponent_potted
                     : t.side[other].safeties_opponent_missed);
    }
    if (lo.game == rules::GameType::kEightBall && r.turn_type != rules::TurnType::kBreak &&
        r.decided.ball == physics::kUnknownBall) {
      ++s.safeties;
      safety_to_answer[r.shooter] = !r.kept_turn;
    }
    ++shot_number[r.shooter];
    if (last_shooter != r.shooter) {
      ++s.visits;
      visit_previous[r.shooter].reset();
    }
    last_shooter = r.shooter;
    if (r.report.physics_executed && r.report.verdict.foul) ++s.fouls;
    s.balls_pocketed += r.object_balls_pocketed;
    const bool is_break = r.turn_type == rules::TurnType::kBreak;
    if (is_break) ++s.break_shots;
    if (r.kept_turn) {
      if (r.state_before != nullptr) visit_previous[r.shooter] = *r.state_before;
      ++s.kept;
      if (is_break) {
        ++s.break_kept;
        if (r.object_balls_pocketed > 0) ++s.breaks_pocketing;
      }
      return true;
    }
    if (!lost[r.shooter]) s.first_loss = classify(r, lo.retry);
    if (r.report.physics_executed && !r.timed_out && r.state_before != nullptr) {
      const LossCause cause = lossCause(r, lo.ruleset, lo.noise);
      ++s.loss_causes[static_cast<int>(cause)];
      const std::string what = "shot " + std::to_string(shot_number[r.shooter]) + " (" +
                               turnLossName(classify(r, lo.retry), lo.game) + "; " +
                               lossCauseName(cause) + ")";
      if (visit_previous[r.shooter]) {
        s.lost_positions.push_back(
            {"before lost " + what, rules::formatGameState(*visit_previous[r.shooter])});
      }
      s.lost_positions.push_back({"lost " + what, rules::formatGameState(*r.state_before)});
    }
    lost[r.shooter] = true;
    return r.shooter != stop_at_turn_loss_of;
  };
  t.result = start ? agent::playLocalGameFrom(*start, a, b, seed, lo)
                   : agent::playLocalGame(a, b, seed, lo);
  for (int k = 0; k < 2; ++k) {
    SideTally& s = t.side[k];
    s.ran_out = t.result.winner == k && !lost[k];
    if (!lost[k] && t.result.winner != k) {
      // The side never lost a shot turn, yet did not win: a draw or a rules error (a time loss
      // or a concession is a lost shot turn, classified above).
      s.first_loss = TurnLoss::kOther;
    }
  }
  return t;
}

std::string lostPositionsText(const std::vector<GameTally>& games, int side) {
  std::string out;
  for (const GameTally& g : games) {
    for (const LostPosition& p : g.side[side].lost_positions) {
      out += "# game " + std::to_string(g.index) + ": " + p.comment + "\n" + p.state + "\n";
    }
  }
  return out;
}

TimeStats timeStats(std::vector<double> s) {
  TimeStats t;
  t.count = s.size();
  if (s.empty()) return t;
  std::sort(s.begin(), s.end());
  const auto at = [&](double q) {  // nearest rank
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(s.size())));
    return s[std::min(s.size() - 1, k == 0 ? 0 : k - 1)];
  };
  t.median = at(0.5);
  t.p90 = at(0.9);
  t.max = s.back();
  return t;
}

}  // namespace ghostball::cli
