// A thin RAII layer over SQLite's C API (Debian's libsqlite3) for `gaitkin batch`: a database
// connection and prepared statements, every failure an IoError naming the database and
// SQLite's message. NaN binds as NULL, and NULL reads back as NaN.
#pragma once

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "gaitkin/error.hpp"

namespace gaitkin::cli {

class SqliteStatement {
 public:
  SqliteStatement() = default;
  SqliteStatement(sqlite3* db, const std::string& sql, const std::string& path) : path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw IoError(path_, std::string("SQLite: ") + sqlite3_errmsg(db) + " (in: " + sql + ")");
  }
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  SqliteStatement(SqliteStatement&& o) noexcept { *this = std::move(o); }
  SqliteStatement& operator=(SqliteStatement&& o) noexcept {
    std::swap(stmt_, o.stmt_);
    std::swap(path_, o.path_);
    return *this;
  }
  ~SqliteStatement() { sqlite3_finalize(stmt_); }

  /// Binds parameter `i` (1-based); NaN and infinities as NULL.
  SqliteStatement& bind(int i, double v) {
    return check(std::isfinite(v) ? sqlite3_bind_double(stmt_, i, v) : sqlite3_bind_null(stmt_, i));
  }
  SqliteStatement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  SqliteStatement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  SqliteStatement& bind(int i, std::size_t v) { return bind(i, static_cast<std::int64_t>(v)); }
  SqliteStatement& bind(int i, const std::string& v) {
    return check(
        sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  /// Binds text that stays valid until the statement runs (no copy: a string literal, or a
  /// string that outlives the step).
  SqliteStatement& bind_static(int i, const std::string& v) {
    return check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_STATIC));
  }
  SqliteStatement& bind(int i, const char* v) { return bind(i, std::string(v)); }
  SqliteStatement& bind_null(int i) { return check(sqlite3_bind_null(stmt_, i)); }

  /// Runs one step: true while a row is there to read.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw IoError(path_, std::string("SQLite: ") + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
  }
  /// Runs to completion and resets for the next bindings.
  void run() {
    while (step()) {
    }
    reset();
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  std::string text(int col) const {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  bool is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  double real(int col) const {
    return sqlite3_column_type(stmt_, col) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                          : sqlite3_column_double(stmt_, col);
  }

 private:
  SqliteStatement& check(int rc) {
    if (rc != SQLITE_OK)
      throw IoError(path_, std::string("SQLite: ") + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
    return *this;
  }
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

class SqliteDatabase {
 public:
  /// Opens (creating when `create`) the database file `path`. The connection is for one thread
  /// (SQLITE_OPEN_NOMUTEX: no lock around every call).
  SqliteDatabase(const std::string& path, bool create) : path_(path) {
    const int flags =
        SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX | (create ? SQLITE_OPEN_CREATE : 0);
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "cannot allocate";
      sqlite3_close(db_);
      db_ = nullptr;
      throw IoError(path, "cannot open the database: " + why);
    }
    sqlite3_busy_timeout(db_, 10000);
  }
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;
  ~SqliteDatabase() { sqlite3_close(db_); }

  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string why = err ? err : sqlite3_errmsg(db_);
      sqlite3_free(err);
      throw IoError(path_, "SQLite: " + why);
    }
  }
  SqliteStatement prepare(const std::string& sql) { return SqliteStatement(db_, sql, path_); }
  std::int64_t last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
  const std::string& path() const { return path_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace gaitkin::cli
