// Internal to ms_motion: a thin libpq connection for the PostgreSQL store
// (motion/library_pg.h): connect with timeouts, statements with text or
// binary parameters, results streamed row by row, errors classified.
#pragma once

#include <libpq-fe.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"

namespace ms::pg {

// A statement parameter: text (numbers as text) or binary (bytea).
struct Param {
  std::string value;
  bool binary = false;
  static Param text(std::string v) { return {std::move(v), false}; }
  static Param integer(long long v) { return {std::to_string(v), false}; }
  static Param real(double v);  // exact (17 significant digits)
  static Param bytes(const void* p, size_t n) { return {std::string(static_cast<const char*>(p), n), true}; }
};

// One field of a binary-format result row.
struct Field {
  const char* data = nullptr;
  int size = 0;
  bool null = true;
  std::int64_t i64() const;  // int8 column
  double f64() const;        // float8 column
  std::string str() const { return null ? std::string() : std::string(data, size_t(size)); }
};

enum class Failure { none, unreachable, timeout, busy, denied, other };

class Connection {
 public:
  // Connects to `uri` (a libpq connection URI; `where` = its printable form for messages).
  static Expected<std::unique_ptr<Connection>> connect(const std::string& uri, const std::string& where);
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  ~Connection();

  // Runs a statement; rows of a query in text format into `rows` when given.
  bool exec(const std::string& sql, const std::vector<Param>& params = {},
            std::vector<std::vector<std::string>>* rows = nullptr);
  // Runs one statement once per parameter set, pipelined (libpq pipeline mode:
  // one round trip for all); false at the first that fails.
  bool execMany(const std::string& sql, const std::vector<std::vector<Param>>& paramSets);
  // Runs a query with binary results, one call per row (libpq single-row mode: the result is never held whole).
  bool stream(const std::string& sql, const std::vector<Param>& params,
              const std::function<void(const std::vector<Field>&)>& row);
  // The first column of the first row in text, or nullopt (no row, or an error: see failure()).
  std::optional<std::string> value(const std::string& sql, const std::vector<Param>& params = {});

  // The last error: its class and a message without any password.
  Failure failure() const { return failure_; }
  const std::string& message() const { return message_; }
  Error error(const std::string& what) const;
  const std::string& where() const { return where_; }

 private:
  explicit Connection(PGconn* c, std::string where) : c_(c), where_(std::move(where)) {}
  bool check(PGresult* r);
  PGconn* c_ = nullptr;
  std::string where_;
  Failure failure_ = Failure::none;
  std::string message_;
};

}  // namespace ms::pg
