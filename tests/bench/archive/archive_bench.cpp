// The archive's figures of merit on a throw-away PostgreSQL 15 over loopback TCP, durable
// (fsync on): the push of a whole session file by a bench's role, a figure's trend across 1 000 archived
// sessions and the reviewer's listing of them.
//   build/<preset>/bin/archive_bench SESSION.starbench   (e.g. starbench run acceptance --seed 3)
#include "core/archive/archive_connection.h"
#include "core/archive/archive_push.h"
#include "core/archive/archive_read.h"
#include "core/archive/archive_schema.h"
#include "support/pg_cluster.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace starbench;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void printTimes(const char *what, std::vector<double> ms)
{
    std::sort(ms.begin(), ms.end());
    std::printf("%s: median %.2f ms, min %.2f, max %.2f (%zu runs)\n", what, ms[ms.size() / 2], ms.front(),
                ms.back(), ms.size());
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: archive_bench SESSION.starbench\n");
        return 2;
    }
    const std::string why = testing_support::PgCluster::unavailable();
    if (!why.empty()) {
        std::fprintf(stderr, "archive_bench: %s\n", why.c_str());
        return 2;
    }
    testing_support::PgCluster cluster(/*tcp=*/true, /*durable=*/true);
    archive::Connection admin(archive::ArchiveTarget{cluster.conninfo()});

    std::vector<double> push_ms;
    std::uint64_t rows = 0;
    for (int run = 0; run < 3; ++run) {
        const std::string db = "push_" + std::to_string(run);
        admin.exec("CREATE DATABASE " + db, "creating");
        {
            archive::Connection owner(archive::ArchiveTarget{cluster.conninfo(db)});
            archive::migrate(owner);
        }
        if (run == 0)
            admin.exec("CREATE ROLE bench1 LOGIN IN ROLE starbench_bench", "creating a bench's login");
        // As a bench pushes: under its grants and row-level security.
        archive::Connection c(archive::ArchiveTarget{cluster.conninfo(db, "bench1")});
        const auto start = Clock::now();
        const archive::PushResult r = archive::pushSession(c, argv[1]);
        push_ms.push_back(msSince(start));
        rows = r.rows;
        const auto again = Clock::now();
        archive::pushSession(c, argv[1]);
        std::printf(
            "push %d: %.0f ms (checks %.0f, copy %.0f, archive's digest %.0f, commit %.0f), %llu rows; "
            "the second push (a no-op): %.0f ms\n",
            run, push_ms.back(), r.check_ms, r.copy_ms, r.digest_ms, r.commit_ms,
            static_cast<unsigned long long>(rows), msSince(again));
    }
    printTimes("push of the whole session", push_ms);

    admin.exec("CREATE DATABASE many", "creating");
    archive::Connection c(archive::ArchiveTarget{cluster.conninfo("many")});
    archive::migrate(c);
    // 1 000 metadata-only sessions, each with one analysis of 12 figures.
    c.exec(R"sql(
INSERT INTO sessions (session_uuid, sha256, schema_version)
  SELECT gen_random_uuid(), repeat(lpad(to_hex(i), 4, '0'), 16), 3 FROM generate_series(1, 1000) AS i;
INSERT INTO header SELECT id, 1, 'op' || (id % 5), 'ST-16', 'SN-' || lpad(id::text, 4, '0'), '3.' || (id % 3),
  '0.9.0', '2026-01-01T00:00:00Z'::timestamptz + id * interval '1 hour', 'acceptance', '{}', '{}', '{}' FROM sessions;
INSERT INTO analyses (session_id, id, procedure, options_json, result_json, software_version, created_utc)
  SELECT id, 1, 'acceptance', '{}',
    '{"figures":[' || (SELECT string_agg('{"quantity":"' || q || '","value_arcsec":' || (1 + random())::text ||
      ',"interval_arcsec":{"lower":0.5,"upper":2.5}}', ',')
      FROM unnest(ARRAY['lsfe.x','lsfe.y','lsfe.total','hsfe.x','hsfe.y','te_single.x','te_single.y',
                        'te_static.x','te_static.y','bias.x','bias.y','lsfe_3sigma.x']) AS q) ||
    '],"checks":[{"quantity":"lsfe.x","value_arcsec":4,"limit_arcsec":6,"pass":true}]}',
    '0.9.0', '2026-01-02T00:00:00Z' FROM sessions;
ANALYZE;
)sql",
           "adding 1000 sessions");
    std::vector<double> trend_ms, list_ms;
    std::size_t points = 0, listed = 0;
    for (int run = 0; run < 21; ++run) {
        auto start = Clock::now();
        points = archive::trend(c, "lsfe.x").points.size();
        trend_ms.push_back(msSince(start));
        start = Clock::now();
        listed = archive::listSessions(c).size();
        list_ms.push_back(msSince(start));
    }
    std::printf("trend of lsfe.x: %zu points\n", points);
    printTimes("trend query across 1000 sessions", trend_ms);
    std::printf("listing: %zu sessions\n", listed);
    printTimes("listing of 1000 sessions", list_ms);
    return 0;
}
