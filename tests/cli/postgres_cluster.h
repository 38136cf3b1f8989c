#pragma once
// A throw-away PostgreSQL 15 cluster for tests: initdb + pg_ctl from /usr/lib/postgresql/15/bin in
// a temporary folder on a free local port, stopped and removed at scope exit. As root (PostgreSQL
// refuses to run as root) the server runs as the `postgres` user through runuser.

#include <gtest/gtest.h>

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

/// A fixture with one cluster per test suite (`Suite` is the derived fixture, so each suite gets
/// its own); its tests skip when Optuna or PostgreSQL is missing.
template <class Suite>
class PostgresClusterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { s_cluster = PostgresCluster::start(s_whyNot); }
  static void TearDownTestSuite() { s_cluster.reset(); }
  void SetUp() override {
    if (!optunaAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import optuna and psycopg2";
    if (!s_cluster) GTEST_SKIP() << s_whyNot;
  }
  inline static std::unique_ptr<PostgresCluster> s_cluster;
  inline static std::string s_whyNot;
};

}  // namespace dojo::cli_test
