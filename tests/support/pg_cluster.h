#pragma once

// A throw-away PostgreSQL 15 cluster for one test program: initdb into a temporary folder,
// pg_ctl start on a unix socket in that folder (or a free loopback port), stopped and
// removed at the end. As root (CI), the server runs as the `postgres` user, which
// PostgreSQL requires. Nothing depends on a server started by hand.
#include <arpa/inet.h>
#include <cstdlib>
#include <filesystem>
#include <netinet/in.h>
#include <pwd.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <unistd.h>

namespace starbench::testing_support {

class PgCluster {
public:
    static constexpr const char *kBin = "/usr/lib/postgresql/15/bin";

    // Empty when a cluster can be started here; else why not (for GTEST_SKIP).
    static std::string unavailable()
    {
        namespace fs = std::filesystem;
        if (!fs::exists(std::string(kBin) + "/initdb") || !fs::exists(std::string(kBin) + "/pg_ctl"))
            return std::string("PostgreSQL 15 is not installed (no ") + kBin +
                   "/initdb; installer/setup-deps.sh installs postgresql-15)";
        if (geteuid() == 0 && getpwnam("postgres") == nullptr)
            return "running as root and there is no postgres user to run the server as";
        return {};
    }

    // `tcp`: listen on a free loopback port as well (the benchmarks' "loopback").
    // `durable`: fsync on, as a lab's server. `tls`: TLS on the TCP port, with a server
    // certificate for "localhost" signed by a CA of the cluster's own (caFile()).
    explicit PgCluster(bool tcp = false, bool durable = false, bool tls = false)
    {
        namespace fs = std::filesystem;
        std::string pattern = (fs::temp_directory_path() / "starbench-pg-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr)
            throw std::runtime_error("mkdtemp failed");
        dir_ = pattern;
        if (geteuid() == 0) {
            const passwd *pw = getpwnam("postgres");
            if (pw == nullptr || chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0)
                throw std::runtime_error("cannot give " + dir_ + " to the postgres user");
        }
        port_ = tcp ? freePort() : 5432;
        tcp_ = tcp;
        run(std::string(kBin) + "/initdb -D " + dir_ + "/data -A trust -U postgres -E UTF8 --no-sync > " +
            dir_ + "/initdb.log 2>&1");
        std::string options = "-k " + dir_ + " -p " + std::to_string(port_) +
                              " -c listen_addresses=" + (tcp ? "127.0.0.1" : "''") + " -c max_connections=40";
        if (!durable)
            options += " -c fsync=off -c full_page_writes=off";
        if (tls) {
            const std::string d = dir_ + "/tls";
            const std::string owner = geteuid() == 0 ? " && chown -R postgres:postgres " + d : std::string();
            runHere("mkdir -p " + d + " && cd " + d +
                    " && openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=starbench-test-ca "
                    "-keyout ca.key"
                    " -out ca.crt > /dev/null 2>&1"
                    " && openssl req -newkey rsa:2048 -nodes -subj /CN=localhost -keyout server.key -out "
                    "server.csr"
                    " > /dev/null 2>&1"
                    " && printf 'subjectAltName=DNS:localhost' > san.ext"
                    " && openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 2"
                    " -extfile san.ext -out server.crt > /dev/null 2>&1 && chmod 600 server.key" +
                    owner);
            options +=
                " -c ssl=on -c ssl_cert_file=" + d + "/server.crt -c ssl_key_file=" + d + "/server.key";
        }
        options_ = options;
        start();
    }
    ~PgCluster()
    {
        std::system((asPostgres() + std::string(kBin) + "/pg_ctl -D " + dir_ +
                     "/data -m immediate stop > /dev/null 2>&1")
                        .c_str());
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
    }
    PgCluster(const PgCluster &) = delete;
    PgCluster &operator=(const PgCluster &) = delete;

    void start()
    {
        run(std::string(kBin) + "/pg_ctl -D " + dir_ + "/data -l " + dir_ + "/server.log -w -t 60 -o \"" +
            options_ + "\" start > /dev/null");
    }
    // As a crash or a pulled plug would: no shutdown, open transactions lost.
    void stopImmediately()
    {
        run(std::string(kBin) + "/pg_ctl -D " + dir_ + "/data -m immediate -w stop > /dev/null");
    }

    // A libpq connection string to `database` as `user`, over the socket (or TCP).
    std::string conninfo(const std::string &database = "postgres", const std::string &user = "postgres") const
    {
        return "host=" + (tcp_ ? std::string("127.0.0.1") : dir_) + " port=" + std::to_string(port_) +
               " dbname=" + database + " user=" + user + " connect_timeout=10";
    }
    const std::string &dir() const { return dir_; }
    std::string caFile() const { return dir_ + "/tls/ca.crt"; }
    int port() const { return port_; }

private:
    static std::string asPostgres() { return geteuid() == 0 ? "runuser -u postgres -- " : ""; }
    void run(const std::string &command) const
    {
        const std::string full = asPostgres() + command;
        if (std::system(full.c_str()) != 0)
            throw std::runtime_error("failed: " + full + " (see " + dir_ + ")");
    }
    // As this process's user (the server's files are then given to postgres).
    void runHere(const std::string &command) const
    {
        if (std::system(command.c_str()) != 0)
            throw std::runtime_error("failed: " + command);
    }
    static int freePort()
    {
        const int fd = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        socklen_t size = sizeof a;
        if (bind(fd, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0 ||
            getsockname(fd, reinterpret_cast<sockaddr *>(&a), &size) != 0) {
            close(fd);
            throw std::runtime_error("no free loopback port");
        }
        const int port = ntohs(a.sin_port);
        close(fd);
        return port;
    }

    std::string dir_;
    std::string options_;
    int port_ = 5432;
    bool tcp_ = false;
};

} // namespace starbench::testing_support
