// The cost of the commit chain: commitStep and open() of a closed session, on a schema-2
// file (chained) and on the same file in the schema-1 layout (no chain).
//   build/ci/bin/starbench_bench --benchmark_filter=Session
#include "core/session/session_store.h"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <sqlite3.h>
#include <stdlib.h>
#include <string>

namespace {

using namespace starbench;

constexpr int kCapturesPerStep = 20;
constexpr int kStepsPerBatch = 200;
constexpr int kClosedSteps = 2000;

SessionHeader benchHeader()
{
    SessionHeader h;
    h.identity.operator_name = "bench";
    h.procedure = "te-single";
    return h;
}

StepRecords benchStep(int index)
{
    StepRecords s;
    s.outcome.step_index = index;
    for (int k = 0; k < kCapturesPerStep; ++k) {
        CaptureRecord c;
        c.step_index = index;
        c.capture_index = k;
        c.timestamp_s = index + 0.01 * k;
        c.x_px = 512.0 + 1e-3 * k;
        c.y_px = 384.0 - 1e-3 * k;
        c.truth = CaptureTruthRecord{512.0, 384.0, 1.0, 2.0};
        s.captures.push_back(c);
    }
    s.events.push_back({1.0 * index, "2025-06-01T08:00:00Z", EventLevel::Info, "step done"});
    return s;
}

std::string freshDir()
{
    std::string pattern = (std::filesystem::temp_directory_path() / "starbench-bench-XXXXXX").string();
    return mkdtemp(pattern.data()) != nullptr ? pattern : std::string();
}

// The schema-1 layout of a file: no chain table, no chain guards, version 1.
void toVersion1(const std::string &path)
{
    sqlite3 *db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db,
                 "DROP TRIGGER chain_closed_insert; DROP TRIGGER chain_append_only_update; DROP TRIGGER "
                 "chain_append_only_delete; DROP TABLE chain; DROP TRIGGER meta_fixed_update; UPDATE meta SET "
                 "value = '1' WHERE key = 'schema_version'; CREATE TRIGGER meta_fixed_update BEFORE UPDATE ON "
                 "meta BEGIN SELECT RAISE(ABORT, 'meta is fixed once written'); END; PRAGMA user_version = 1;",
                 nullptr, nullptr, nullptr);
    sqlite3_close(db);
    std::filesystem::remove(path + "-head");
}

// state.range(0): 2 = chained (schema 2), 1 = schema-1 layout.
void BM_SessionCommitStep(benchmark::State &state)
{
    const std::string dir = freshDir();
    auto storage = makeSqliteSessionStorage();
    int batch = 0;
    for (auto _ : state) {
        state.PauseTiming();
        const std::string path = dir + "/s" + std::to_string(batch++) + ".starbench";
        storage->create(path, benchHeader()).reset();
        if (state.range(0) == 1)
            toVersion1(path);
        auto session = storage->open(path, SessionOpenMode::Resume);
        state.ResumeTiming();
        for (int step = 0; step < kStepsPerBatch; ++step)
            session->commitStep(benchStep(step));
    }
    state.SetItemsProcessed(state.iterations() * kStepsPerBatch);
    std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionCommitStep)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_SessionOpenClosed(benchmark::State &state)
{
    const std::string dir = freshDir();
    const std::string path = dir + "/closed.starbench";
    auto storage = makeSqliteSessionStorage();
    {
        auto session = storage->create(path, benchHeader());
        for (int step = 0; step < kClosedSteps; ++step)
            session->commitStep(benchStep(step));
        session->close();
    }
    if (state.range(0) == 1)
        toVersion1(path);
    for (auto _ : state) {
        auto session = storage->open(path, SessionOpenMode::ReadOnly);
        if (!session->integrity().verified)
            state.SkipWithError(session->integrity().problem.c_str());
    }
    std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionOpenClosed)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

} // namespace
