// The GameState codec and the log format (rules/game_codec.h), plus codec.json at 100%.
#include <catch2/catch.hpp>

#include <iostream>
#include <string>

#include "cli/conform.h"
#include "rules/game_codec.h"

using namespace ghostball;
using physics::CodecError;
using rules::GameState;
using rules::GameType;
using rules::TurnType;

namespace {

const std::string kTable = "1 0.028575 1 0 0.5 1.5";

CodecError errorOf(const std::string& text) {
  return rules::parseGameState(text).error().code;
}

GameState sample8() {
  GameState g;
  g.turn_type = TurnType::kNormal;
  g.time_left = 177.356101348964;
  g.time_left_opp = 600;
  g.cur_player_started = false;
  g.table.setBall(0, physics::BallState::kStationary, {0.5, 1.5});
  g.open_table = false;
  g.solids = true;
  return g;
}

}  // namespace

TEST_CASE("codec.json conforms 100%", "[codec][conformance]") {
  const auto report = cli::conformFile(GHOSTBALL_FIXTURES_DIR "/codec.json");
  cli::printReport(std::cout, report, 20);
  CHECK(report.total == 32);
  CHECK(report.matched == report.total);
}

TEST_CASE("8-ball state prints as FastFiz: 6-digit times, two spaces before open", "[codec]") {
  CHECK(rules::formatGameState(sample8()) == "1 0 177.356 600 0 1 0.028575 1 0 0.5 1.5  0 1");
  const auto p = rules::parseGameState("1 0 177.356101348964 600 0 " + kTable + " 0 1");
  REQUIRE(p.ok());
  CHECK(p.value() == sample8());
  CHECK(p.value().fouls == 0);
  // Server encoding: 15 digits, the table in the view's form, "0 1" for closed solids.
  CHECK(rules::formatGameStateServer(sample8()) ==
        "1 0 177.356101348964 600 0 1  0.028575 1 0 0.5 1.5 0 1");
  GameState open = sample8();
  open.open_table = true;
  CHECK(rules::formatGameStateServer(open).substr(51) == "1 0");
  open.open_table = false;
  open.solids = false;
  CHECK(rules::formatGameStateServer(open).substr(51) == "0 0");
}

TEST_CASE("9-ball state: foul counters instead of open/solids", "[codec]") {
  const auto p = rules::parseGameState("2 8 300 250.5 1 " + kTable + " 1 2");
  REQUIRE(p.ok());
  const GameState& g = p.value();
  CHECK(g.game_type == GameType::kNineBall);
  CHECK(g.turn_type == TurnType::kNineBallFirstShot);
  CHECK(g.fouls == 1);
  CHECK(g.fouls_opp == 2);
  CHECK(g.open_table);  // NineBallState's getters
  CHECK_FALSE(g.solids);
  CHECK(rules::formatGameState(g) == "2 8 300 250.5 1 1 0.028575 1 0 0.5 1.5  1 2");
  CHECK(errorOf("2 0 0 0 1 " + kTable + " -1 0") == CodecError::kOutOfRange);
  CHECK(errorOf("2 0 0 0 1 " + kTable + " 1") == CodecError::kTruncated);
}

TEST_CASE("game type and turn type errors carry FastFiz's messages", "[codec][errors]") {
  for (const char* gt : {"0", "3", "-1", "99"}) {
    const auto p = rules::parseGameState(std::string(gt) + " 0 0 0 1 " + kTable + " 1 1");
    CHECK(p.error().code == CodecError::kUnknownGameType);
    CHECK(p.error().message == "Unidentified gameType");
    CHECK(p.error().position == 0);
  }
  // 8-ball: 0 1 2 4 5 6 7 are legal; TT_RESERVED and the 9-ball types are not.
  for (int tt = -1; tt <= 10; ++tt) {
    const auto p = rules::parseGameState("1 " + std::to_string(tt) + " 0 0 1 " + kTable + " 1 1");
    const bool legal = tt >= 0 && tt <= 7 && tt != 3;
    INFO(tt);
    CHECK(p.ok() == legal);
    if (!legal) {
      CHECK(p.error().code == CodecError::kIllegalTurnType);
      CHECK(p.error().message == "Illegal turn type in input!\n");
      CHECK(p.error().position == 2);
    }
  }
  // 9-ball: 0 1 4 5 8 9 are legal; TT_BEHIND_LINE, TT_RESERVED and the 8-ball decisions not.
  for (int tt = -1; tt <= 10; ++tt) {
    const auto p = rules::parseGameState("2 " + std::to_string(tt) + " 0 0 1 " + kTable + " 0 0");
    const bool legal = tt == 0 || tt == 1 || tt == 4 || tt == 5 || tt == 8 || tt == 9;
    INFO(tt);
    CHECK(p.ok() == legal);
    if (!legal) CHECK(p.error().code == CodecError::kIllegalTurnType);
  }
}

