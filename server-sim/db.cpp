#include "server-sim/db.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace ghostball::server {

Stmt::~Stmt() {
  if (stmt_ != nullptr) {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
}

Stmt& Stmt::bind(int index, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, index, v) != SQLITE_OK) db_->fail("bind");
  return *this;
}
Stmt& Stmt::bind(int index, double v) {
  if (sqlite3_bind_double(stmt_, index, v) != SQLITE_OK) db_->fail("bind");
  return *this;
}
Stmt& Stmt::bind(int index, std::string_view v) {
  if (sqlite3_bind_text(stmt_, index, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    db_->fail("bind");
  return *this;
}
Stmt& Stmt::bindNull(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) db_->fail("bind");
  return *this;
}

bool Stmt::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->fail("step");
}

bool Stmt::isNull(int col) const {
  return sqlite3_column_type(stmt_, col) == SQLITE_NULL;
}
std::int64_t Stmt::integer(int col) const {
  return sqlite3_column_int64(stmt_, col);
}
double Stmt::real(int col) const {
  return sqlite3_column_double(stmt_, col);
}
std::string Stmt::text(int col) const {
  const auto* p = sqlite3_column_text(stmt_, col);
  if (p == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(p),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)));
}

Db::Db(const std::string& path) {
  if (sqlite3_open_v2(path.c_str(), &db_,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    std::string msg = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError("cannot open database " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec("PRAGMA foreign_keys=ON");
}

Db::~Db() {
  for (auto& [sql, stmt] : cache_) sqlite3_finalize(stmt);
  sqlite3_close(db_);
}

void Db::exec(std::string_view sql) {
  char* err = nullptr;
  const std::string s(sql);
  if (sqlite3_exec(db_, s.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err != nullptr ? err : "error";
    sqlite3_free(err);
    throw DbError("sqlite: " + msg + " in: " + s.substr(0, 120));
  }
}

Stmt Db::prepare(std::string_view sql) {
  std::string key(sql);
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, key.c_str(), static_cast<int>(key.size()), &stmt, nullptr) !=
        SQLITE_OK)
      throw DbError(std::string("sqlite prepare: ") + sqlite3_errmsg(db_) + " in: " + key);
    it = cache_.emplace(std::move(key), stmt).first;
  }
  return Stmt(*this, it->second);
}

std::int64_t Db::lastInsertId() const {
  return sqlite3_last_insert_rowid(db_);
}

void Db::checkWritable(const std::string& path) {
  if (path.empty() || path == ":memory:") return;
  namespace fs = std::filesystem;
  const fs::path p(path);
  std::error_code ec;
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  // WAL mode creates the -wal and -shm files next to the database: the directory must take them.
  for (const fs::path& f : {p, dir}) {
    if (f == p && !fs::exists(p, ec)) continue;
    if (::access(f.c_str(), W_OK) != 0)
      throw DbError("database " + path + " is not writable: " + f.string() + ": " +
                    std::strerror(errno));
  }
}

void Db::probeWrite() {
  if (sqlite3_db_readonly(db_, "main") == 1)
    throw DbError(std::string("database ") + sqlite3_db_filename(db_, "main") + " is read-only");
  std::int64_t version = 0;
  {
    auto s = prepare("PRAGMA user_version");
    if (s.step()) version = s.integer(0);
  }
  try {
    Tx tx(*this);
    exec("PRAGMA user_version=" + std::to_string(version));
    tx.commit();
  } catch (const DbError& e) {
    throw DbError(std::string("database ") + sqlite3_db_filename(db_, "main") +
                  " is not writable: " + e.what());
  }
}

void Db::fail(std::string_view what) const {
  throw DbError(std::string("sqlite ") + std::string(what) + ": " + sqlite3_errmsg(db_));
}

}  // namespace ghostball::server
