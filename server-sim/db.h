// A thin SQLite layer for the server's records: one connection, cached prepared statements,
// typed binds and columns, scoped transactions. Failures throw DbError (the server turns them
// into internal_error); nothing here knows the schema.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

namespace ghostball::server {

class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Db;

// A prepared statement from Db's cache: bind, step, read columns. Reset on destruction.
class Stmt {
 public:
  Stmt(Db& db, sqlite3_stmt* stmt) : db_(&db), stmt_(stmt) {}
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  Stmt(Stmt&& o) noexcept : db_(o.db_), stmt_(o.stmt_) { o.stmt_ = nullptr; }

  Stmt& bind(int index, std::int64_t v);
  Stmt& bind(int index, int v) { return bind(index, static_cast<std::int64_t>(v)); }
  Stmt& bind(int index, double v);
  Stmt& bind(int index, std::string_view v);
  Stmt& bind(int index, const char* v) { return bind(index, std::string_view(v)); }
  Stmt& bind(int index, const std::string& v) { return bind(index, std::string_view(v)); }
  Stmt& bindNull(int index);
  template <class T>
  Stmt& bind(int index, const std::optional<T>& v) {
    return v ? bind(index, *v) : bindNull(index);
  }
  // Binds the arguments to ?1, ?2, ... in order.
  template <class... Args>
  Stmt& args(const Args&... a) {
    int i = 0;
    (bind(++i, a), ...);
    return *this;
  }

  bool step();  // true: a row is available
  void run() {  // steps to completion
    while (step()) {
    }
  }

  bool isNull(int col) const;
  std::int64_t integer(int col) const;
  double real(int col) const;
  std::string text(int col) const;

 private:
  Db* db_;
  sqlite3_stmt* stmt_;
};

class Db {
 public:
  // Opens (creating) the file in WAL mode with synchronous=NORMAL, foreign keys and a busy
  // timeout. ":memory:" works too (no WAL).
  explicit Db(const std::string& path);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  void exec(std::string_view sql);
  Stmt prepare(std::string_view sql);
  std::int64_t lastInsertId() const;
  [[noreturn]] void fail(std::string_view what) const;
  // A write that changes nothing (user_version rewritten in a transaction), so that a file or
  // directory the process cannot write fails now with a clear DbError instead of at the first
  // real write. Also refuses a connection SQLite opened read-only.
  void probeWrite();
  // Before opening: a DbError naming the culprit if the file (when it exists) or its directory
  // cannot be written (permissions or a read-only file system; root is not exempt from the
  // latter). SQLite would otherwise fail later, and obscurely, in WAL mode.
  static void checkWritable(const std::string& path);

  // BEGIN IMMEDIATE … COMMIT; rolls back if destroyed without commit().
  class Tx {
   public:
    explicit Tx(Db& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }
    ~Tx() {
      if (!done_) {
        try {
          db_.exec("ROLLBACK");
        } catch (...) {
        }
      }
    }
    void commit() {
      db_.exec("COMMIT");
      done_ = true;
    }
    Tx(const Tx&) = delete;
    Tx& operator=(const Tx&) = delete;

   private:
    Db& db_;
    bool done_ = false;
  };

 private:
  sqlite3* db_ = nullptr;
  std::unordered_map<std::string, sqlite3_stmt*> cache_;
};

}  // namespace ghostball::server
