#pragma once

#include "app/composition_root.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "core/session/session_store.h"

#include <memory>
#include <string>

namespace starbench::app {

// An interrupted run as its session recorded it, opened to be continued: what
// `starbench run --resume FILE` and the workstation's File > Resume both start from.
struct RecordedRun {
    std::unique_ptr<Session> session;  // opened with SessionOpenMode::Resume
    Plan plan;                         // the header's plan
    BenchChoice choice;                // the header's bench
    RunOptions run_options;            // the header's run options
};

// Opens `path` to resume it: the storage refuses a session that is closed, in use or
// damaged (SessionError naming it); the header's plan, bench and run options are read back
// (std::invalid_argument naming what cannot be). The unit's specification is the caller's
// to judge (by the header's model) before anything moves.
RecordedRun openRecordedRun(SessionStorage &storage, const std::string &path);

// The run options a resumed run goes on with on `bench`: the recorded ones, and on a
// deterministic (simulated) bench the committed steps driven again, which brings it to
// where the interrupted run was, so the resumed run ends as an uninterrupted one would.
RunOptions resumedRunOptions(const RecordedRun &recorded, const hal::Bench &bench);

} // namespace starbench::app
