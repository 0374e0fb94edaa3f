// The throwaway PostgreSQL cluster of the server-library tests
// (tests/e2e/pg_cluster.sh, started by a CTest fixture): $MS_PG_DIR holds
// its superuser URI (uri), loopback URI (tcp_uri) and binaries (bin), or
// `skip` with the reason no server runs.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "motion/library.h"

namespace ms::test {

inline std::string pgFile(const std::string& name) {
  const char* d = std::getenv("MS_PG_DIR");
  if (!d || !*d) return "";
  std::ifstream f(std::string(d) + "/" + name);
  std::string line;
  std::getline(f, line);
  return line;
}

// Why no server is there ("" when there is one).
inline std::string pgSkipReason() {
  if (auto probe = Library::open("postgresql://127.0.0.1:1/x", LibraryMode::readOnly);
      !probe && probe.error().message.find("built without PostgreSQL") != std::string::npos)
    return probe.error().message;
  const char* d = std::getenv("MS_PG_DIR");
  if (!d || !*d) return "MS_PG_DIR is not set (run through ctest: the pg_cluster fixture starts a server)";
  if (auto s = pgFile("skip"); !s.empty()) return s;
  if (pgFile("uri").empty()) return std::string("no PostgreSQL test cluster at ") + d;
  return "";
}

#define MS_REQUIRE_PG_SERVER() \
  if (auto why = ::ms::test::pgSkipReason(); !why.empty()) GTEST_SKIP() << "no PostgreSQL server for this test: " << why

// Runs SQL as the superuser on database `db` (psql); its output, or nullopt on failure.
inline std::optional<std::string> psql(const std::string& sql, const std::string& db = "motionsketch") {
  std::string uri = pgFile("uri");
  if (size_t p = uri.find("/motionsketch?"); p != std::string::npos) uri.replace(p, 14, "/" + db + "?");
  const std::string bin = pgFile("bin");
  std::string cmd = (bin.empty() ? std::string("psql") : bin + "/psql") + " -X -At -v ON_ERROR_STOP=1 '" + uri +
                    "' -c \"" + sql + "\" 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  if (pclose(p) != 0) {
    ADD_FAILURE() << "psql failed: " << sql << "\n" << out;
    return std::nullopt;
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// A new empty database (dropped first if an earlier run left it); its superuser URI over the socket.
inline std::string freshPgDatabase(const std::string& name) {
  psql("DROP DATABASE IF EXISTS " + name + " WITH (FORCE)", "postgres");
  psql("CREATE DATABASE " + name, "postgres");
  std::string uri = pgFile("uri");
  if (size_t p = uri.find("/motionsketch?"); p != std::string::npos) uri.replace(p, 14, "/" + name + "?");
  return uri;
}

// The same database over loopback as `user:password` (scram-sha-256 there).
inline std::string pgTcpUri(const std::string& db, const std::string& user, const std::string& password) {
  std::string uri = pgFile("tcp_uri");  // postgresql://127.0.0.1:PORT/motionsketch
  uri.replace(uri.find("://") + 3, 0, user + ":" + password + "@");
  uri.replace(uri.rfind("/motionsketch"), std::string::npos, "/" + db);
  return uri;
}

}  // namespace ms::test
