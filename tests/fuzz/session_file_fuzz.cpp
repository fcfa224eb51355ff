// Session files (core/session SessionStorage::open): the input is written to a temporary
// .starbench file and opened read-only, then everything in it is read. The refusal is
// SessionError ("not a session, truncated, newer schema, cannot be read").
#include "fuzz_support.h"

#include "core/session/session_store.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::unique_ptr<starbench::SessionStorage> storage = starbench::makeSqliteSessionStorage();
    const starbench::fuzz::TempDir dir;
    const std::filesystem::path file = dir.write("fuzz.starbench", data, size);
    try {
        const std::unique_ptr<starbench::Session> session = storage->open(file.string(), starbench::SessionOpenMode::ReadOnly);
        (void)session->schemaVersion();
        (void)session->header();
        (void)session->planJson();
        (void)session->integrity();
        for (const starbench::StepOutcome &step : session->steps())
            (void)session->captures(step.step_index);
        (void)session->committedStepIndices();
        (void)session->allCaptures();
        session->forEachStepCentroids([](int, std::span<const starbench::CaptureCentroid>) {});
        (void)session->attitudes();
        (void)session->environment();
        (void)session->events();
        (void)session->analyses();
    } catch (const starbench::SessionError &) {
    }
    return 0;
}
