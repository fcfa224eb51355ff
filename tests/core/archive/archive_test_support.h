#pragma once

#include "core/archive/archive_connection.h"
#include "core/archive/archive_schema.h"
#include "core/session/session_test_support.h"
#include "support/pg_cluster.h"

#include <atomic>
#include <memory>
#include <string>

namespace starbench::archive_testing {

using testing_support::PgCluster;

// The program's one cluster, started when the first test needs it.
inline PgCluster &cluster()
{
    static PgCluster instance;
    return instance;
}

// A result JSON with the given figures (quantity, value) and one check.
inline std::string resultJson(const std::vector<std::pair<std::string, double>> &figures, bool pass = true)
{
    std::string json = R"({"schema":"starbench.result","version":4,"figures":[)";
    for (std::size_t i = 0; i < figures.size(); ++i)
        json += (i ? "," : "") + std::string(R"({"quantity":")") + figures[i].first + R"(","value_arcsec":)" +
                std::to_string(figures[i].second) +
                R"(,"sigma_level":"1sigma","interval_arcsec":{"lower":0.5,"upper":9.5,"level":0.95}})";
    json +=
        R"(],"checks":[{"quantity":"lsfe.x","value_arcsec":1,"limit_arcsec":3,"sigma_level":"3sigma","pass":)" +
        std::string(pass ? "true" : "false") + "}]}";
    return json;
}

// Each test: a database of its own in the shared cluster, migrated, and a folder.
class ArchiveTest : public session_testing::SessionTest {
protected:
    void SetUp() override
    {
        const std::string why = PgCluster::unavailable();
        if (!why.empty())
            GTEST_SKIP() << why;
        SessionTest::SetUp();
        static std::atomic<int> counter{0};
        database_ = "archive_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
        archive::Connection admin(archive::ArchiveTarget{cluster().conninfo()});
        admin.exec("CREATE DATABASE " + database_, "creating the test database");
        archive::Connection owner(target());
        archive::migrate(owner);
    }
    archive::ArchiveTarget target(const std::string &user = "postgres") const
    {
        return {cluster().conninfo(database_, user)};
    }
    std::unique_ptr<archive::Connection> connect(const std::string &user = "postgres") const
    {
        return std::make_unique<archive::Connection>(target(user));
    }
    std::int64_t count(const std::string &sql) { return connect()->exec(sql, "counting").integer(0, 0); }

    // A closed session file: `steps` steps of `captures` captures (and 2 attitude samples),
    // with one analysis whose lsfe.x is `lsfe_x`.
    std::string recordSession(const std::string &name, const SessionHeader &header, int steps, int captures,
                              double lsfe_x = 1.0, int first_step = 0)
    {
        const std::string path = pathOf(name);
        auto session = storage_->create(path, header);
        for (int s = first_step; s < first_step + steps; ++s) {
            StepRecords step = session_testing::sampleStep(s, captures, 2);
            if (!step.captures.empty()) { // a window image, the simulator's truth, a lost centroid
                CaptureRecord &c = step.captures.front();
                c.window_x = 10, c.window_y = 20, c.window_width = 2, c.window_height = 2;
                c.window_pixels = {1, 2, 65535, 0};
                c.truth = CaptureTruthRecord{512.25, 384.5, -0.0, 1e-300};
                step.captures.back().x_px = std::numeric_limits<double>::quiet_NaN();
                step.captures.back().flags = kCaptureLost;
            }
            step.environment.push_back({100.0 * s, 21.5 + 1e-9 * s, 45.0, 1013.25, 20.125, true});
            step.events.push_back(
                {100.0 * s + 1, "2025-06-01T08:00:00Z", EventLevel::Warning, "step \\ back-slash"});
            session->commitStep(step);
        }
        session->appendEvents(
            {EventRecord{1.5, "2025-06-01T08:10:00Z", EventLevel::Info, "between steps\ttab\nline"}});
        session->appendEnvironment({EnvironmentRecord{2.5, 22.0, 40.0, 1000.0, 21.0, false}});
        session->close();
        session->addAnalysis(AnalysisRecord{0, header.procedure, R"({"o":"1"})",
                                            resultJson({{"lsfe.x", lsfe_x}, {"lsfe.y", 2 * lsfe_x}}), "0.9.0",
                                            "2025-06-02T00:00:00Z"});
        return path;
    }

    std::string database_;
};

} // namespace starbench::archive_testing
