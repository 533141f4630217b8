// Faults (issue 15, deliverable 6) for real: a full disk under a running match, on a small
// tmpfs mounted for the test (CI runs as root; elsewhere the case is skipped and says why), and
// a read-only records file, which `serve` must report at start.
#include <catch2/catch.hpp>

#include <sys/mount.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "hostile_support.h"
#include "process_support.h"
#include "tests/support/bot.h"

using namespace server_test;
using namespace hostile;
using namespace ghostball;
using nlohmann::json;

namespace {

// A tmpfs of `size` at a fresh directory, unmounted on destruction. ok == false: not root or
// the mount failed (why says which).
struct TmpfsMount {
  std::filesystem::path dir;
  bool ok = false;
  std::string why;
  TmpfsMount(const std::string& tag, const char* size) {
    dir = std::filesystem::temp_directory_path() /
          ("ghostball-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    if (::geteuid() != 0) {
      why = "not root: cannot mount a tmpfs";
      return;
    }
    const std::string opts = std::string("size=") + size;
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) != 0) {
      why = std::string("mount -t tmpfs failed: ") + std::strerror(errno);
      return;
    }
    ok = true;
  }
  bool remountReadOnly() {
    const std::string opts = "size=4m";
    return ::mount("tmpfs", dir.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, opts.c_str()) == 0;
  }
  ~TmpfsMount() {
    if (ok) ::umount2(dir.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

// Writes zeros to `path` until the file system is full; the bytes written.
std::size_t fill(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::vector<char> chunk(64 << 10, 0);
  std::size_t total = 0;
  for (;;) {
    const auto n = std::fwrite(chunk.data(), 1, chunk.size(), f);
    total += n;
    if (n < chunk.size() || std::fflush(f) != 0) break;
  }
  std::fclose(f);
  return total;
}

std::int64_t gamesFinished(server::Server& s, std::int64_t match) {
  auto r = s.admin("match_status", json{{"match_id", match}});
  return r ? r.value()["games_done"].get<std::int64_t>() : -1;
}

}  // namespace

TEST_CASE("hostile: disk full under a match: the game resumes when space is freed, no restart",
          "[hostile][faults]") {
  // Big enough for the whole match once the filler is gone (the WAL grows ~4 MB per 1000
  // pages before a checkpoint), small enough to fill in a moment.
  TmpfsMount fs("diskfull", "32m");
  if (!fs.ok) {
    WARN("skipped: " << fs.why);  // Catch2 v2 has no SKIP
    return;
  }
  const std::string db = (fs.dir / "games.db").string();
  server::Server s(serverOptions(db));
  quietLogs();
  REQUIRE_FALSE(s.start());
  const int games = 6;
  auto m = s.admin("create_match", json{{"agents", {"f1", "f2"}},
                                        {"games", games},
                                        {"clock", 60},
                                        {"seed", 9},
                                        {"credentials", {{"f1", "pw"}, {"f2", "pw"}}}});
  REQUIRE(m.ok());
  const auto match = m.value()["match_id"].get<std::int64_t>();
  IoThread io;
  std::vector<std::shared_ptr<server::Bot>> bots;
  for (const char* name : {"f1", "f2"}) {
    server::BotOptions o;
    o.port = std::to_string(s.port());
    o.name = name;
    o.password = "pw";
    o.seed = name[1] == '1' ? 1 : 2;
    bots.push_back(server::Bot::create(io.io.get_executor(), o));
    bots.back()->start();
  }
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (gamesFinished(s, match) < 1 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(10ms);
  REQUIRE(gamesFinished(s, match) >= 1);

  const auto filler = fs.dir / "filler";
  REQUIRE(fill(filler) > 0);
  // Submissions fail now (internal_error) and the match stands still.
  const auto until2 = std::chrono::steady_clock::now() + 20s;
  auto errors = [&] { return bots[0]->stats().errors + bots[1]->stats().errors; };
  while (errors() < 5 && std::chrono::steady_clock::now() < until2)
    std::this_thread::sleep_for(10ms);
  REQUIRE(errors() >= 5);
  const auto stuck_at = gamesFinished(s, match);
  std::this_thread::sleep_for(300ms);
  CHECK(gamesFinished(s, match) == stuck_at);

  std::filesystem::remove(filler);
  auto sizes = [&] {
    std::string out;
    for (const auto& e : std::filesystem::directory_iterator(fs.dir))
      out += e.path().filename().string() + "=" + std::to_string(e.file_size()) + " ";
    return out + "free=" + std::to_string(std::filesystem::space(fs.dir).available);
  };
  INFO("after freeing: " << sizes());
  const auto until3 = std::chrono::steady_clock::now() + 30s;
  while (gamesFinished(s, match) < games && std::chrono::steady_clock::now() < until3)
    std::this_thread::sleep_for(20ms);
  CHECK(gamesFinished(s, match) == games);
  for (auto& b : bots) b->stop();
  s.stop();
}

TEST_CASE("hostile: serve reports a read-only database at start", "[hostile][faults]") {
  TmpfsMount fs("readonly", "4m");
  std::filesystem::path dir = fs.dir;
  const std::string db = (dir / "games.db").string();
  {
    server::Server s(serverOptions(db));
    quietLogs();
    REQUIRE_FALSE(s.start());
    s.stop();
  }
  if (fs.ok) {
    REQUIRE(fs.remountReadOnly());  // root writes through file modes, not a read-only mount
  } else {
    if (::geteuid() == 0) {
      WARN("skipped: " << fs.why);
      return;
    }
    std::filesystem::permissions(db, std::filesystem::perms::owner_read);
    std::filesystem::permissions(
        dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  }
  const auto r = test_support::run(std::string(GHOSTBALL_SERVER_EXE) + " serve --db '" + db +
                                   "' --port 0 --log-level off");
  if (!fs.ok) std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  CHECK(r.status == 1);
  INFO(r.output);
  CHECK((r.output.find("read-only") != std::string::npos ||
         r.output.find("not writable") != std::string::npos));
}
