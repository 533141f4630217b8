// Issue 15, secret and verifiable noise, on a real server over loopback: a match's commitment is
// shown everywhere a match is shown and its secret nowhere until the match has finished (then
// everywhere, hashing to the commitment); `verify-match` reproduces a finished match, fails on a
// tampered copy and refuses an unfinished one; a pinned seed reproduces a match's records.
#include <sodium.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "fair_play_support.h"
#include "process_support.h"
#include "server-sim/db.h"
#include "server-sim/game_store.h"
#include "server-sim/verify_match.h"
#include "tests/support/bot.h"

using namespace ghostball;
using namespace fair_test;
using namespace server_test;
using server::Bot;
using server::BotBehaviour;
using server::BotOptions;
using server::VerifyReport;

namespace {

std::shared_ptr<Bot> bot(IoThread& io, std::uint16_t port, const std::string& name,
                         std::uint64_t seed, BotBehaviour b = BotBehaviour::kRandom) {
  BotOptions o;
  o.port = std::to_string(port);
  o.name = name;
  o.behaviour = b;
  o.seed = seed;
  o.password = "pw";
  auto p = Bot::create(io.io.get_executor(), o);
  p->start();
  return p;
}

// The secret as the file holds it (nobody but the operator reads the file itself).
std::string storedSecret(const std::string& db, std::int64_t match_id) {
  server::Db d(db);
  auto s = d.prepare("SELECT secret FROM matches WHERE id=?1");
  s.args(match_id);
  REQUIRE(s.step());
  return s.text(0);
}

// BLAKE2b-256("ghostball-noise-commit-v1" || secret), computed here with libsodium directly.
std::string commitmentOf(const std::string& secret_hex) {
  unsigned char secret[32];
  std::size_t len = 0;
  REQUIRE(sodium_hex2bin(secret, sizeof secret, secret_hex.data(), secret_hex.size(), nullptr, &len,
                         nullptr) == 0);
  REQUIRE(len == 32);
  const std::string tag = "ghostball-noise-commit-v1";
  std::string input = tag + std::string(reinterpret_cast<const char*>(secret), 32);
  unsigned char out[32];
  crypto_generichash(out, sizeof out, reinterpret_cast<const unsigned char*>(input.data()),
                     input.size(), nullptr, 0);
  char hex[65];
  sodium_bin2hex(hex, sizeof hex, out, sizeof out);
  return hex;
}

std::string cli(const std::string& args) {
  const auto r = test_support::capture(std::string(GHOSTBALL_SERVER_EXE) + " " + args);
  INFO(args);
  REQUIRE(r.status == 0);
  return r.output;
}

// Every way a match is shown: admin match_status, results and export_game, the CLI's results
// and export-game, the HTTP API's /api/matches and /api/games/ID. Each must carry the
// commitment; `seed` (the secret) only if `revealed`; the secret's digits never otherwise.
void checkEveryPath(FairServer& fs, std::int64_t mid, std::int64_t game_id, bool revealed) {
  const std::string secret = storedSecret(fs.db, mid);
  const std::string commitment = commitmentOf(secret);
  json api_match;
  const json all = fs.get("/api/matches");
  for (const json& m : all["matches"])
    if (m["match_id"] == mid) api_match = m;
  const json results = fs.admin("results", {{"match_id", mid}})["matches"][0];
  const json cli_results = json::parse(
      cli("results --json --match " + std::to_string(mid) + " --db " + fs.db))["matches"][0];
  const std::map<std::string, json> views{
      {"admin match_status", fs.status(mid)},
      {"admin results", results},
      {"admin export_game", fs.admin("export_game", {{"game_id", game_id}})},
      {"cli results", cli_results},
      {"cli export-game",
       json::parse(cli("export-game --db " + fs.db + " " + std::to_string(game_id)))},
      {"http /api/matches", api_match},
      {"http /api/games/ID", fs.get("/api/games/" + std::to_string(game_id))}};
  for (const auto& [path, view] : views) {
    INFO(path << ": " << view.dump().substr(0, 400));
    CHECK(view.value("seed_commitment", "") == commitment);
    CHECK(view.value("seed_pinned", true) == false);
    if (revealed) {
      CHECK(view.value("seed", "") == secret);
    } else {
      CHECK_FALSE(view.contains("seed"));
      CHECK(view.dump().find(secret) == std::string::npos);
      CHECK(view.dump().find(secret.substr(0, 16)) == std::string::npos);
    }
  }
}

// Plays a match of `games` between two random bots to its end.
std::int64_t playMatch(FairServer& fs, IoThread& io, const std::string& a, const std::string& b,
                       json args) {
  args["agents"] = {a, b};
  const auto mid = fs.admin("create_match", args)["match_id"].get<std::int64_t>();
  auto ba = bot(io, fs.port(), a, 1), bb = bot(io, fs.port(), b, 2);
  REQUIRE(fs.waitFinished(mid, 120s));
  ba->stop();
  bb->stop();
  return mid;
}

void copyDb(const std::string& from, const std::string& to) {
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(to + suffix);
    if (std::filesystem::exists(from + suffix))
      std::filesystem::copy_file(from + suffix, to + suffix);
  }
}

}  // namespace

