// Sections: values; connect (timeouts, keepalives); statements; errors.
#include "motion/library_pg_conn.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "motion/library_schema.h"

namespace ms::pg {

// --- values ----------------------------------------------------------------

Param Param::real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return {buf, false};
}

namespace {
std::uint64_t bigEndian(const char* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

std::string trimmed(const char* s) {
  std::string m = s ? s : "";
  for (char& c : m)
    if (c == '\n' || c == '\t') c = ' ';
  while (!m.empty() && m.back() == ' ') m.pop_back();
  return m;
}
}  // namespace

std::int64_t Field::i64() const {
  if (null) return 0;
  if (size == 8) return std::int64_t(bigEndian(data, 8));
  if (size == 4) return std::int32_t(std::uint32_t(bigEndian(data, 4)));
  if (size == 2) return std::int16_t(std::uint16_t(bigEndian(data, 2)));
  return 0;
}

double Field::f64() const {
  if (null || size != 8) return 0;
  std::uint64_t bits = bigEndian(data, 8);
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}

// --- connect ---------------------------------------------------------------

Expected<std::unique_ptr<Connection>> Connection::connect(const std::string& uri, const std::string& where) {
  char* err = nullptr;
  PQconninfoOption* parsed = PQconninfoParse(uri.c_str(), &err);
  if (!parsed) {
    Error e{where, 0, "--db", "not a valid PostgreSQL connection URI (" + trimmed(err) + ")"};
    PQfreemem(err);
    return e;
  }
  std::map<std::string, std::string> given;
  for (auto* o = parsed; o->keyword; ++o)
    if (o->val) given[o->keyword] = o->val;
  PQconninfoFree(parsed);
  // Defaults where neither the URI nor the environment says: never wait for ever on a dead server.
  std::vector<std::pair<std::string, std::string>> kv = {{"dbname", uri}};
  auto dflt = [&](const char* key, const char* env, const char* value) {
    if (!given.count(key) && !(env && std::getenv(env))) kv.emplace_back(key, value);
  };
  dflt("connect_timeout", "PGCONNECT_TIMEOUT", "5");
  dflt("application_name", "PGAPPNAME", "motionsketch");
  dflt("keepalives_idle", nullptr, "10");
  dflt("keepalives_interval", nullptr, "5");
  dflt("keepalives_count", nullptr, "3");
  dflt("tcp_user_timeout", nullptr, "20000");
  std::vector<const char*> keys, values;
  for (auto& [k, v] : kv) keys.push_back(k.c_str()), values.push_back(v.c_str());
  keys.push_back(nullptr), values.push_back(nullptr);
  PGconn* c = PQconnectdbParams(keys.data(), values.data(), 1);
  if (!c) return Error{where, 0, "", std::string(kLibraryUnreachableMessage) + " (out of memory)"};
  if (PQstatus(c) != CONNECTION_OK) {
    std::string m = trimmed(PQerrorMessage(c));
    PQfinish(c);
    const bool auth = m.find("authentication failed") != std::string::npos || m.find("password") != std::string::npos ||
                      m.find("does not exist") != std::string::npos;
    if (auth) return Error{where, 0, "", "the library server refused the connection (" + m + ")"};
    return Error{where, 0, "", std::string(kLibraryUnreachableMessage) + " (" + m + ")"};
  }
  PQsetNoticeProcessor(
      c, [](void*, const char*) {}, nullptr);  // server notices are not the user's business
  std::unique_ptr<Connection> conn(new Connection(c, where));
  // A statement that runs too long (a server that stopped answering) ends in an error, not a hang.
  if (conn->value("SHOW statement_timeout").value_or("0") == "0") conn->exec("SET statement_timeout = '60s'");
  if (conn->value("SHOW lock_timeout").value_or("0") == "0") conn->exec("SET lock_timeout = '30s'");
  conn->exec("SET client_min_messages = warning");
  if (conn->failure() != Failure::none) return conn->error("cannot set up the session");
  return conn;
}

Connection::~Connection() {
  if (c_) PQfinish(c_);
}

// --- statements ------------------------------------------------------------

namespace {
struct Params {
  std::vector<const char*> values;
  std::vector<int> lengths, formats;
  explicit Params(const std::vector<Param>& ps) {
    for (const auto& p : ps) {
      values.push_back(p.value.data());
      lengths.push_back(int(p.value.size()));
      formats.push_back(p.binary ? 1 : 0);
    }
  }
};
}  // namespace

bool Connection::check(PGresult* r) {
  ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st == PGRES_COMMAND_OK || st == PGRES_TUPLES_OK || st == PGRES_SINGLE_TUPLE) return true;
  const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
  std::string code = state ? state : "";
  message_ = trimmed(r ? PQresultErrorMessage(r) : PQerrorMessage(c_));
  if (message_.empty()) message_ = trimmed(PQerrorMessage(c_));
  if (PQstatus(c_) == CONNECTION_BAD || code.rfind("08", 0) == 0 || code.rfind("57P", 0) == 0)
    failure_ = Failure::unreachable;
  else if (code == "57014")
    failure_ = Failure::timeout;
  else if (code == "55P03" || code == "40001" || code == "40P01")
    failure_ = Failure::busy;
  else if (code == "42501" || code == "25006")
    failure_ = Failure::denied;
  else
    failure_ = Failure::other;
  return false;
}

