#include "app/cli/recorded_run.h"

#include "app/cli/session_header.h"

namespace starbench::app {

RecordedRun openRecordedRun(SessionStorage &storage, const std::string &path)
{
    RecordedRun recorded;
    recorded.session = storage.open(path, SessionOpenMode::Resume);
    const SessionHeader &header = recorded.session->header();
    recorded.plan = planFromJson(recorded.session->planJson());
    recorded.choice = benchChoiceFromJson(header.bench_json);
    recorded.run_options = runOptionsFromJson(header.run_options_json);
    return recorded;
}

RunOptions resumedRunOptions(const RecordedRun &recorded, const hal::Bench &bench)
{
    RunOptions options = recorded.run_options;
    options.replay_committed_steps = bench.deterministic;
    return options;
}

} // namespace starbench::app