TEST_CASE(
    "seed reveal: an unfinished match shows its commitment and never its secret on every path, "
    "and a finished one shows the secret, which hashes to the commitment",
    "[server][fair]") {
  FairServer fs("reveal");
  IoThread io;
  SyncClient c(io, fs.port());
  REQUIRE(c.login("rv1") != 0);
  const auto mid = fs.admin("create_match",
                            {{"agents", {"rv1", "rv2"}}, {"games", 1}, {"clock", 60}})["match_id"]
                       .get<std::int64_t>();
  const std::int64_t game_id = fs.gameId(mid);
  REQUIRE(game_id != 0);
  checkEveryPath(fs, mid, game_id, false);
  // rv1 concedes its break: the match's one game, and the match, are over.
  auto p = c.getShot(5000);
  REQUIRE(p.ok());
  REQUIRE(p->shot.has_value());
  SubmitShot concede;
  concede.game_id = p->shot->game_id;
  concede.state_id = p->shot->state_id;
  concede.shot.decision = rules::Decision::kConcede;
  REQUIRE(c.submit(concede).ok());
  REQUIRE(fs.waitFinished(mid, 10s));
  checkEveryPath(fs, mid, game_id, true);
}

TEST_CASE(
    "verify-match: a finished real match verifies, a tampered copy fails, an unfinished match "
    "is refused",
    "[server][fair]") {
  std::string db;
  std::int64_t mid = 0, unfinished = 0;
  {
    FairServer fs("verify");
    IoThread io;
    mid = playMatch(fs, io, "vf1", "vf2", {{"games", 2}, {"clock", 60}});
    unfinished = fs.admin("create_match", {{"agents", {"vf3", "vf4"}}})["match_id"];
    db = fs.db;
  }
  {
    server::GameStore store(db);
    const VerifyReport r = server::verifyMatch(store, mid);
    INFO(r.message);
    CHECK(r.outcome == VerifyReport::Outcome::kAgree);
    CHECK(r.games == 2);
    CHECK(r.shots > 2);
    CHECK(r.draws > 0);
    const VerifyReport u = server::verifyMatch(store, unfinished);
    CHECK(u.outcome == VerifyReport::Outcome::kRefused);
    CHECK_THAT(u.message, Catch::Contains("revealed only when it has finished"));
  }
  const std::string exe = GHOSTBALL_SERVER_EXE;
  const auto ok = test_support::run(exe + " verify-match --db " + db + " " + std::to_string(mid));
  WARN(ok.output);
  CHECK(ok.status == 0);
  CHECK_THAT(ok.output, Catch::Contains("2 games"));
  const auto refused =
      test_support::run(exe + " verify-match --db " + db + " " + std::to_string(unfinished));
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, Catch::Contains("cannot verify"));

  // Tampered copies: one ulp on one recorded executed phi; another secret (with or without its
  // commitment made to match): each fails, and says where.
  const std::map<std::string, std::string> tampers{
      {"an executed phi",
       "UPDATE shots SET nphi = nphi + abs(nphi) * 2.3e-16 WHERE id = (SELECT MIN(s.id) FROM "
       "shots s JOIN games g ON g.id = s.game_id WHERE g.match_id = " +
           std::to_string(mid) + " AND s.nphi IS NOT NULL)"},
      {"the secret",
       "UPDATE matches SET secret = substr(secret, 1, 63) || (CASE substr(secret, 64) WHEN '0' "
       "THEN '1' ELSE '0' END) WHERE id = " +
           std::to_string(mid)},
  };
  for (const auto& [what, sql] : tampers) {
    INFO("tampered: " << what);
    const std::string copy = tempDb("verify-tampered");
    copyDb(db, copy);
    {
      server::Db d(copy);
      d.exec(sql);
    }
    const auto bad =
        test_support::run(exe + " verify-match --db " + copy + " " + std::to_string(mid));
    WARN(what << " tampered: " << bad.output);
    CHECK(bad.status == 1);
    CHECK_THAT(bad.output, Catch::Contains("MISMATCH"));
  }
  // A forger who also replaces the commitment still cannot make another secret fit the shots.
  const std::string copy = tempDb("verify-forged");
  copyDb(db, copy);
  {
    server::Db d(copy);
    const std::string forged(64, 'a');
    d.prepare("UPDATE matches SET secret=?2, seed_commitment=?3 WHERE id=?1")
        .args(mid, forged, commitmentOf(forged))
        .run();
  }
  server::GameStore store(copy);
  const VerifyReport f = server::verifyMatch(store, mid);
  INFO(f.message);
  CHECK(f.outcome == VerifyReport::Outcome::kMismatch);
  CHECK_THAT(f.message, Catch::Contains("rack") || Catch::Contains("executed"));
}

