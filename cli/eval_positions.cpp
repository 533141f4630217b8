// Position files for `ghostball eval runout`: reading them (with line-numbered errors) and
// generating them reproducibly.
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "agent/player.h"
#include "cli/eval.h"
#include "rules/game.h"
#include "rules/game_codec.h"

namespace ghostball::cli {

std::vector<rules::GameState> readPositionsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return parsePositions({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()},
                        path);
}

std::vector<rules::GameState> parsePositions(const std::string& text, const std::string& name) {
  std::vector<rules::GameState> out;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const rules::Parsed<rules::GameState> p = rules::parseGameState(line);
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (!p.ok()) {
      std::string message = p.error().message;  // FastFiz's own messages end in a newline
      while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) {
        message.pop_back();
      }
      throw std::invalid_argument(where + "not a FastFiz GameState string: " + message +
                                  " (column " + std::to_string(p.error().position + 1) + ")");
    }
    if (!rules::isShotRequired(p.value())) {
      throw std::invalid_argument(where + "the state does not require a shot (terminal or a " +
                                  "decision turn)");
    }
    out.push_back(p.value());
  }
  if (out.empty()) throw std::invalid_argument(name + ": no positions");
  return out;
}

std::vector<rules::GameState> generatePositions(int count, std::uint64_t seed,
                                                rules::GameType game) {
  std::vector<rules::GameState> out;
  agent::LocalGameOptions lo;  // E_FastFiz noise, FastFiz rules, no clock
  lo.game = game;
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0;; ++attempt) {
      const std::uint64_t gs = evalGameSeed(seed, i * 1000 + attempt);
      const int turns = 2 + static_cast<int>(gs % 11);  // stop after 2 to 12 turns
      auto a = agent::makePlayer("greedy", evalPlayerSeed(gs, 0));
      auto b = agent::makePlayer("greedy", evalPlayerSeed(gs, 1));
      bool found = false;
      lo.on_shot = [&](const agent::ShotRecord& r) {
        const rules::GameState& s = *r.state_after;
        if (r.turn + 1 < turns || rules::isTerminal(s) || !rules::isShotRequired(s) ||
            s.turn_type == rules::TurnType::kBreak) {
          return true;
        }
        rules::GameState p = s;
        p.time_left = p.time_left_opp = 0.0;
        out.push_back(p);
        found = true;
        return false;
      };
      agent::playLocalGame(*a, *b, gs, lo);
      if (found) break;
    }
  }
  return out;
}

}  // namespace ghostball::cli
