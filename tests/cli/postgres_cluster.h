#pragma once
// A throw-away PostgreSQL 15 cluster for tests: initdb + pg_ctl from /usr/lib/postgresql/15/bin in
// a temporary folder on a free local port, stopped and removed at scope exit. As root (PostgreSQL
// refuses to run as root) the server runs as the `postgres` user through runuser.

#include <filesystem>
#include <memory>
#include <string>

namespace dojo::cli_test {

class PostgresCluster {
 public:
  /// Starts a cluster; nullptr with `whyNot` set when the binaries are missing or it cannot start.
  static std::unique_ptr<PostgresCluster> start(std::string& whyNot);
  ~PostgresCluster();
  PostgresCluster(const PostgresCluster&) = delete;
  PostgresCluster& operator=(const PostgresCluster&) = delete;

  /// Creates an empty database; true on success.
  bool createDatabase(const std::string& name) const;
  /// postgresql://dojo@127.0.0.1:<port>/<database>.
  std::string url(const std::string& database) const;
  /// Stops the server at once (as a lost database looks to its clients); start() is not repeated.
  void stop() const;
  /// Starts the stopped server again on the same port.
  bool restart() const;

 private:
  PostgresCluster() = default;
  std::filesystem::path m_dir;
  int m_port = 0;
};

/// The project's Python (/usr/bin/python3) can import optuna and psycopg2.
bool optunaAvailable();

}  // namespace dojo::cli_test