bool Connection::exec(const std::string& sql, const std::vector<Param>& params,
                      std::vector<std::vector<std::string>>* rows) {
  failure_ = Failure::none;
  Params p(params);
  PGresult* r = params.empty() ? PQexec(c_, sql.c_str())
                               : PQexecParams(c_, sql.c_str(), int(params.size()), nullptr, p.values.data(),
                                              p.lengths.data(), p.formats.data(), 0);
  bool ok = check(r);
  if (ok && rows) {
    const int n = PQntuples(r), m = PQnfields(r);
    for (int i = 0; i < n; ++i) {
      std::vector<std::string> row(m);
      for (int j = 0; j < m; ++j) row[j] = PQgetvalue(r, i, j);
      rows->push_back(std::move(row));
    }
  }
  PQclear(r);
  return ok;
}

bool Connection::execMany(const std::string& sql, const std::vector<std::vector<Param>>& paramSets) {
  failure_ = Failure::none;
  if (paramSets.empty()) return true;
  if (!PQenterPipelineMode(c_)) return check(nullptr);
  bool ok = true;
  for (const auto& ps : paramSets) {
    Params p(ps);
    if (!PQsendQueryParams(c_, sql.c_str(), int(ps.size()), nullptr, p.values.data(), p.lengths.data(),
                           p.formats.data(), 0)) {
      ok = check(nullptr);
      break;
    }
  }
  if (ok && !PQpipelineSync(c_)) ok = check(nullptr);
  // Every statement's result (then a null), up to the sync point; after an error the rest are "aborted".
  for (bool synced = !ok; !synced;) {
    PGresult* r = PQgetResult(c_);
    if (!r) {
      if (PQstatus(c_) == CONNECTION_BAD) ok = ok && check(nullptr), synced = true;
      continue;
    }
    const ExecStatusType st = PQresultStatus(r);
    if (st == PGRES_PIPELINE_SYNC) synced = true;
    else if (st != PGRES_PIPELINE_ABORTED && st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK && ok) ok = check(r);
    else if (st == PGRES_PIPELINE_ABORTED && ok) ok = false, failure_ = Failure::other, message_ = "pipeline aborted";
    PQclear(r);
  }
  PQexitPipelineMode(c_);
  return ok;
}

std::optional<std::string> Connection::value(const std::string& sql, const std::vector<Param>& params) {
  std::vector<std::vector<std::string>> rows;
  if (!exec(sql, params, &rows) || rows.empty() || rows[0].empty()) return std::nullopt;
  return rows[0][0];
}

bool Connection::stream(const std::string& sql, const std::vector<Param>& params,
                        const std::function<void(const std::vector<Field>&)>& row) {
  failure_ = Failure::none;
  Params p(params);
  if (!PQsendQueryParams(c_, sql.c_str(), int(params.size()), nullptr, p.values.data(), p.lengths.data(),
                         p.formats.data(), 1)) {
    check(nullptr);
    return false;
  }
  PQsetSingleRowMode(c_);
  bool ok = true;
  std::vector<Field> fields;
  while (PGresult* r = PQgetResult(c_)) {
    if (ok && !check(r)) ok = false;
    if (ok && PQresultStatus(r) == PGRES_SINGLE_TUPLE) {
      const int m = PQnfields(r);
      fields.assign(size_t(m), Field{});
      for (int j = 0; j < m; ++j) fields[j] = {PQgetvalue(r, 0, j), PQgetlength(r, 0, j), PQgetisnull(r, 0, j) != 0};
      row(fields);
    }
    PQclear(r);
  }
  if (ok && PQstatus(c_) == CONNECTION_BAD) ok = check(nullptr);
  return ok;
}

// --- errors ----------------------------------------------------------------

Error Connection::error(const std::string& what) const {
  switch (failure_) {
    case Failure::unreachable:
      return Error{where_, 0, "", std::string(kLibraryUnreachableMessage) + " (" + what + ": " + message_ + ")"};
    case Failure::timeout:
      return Error{where_, 0, "",
                   std::string(kLibraryUnreachableMessage) + " (" + what + ": no answer within the statement timeout)"};
    case Failure::busy:
      return Error{where_, 0, "",
                   std::string(kLibraryBusyMessage) + ": another program holds its write lock (" + what + ")"};
    default:
      return Error{where_, 0, "", what + ": " + message_};
  }
}

}  // namespace ms::pg