TEST_CASE("malformed game states give typed errors", "[codec][errors]") {
  CHECK(errorOf("") == CodecError::kTruncated);
  CHECK(errorOf("1") == CodecError::kTruncated);
  CHECK(errorOf("1 0 0 0 1 " + kTable + " 1") == CodecError::kTruncated);
  CHECK(errorOf("1 0 0 0 1 " + kTable) == CodecError::kTruncated);
  CHECK(errorOf("1 0 x 0 1 " + kTable + " 1 1") == CodecError::kNotANumber);
  CHECK(errorOf("1 0 nan 0 1 " + kTable + " 1 1") == CodecError::kNotANumber);
  CHECK(errorOf("1 0 1e400 0 1 " + kTable + " 1 1") == CodecError::kOutOfRange);
  CHECK(errorOf("1.0 0 0 0 1 " + kTable + " 1 1") == CodecError::kNotAnInteger);
  CHECK(errorOf("1 0 0 0 2 " + kTable + " 1 1") == CodecError::kBadBoolean);
  CHECK(errorOf("1 0 0 0 1 " + kTable + " 1 -1") == CodecError::kBadBoolean);
  CHECK(errorOf("1 0 0 0 1 " + kTable + " 1 1 0") == CodecError::kTrailingGarbage);
  CHECK(errorOf("1 0 0 0 1 101 " + kTable) == CodecError::kTooManyBalls);
  CHECK(errorOf("1 0 0 0 1 1 0.028575 42 0 0.5 1.5 1 1") == CodecError::kUnknownBallState);
  // `>>` spellings of the booleans are fine; a negative time (after a timeout) too.
  const auto p = rules::parseGameState("1 0 -3.5 0 +1 " + kTable + " 01 -0");
  REQUIRE(p.ok());
  CHECK(p.value().time_left == -3.5);
  CHECK(p.value().cur_player_started);
  CHECK_FALSE(p.value().solids);
}

TEST_CASE("LogWriter: sticky precision across lines", "[codec][log]") {
  GameState g = sample8();
  g.turn_type = TurnType::kBreak;
  rules::LogWriter w;
  w.gameType(GameType::kEightBall);
  w.tableShot({1.5, 0, 10, 270.25, 2});  // before any table: default precision
  w.state(g);
  rules::LogShot s;
  s.executed = {0.1, 0, 10, 270, 2};
  s.noiseless = s.executed;
  s.cue_x = 0.5;
  s.cue_y = 1.8;
  s.time_spent = 16.448;
  s.duration = 5.5;
  s.agent.push_back('A');  // (assigning a literal trips GCC 12's false -Wrestrict at -O3)
  s.opponent.push_back('B');
  w.shot(s);
  w.state(g);  // times and the first radius now carry 20 digits
  w.comment("done");
  CHECK(w.text() ==
        "GTYPE 1\n"
        "TSHOT 1.5 0 10 270.25 2\n"
        "STATE 1 4 177.356 600 0 1 0.028575 1 0 0.5 1.5  0 1\n"
        "SHOT 0.10000000000000000555 0 10 270 2 0.10000000000000000555 0 10 270 2 16 6 0 0.5 "
        "1.8000000000000000444 16.448000000000000398 5.5 1 \"A\" \"B\"\n"
        "STATE 1 4 177.35610134896398904 600 0 1 0.028574999999999999706 1 0 0.5 1.5  0 1\n"
        "COMMENT done\n");
  // And it reads back to the same records.
  const auto p = rules::parseLog(w.text());
  REQUIRE(p.ok());
  REQUIRE(p.value().size() == 6);
  CHECK(p.value()[3].shot == s);
  CHECK(rules::formatLog(p.value()) == w.text());
}

TEST_CASE("malformed log lines give typed errors", "[codec][log][errors]") {
  const std::string shot = "SHOT 0 0 10 270 2 0 0 10 270 2 16 6 0 0.5 1.8 1 5 1 \"A\" \"B\"\n";
  REQUIRE(rules::parseLog(shot).ok());
  CHECK(rules::parseLog("GTYPE 1\nFOO 1\n").error().code == CodecError::kBadLogLine);
  CHECK(rules::parseLog("GTYPE 1\nFOO 1\n").error().position == 8);
  CHECK(rules::parseLog("GTYPE 3\n").error().code == CodecError::kUnknownGameType);
  CHECK(rules::parseLog("SHOT 0 0 10 270 2 0 0 10 270 2 17 6 0 0.5 1.8 1 5 1 \"A\" \"B\"")
            .error()
            .code == CodecError::kUnknownBallId);
  CHECK(rules::parseLog("SHOT 0 0 10 270 2 0 0 10 270 2 16 7 0 0.5 1.8 1 5 1 \"A\" \"B\"")
            .error()
            .code == CodecError::kUnknownEnumValue);
  CHECK(rules::parseLog("SHOT 0 0 10 270 2 0 0 10 270 2 16 6 6 0.5 1.8 1 5 1 \"A\" \"B\"")
            .error()
            .code == CodecError::kUnknownEnumValue);
  CHECK(
      rules::parseLog("SHOT 0 0 10 270 2 0 0 10 270 2 16 6 0 0.5 1.8 1 5 1 A \"B\"").error().code ==
      CodecError::kBadLogLine);
  CHECK(rules::parseLog("SHOT 0 0 10 270 2 0 0 10 270 2 16 6 0 0.5 1.8 1 5 1 \"A\" \"B")
            .error()
            .code == CodecError::kBadLogLine);
  CHECK(rules::parseLog("SHOT 0 0 10 270 2 0 0 10 270 2 16 6 0 0.5 1.8 1 5 3 \"A\" \"B\"")
            .error()
            .code == CodecError::kUnknownNoiseType);
  CHECK(rules::parseLog("STATE 1 0 0 0 1 " + kTable + " 1 1 x\n").error().code ==
        CodecError::kTrailingGarbage);
  CHECK(rules::parseLog("TSHOT 0 0 10 270").error().code == CodecError::kTruncated);
}