TEST_CASE("seed reveal: two matches with the same pinned seed record the same games",
          "[server][fair]") {
  FairServer fs("pinned");
  IoThread io;
  const json args{{"games", 2}, {"clock", 0}, {"seed", 42}};
  const auto m1 = playMatch(fs, io, "pn1", "pn2", args);
  const auto m2 = playMatch(fs, io, "pn3", "pn4", args);
  const auto m3 = playMatch(fs, io, "pn5", "pn6", {{"games", 2}, {"clock", 0}});
  // What a match's games recorded, without ids, times and names: per game, every state and
  // every submission (intended and executed parameters, result, foul, summary).
  const auto played = [&](std::int64_t mid) {
    json out = json::array();
    const json st = fs.status(mid);
    for (const json& g : st["game_list"]) {
      json e = fs.admin("export_game", {{"game_id", g["game_id"]}});
      json states = json::array(), shots = json::array();
      for (const json& s : e["states"]) states.push_back(s["state"]);
      for (json s : e["shots"]) {
        for (const char* k :
             {"shot_id", "state_id", "agent_id", "time_spent", "created_at", "time_spent_client"})
          s.erase(k);
        shots.push_back(s);
      }
      out.push_back({{"states", states}, {"shots", shots}, {"end_reason", e["end_reason"]}});
    }
    return out;
  };
  const json s1 = fs.status(m1), s2 = fs.status(m2);
  CHECK(s1["seed_pinned"] == true);
  CHECK(s1["seed_origin"] == "pinned");
  CHECK(s1["seed_commitment"] == s2["seed_commitment"]);
  CHECK(s1["seed"] == s2["seed"]);
  CHECK(fs.status(m3)["seed_pinned"] == false);
  CHECK(fs.status(m3)["seed_commitment"] != s1["seed_commitment"]);
  const json p1 = played(m1);
  CHECK(p1.size() == 2);
  CHECK(p1 == played(m2));
  CHECK_FALSE(p1[0]["states"][0] == played(m3)[0]["states"][0]);  // a secret rack differs
}
