#include "rules/game_codec.h"

#include <string>

namespace ghostball::rules {

using physics::TokenReader;

namespace {

// Whether FastFiz's state reader accepts this turn type value for the game (see the header).
bool legalTurnTypeValue(GameType game, int turn_type) {
  switch (game) {
    case GameType::kEightBall:
      return (turn_type >= 0 && turn_type <= 7 && turn_type != 3);
    case GameType::kNineBall:
      return turn_type == 0 || turn_type == 1 || turn_type == 4 || turn_type == 5 ||
             turn_type == 8 || turn_type == 9;
  }
  return false;
}

}  // namespace

bool readGameState(TokenReader& in, GameState& out) {
  out = GameState{};
  int game = 0;
  if (!in.readInt(game, "game type")) return false;
  if (game != 1 && game != 2) {
    return in.fail(CodecError::kUnknownGameType, in.lastTokenStart(), "Unidentified gameType");
  }
  out.game_type = static_cast<GameType>(game);
  int turn = 0;
  if (!in.readInt(turn, "turn type")) return false;
  if (!legalTurnTypeValue(out.game_type, turn)) {
    return in.fail(CodecError::kIllegalTurnType, in.lastTokenStart(),
                   "Illegal turn type in input!\n");
  }
  out.turn_type = static_cast<TurnType>(turn);
  if (!in.readDouble(out.time_left, "time left") ||
      !in.readDouble(out.time_left_opp, "opponent's time left") ||
      !in.readBool(out.cur_player_started, "curPlayerStarted") ||
      !physics::readTableState(in, out.table)) {
    return false;
  }
  if (out.game_type == GameType::kEightBall) {
    return in.readBool(out.open_table, "open table") && in.readBool(out.solids, "solids");
  }
  out.open_table = true;  // NineBallState's getters
  out.solids = false;
  if (!in.readInt(out.fouls, "fouls")) return false;
  if (out.fouls < 0) {
    return in.fail(CodecError::kOutOfRange, in.lastTokenStart(), "fouls: negative");
  }
  if (!in.readInt(out.fouls_opp, "opponent's fouls")) return false;
  if (out.fouls_opp < 0) {
    return in.fail(CodecError::kOutOfRange, in.lastTokenStart(), "opponent's fouls: negative");
  }
  return true;
}

Parsed<GameState> parseGameState(std::string_view text) {
  TokenReader in(text);
  GameState g;
  if (!readGameState(in, g) || !in.finish()) return in.error();
  return g;
}

namespace {

void appendInt(std::string& out, int v) { out += std::to_string(v); }

void appendPrefix(std::string& out, const GameState& s, int precision) {
  appendInt(out, static_cast<int>(s.game_type));
  out += ' ';
  appendInt(out, static_cast<int>(s.turn_type));
  out += ' ';
  physics::appendNumber(out, s.time_left, precision);
  out += ' ';
  physics::appendNumber(out, s.time_left_opp, precision);
  out += ' ';
  out += s.cur_player_started ? '1' : '0';
  out += ' ';
}

}  // namespace

void appendGameState(std::string& out, const GameState& s, bool& precision20) {
  appendPrefix(out, s, precision20 ? physics::kStickyPrecision : physics::kStreamPrecision);
  physics::appendTableState(out, s.table, precision20);
  out += ' ';
  if (s.game_type == GameType::kNineBall) {
    appendInt(out, s.fouls);
    out += ' ';
    appendInt(out, s.fouls_opp);
  } else {
    out += s.open_table ? '1' : '0';
    out += ' ';
    out += s.solids ? '1' : '0';
  }
}

std::string formatGameState(const GameState& s) {
  std::string out;
  out.reserve(64 + 56 * static_cast<std::size_t>(s.table.count));
  bool precision20 = false;
  appendGameState(out, s, precision20);
  return out;
}

std::string formatGameStateServer(const GameState& s) {
  std::string out;
  appendPrefix(out, s, physics::kServerPrecision);
  physics::appendTableStateServer(out, s.table);
  out += ' ';
  if (s.game_type == GameType::kNineBall) {
    appendInt(out, s.fouls);
    out += ' ';
    appendInt(out, s.fouls_opp);
  } else if (s.open_table) {
    out += "1 0";
  } else {
    out += s.solids ? "0 1" : "0 0";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// LogWriter

void LogWriter::number(double v) {
  physics::appendNumber(text_, v,
                        precision20_ ? physics::kStickyPrecision : physics::kStreamPrecision);
}

void LogWriter::gameType(GameType type) {
  text_ += "GTYPE ";
  appendInt(text_, static_cast<int>(type));
  text_ += '\n';
}

void LogWriter::state(const GameState& state) {
  text_ += "STATE ";
  appendGameState(text_, state, precision20_);
  text_ += '\n';
}

void LogWriter::shot(const LogShot& s) {
  text_ += "SHOT";
  for (const physics::ShotParams* p : {&s.executed, &s.noiseless}) {
    for (double v : {p->a, p->b, p->theta, p->phi, p->v}) {
      text_ += ' ';
      number(v);
    }
  }
  text_ += ' ';
  appendInt(text_, s.ball);
  text_ += ' ';
  appendInt(text_, static_cast<int>(s.pocket));
  text_ += ' ';
  appendInt(text_, static_cast<int>(s.decision));
  for (double v : {s.cue_x, s.cue_y, s.time_spent, s.duration}) {
    text_ += ' ';
    number(v);
  }
  text_ += ' ';
  text_ += physics::formatNoise(s.noise);
  text_ += " \"";
  text_ += s.agent;
  text_ += "\" \"";
  text_ += s.opponent;
  text_ += "\"\n";
}

void LogWriter::tableState(const physics::TableState& table) {
  text_ += "TSTATE ";
  physics::appendTableState(text_, table, precision20_);
  text_ += '\n';
}

void LogWriter::tableShot(const physics::ShotParams& p) {
  text_ += "TSHOT";
  for (double v : {p.a, p.b, p.theta, p.phi, p.v}) {
    text_ += ' ';
    number(v);
  }
  text_ += '\n';
}

void LogWriter::comment(std::string_view text) {
  text_ += "COMMENT ";
  text_ += text;
  text_ += '\n';
}

// ---------------------------------------------------------------------------------------------
// Log reading

namespace {

bool readParams(TokenReader& in, physics::ShotParams& p, const char* what) {
  const std::string w(what);
  return in.readDouble(p.a, w + " a") && in.readDouble(p.b, w + " b") &&
         in.readDouble(p.theta, w + " theta") && in.readDouble(p.phi, w + " phi") &&
         in.readDouble(p.v, w + " v");
}

bool readShotLine(TokenReader& in, LogShot& s) {
  if (!readParams(in, s.executed, "executed") || !readParams(in, s.noiseless, "noiseless")) {
    return false;
  }
  int ball = 0, pocket = 0, decision = 0;
  if (!in.readInt(ball, "called ball")) return false;
  if (ball < 0 || ball > physics::kUnknownBall) {
    return in.fail(CodecError::kUnknownBallId, in.lastTokenStart(),
                   "called ball: " + std::to_string(ball) + " is not a Ball::Type (0..16)");
  }
  if (!in.readInt(pocket, "called pocket")) return false;
  if (pocket < 0 || pocket > static_cast<int>(physics::Pocket::kUnknown)) {
    return in.fail(CodecError::kUnknownEnumValue, in.lastTokenStart(),
                   "called pocket: " + std::to_string(pocket) + " is not a Table::Pocket (0..6)");
  }
  if (!in.readInt(decision, "decision")) return false;
  if (decision < 0 || decision > static_cast<int>(Decision::kNineBallPushOut)) {
    return in.fail(CodecError::kUnknownEnumValue, in.lastTokenStart(),
                   "decision: " + std::to_string(decision) + " is not a Decision (0..5)");
  }
  s.ball = ball;
  s.pocket = static_cast<physics::Pocket>(pocket);
  s.decision = static_cast<Decision>(decision);
  std::string_view agent, opponent;
  if (!in.readDouble(s.cue_x, "cue_x") || !in.readDouble(s.cue_y, "cue_y") ||
      !in.readDouble(s.time_spent, "timeSpent") || !in.readDouble(s.duration, "duration") ||
      !physics::readNoise(in, s.noise) || !in.readQuoted(agent, "agent name") ||
      !in.readQuoted(opponent, "opponent name")) {
    return false;
  }
  s.agent = std::string(agent);
  s.opponent = std::string(opponent);
  return true;
}

}  // namespace

Parsed<std::vector<LogEntry>> parseLog(std::string_view text) {
  std::vector<LogEntry> entries;
  std::size_t line_start = 0;
  while (line_start < text.size()) {
    std::size_t line_end = text.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = text.size();
    const std::string_view line = text.substr(line_start, line_end - line_start);
    // Errors report offsets in the whole text.
    auto lift = [&](ParseError e) {
      e.position += line_start;
      return e;
    };
    const std::size_t space = line.find(' ');
    const std::string_view tag = line.substr(0, space);
    const std::string_view rest =
        space == std::string_view::npos ? std::string_view() : line.substr(space + 1);
    // The body reader works on the rest of the line; positions are shifted back after.
    const std::size_t body_offset = space == std::string_view::npos ? line.size() : space + 1;
    TokenReader in(rest);
    LogEntry e;
    bool ok = true;
    if (tag == "COMMENT") {
      e.tag = LogEntry::Tag::kComment;
      e.comment = std::string(rest);
    } else if (tag == "GTYPE") {
      e.tag = LogEntry::Tag::kGameType;
      int g = 0;
      ok = in.readInt(g, "game type");
      if (ok && g != 1 && g != 2) {
        ok = in.fail(CodecError::kUnknownGameType, in.lastTokenStart(), "Unidentified gameType");
      }
      if (ok) e.game_type = static_cast<GameType>(g);
      ok = ok && in.finish();
    } else if (tag == "STATE") {
      e.tag = LogEntry::Tag::kState;
      ok = readGameState(in, e.state) && in.finish();
    } else if (tag == "SHOT") {
      e.tag = LogEntry::Tag::kShot;
      ok = readShotLine(in, e.shot) && in.finish();
    } else if (tag == "TSTATE") {
      e.tag = LogEntry::Tag::kTableState;
      ok = physics::readTableState(in, e.table) && in.finish();
    } else if (tag == "TSHOT") {
      e.tag = LogEntry::Tag::kTableShot;
      ok = readParams(in, e.params, "shot") && in.finish();
    } else {
      ParseError err{CodecError::kBadLogLine, line_start,
                     "unknown log line tag '" + std::string(tag.substr(0, 24)) + "'"};
      return err;
    }
    if (!ok) {
      ParseError err = in.error();
      err.position += body_offset;
      return lift(err);
    }
    entries.push_back(std::move(e));
    line_start = line_end + 1;
  }
  return entries;
}

std::string formatLog(const std::vector<LogEntry>& entries) {
  LogWriter w;
  for (const LogEntry& e : entries) {
    switch (e.tag) {
      case LogEntry::Tag::kGameType:
        w.gameType(e.game_type);
        break;
      case LogEntry::Tag::kState:
        w.state(e.state);
        break;
      case LogEntry::Tag::kShot:
        w.shot(e.shot);
        break;
      case LogEntry::Tag::kTableState:
        w.tableState(e.table);
        break;
      case LogEntry::Tag::kTableShot:
        w.tableShot(e.params);
        break;
      case LogEntry::Tag::kComment:
        w.comment(e.comment);
        break;
    }
  }
  return w.text();
}

}  // namespace ghostball::rules
