#include "postgres_cluster.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>

namespace dojo::cli_test {
namespace {

const std::filesystem::path kBin = "/usr/lib/postgresql/15/bin";

// A port the kernel has just handed out on 127.0.0.1 (free now; the server takes it right after).
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  ::close(fd);
  return port;
}

// A command line run as the server's user: runuser -u postgres as root, else as we are.
int run(const std::string& command) {
  const std::string prefix = ::geteuid() == 0 ? "runuser -u postgres -- " : "";
  return std::system((prefix + command + " >/dev/null 2>&1").c_str());
}

}  // namespace

bool optunaAvailable() { return std::system("/usr/bin/python3 -c 'import optuna, psycopg2' >/dev/null 2>&1") == 0; }

std::unique_ptr<PostgresCluster> PostgresCluster::start(std::string& whyNot) {
  std::error_code error;
  if (!std::filesystem::exists(kBin / "initdb", error) || !std::filesystem::exists(kBin / "pg_ctl", error)) {
    whyNot = "PostgreSQL 15 binaries not found in " + kBin.string() + " (apt-get install postgresql)";
    return nullptr;
  }
  std::unique_ptr<PostgresCluster> cluster(new PostgresCluster());
  char pattern[] = "/tmp/robodojo-pg-XXXXXX";
  if (!::mkdtemp(pattern)) {
    whyNot = "cannot create a temporary folder";
    return nullptr;
  }
  cluster->m_dir = pattern;
  if (::geteuid() == 0) std::system(("chown postgres '" + cluster->m_dir.string() + "'").c_str());
  cluster->m_port = freePort();
  const std::string dir = cluster->m_dir.string();
  if (run(kBin.string() + "/initdb -D '" + dir + "/data' -U dojo --auth=trust -E UTF8 --no-sync") != 0) {
    whyNot = "initdb failed in " + dir;
    return nullptr;
  }
  if (!cluster->restart()) {
    whyNot = "pg_ctl start failed in " + dir;
    return nullptr;
  }
  return cluster;
}

PostgresCluster::~PostgresCluster() {
  stop();
  std::error_code error;
  std::filesystem::remove_all(m_dir, error);
}

bool PostgresCluster::createDatabase(const std::string& name) const {
  return run(kBin.string() + "/createdb -h 127.0.0.1 -p " + std::to_string(m_port) + " -U dojo " + name) == 0;
}

std::string PostgresCluster::url(const std::string& database) const {
  return "postgresql://dojo@127.0.0.1:" + std::to_string(m_port) + "/" + database;
}

void PostgresCluster::stop() const {
  run(kBin.string() + "/pg_ctl -D '" + m_dir.string() + "/data' -m immediate -w stop");
}

bool PostgresCluster::restart() const {
  const std::string dir = m_dir.string();
  return run(kBin.string() + "/pg_ctl -D '" + dir + "/data' -l '" + dir + "/server.log' -w -o \"-p " +
             std::to_string(m_port) + " -k '" + dir + "' -c listen_addresses=127.0.0.1 -c fsync=off\" start") == 0;
}

}  // namespace dojo::cli_test
