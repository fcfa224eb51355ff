#pragma once

#include "core/campaign/campaign_analysis.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "core/session/session_store.h"
#include "hal/api/bench.h"

#include <optional>
#include <string>

namespace starbench {

// What a test run does once its bench is open, shared by `starbench run` and the
// workstation's test wizards so that both record the same session from the same inputs:
// plan -> dry run -> header -> devices -> (the runner) -> close -> analysis record.

struct PreparedRun {
    Plan plan;
    DryRunReport dry_run;
};

// buildPlan, then dryRun. Throws std::invalid_argument naming the parameter buildPlan refuses.
// A non-empty `bench_problem` (hal::Bench::measurement_problem) is a problem of the dry run:
// the plan is built and shown, but may not run.
PreparedRun prepareRun(const PlanParameters &parameters, const PlanInstrument &instrument,
                       const std::string &bench_problem = {});

// The header of a new session: the identity as given, the procedure's name, the bench as
// the application describes it (`bench_json`), the plan and the run options as JSON.
SessionHeader makeRunHeader(const SessionIdentity &identity, const Plan &plan, const std::string &bench_json,
                            const RunOptions &options);

// The bench's devices for a run of `plan`, with the table's motion profile set to the
// plan's (the dry run's durations assume it). Throws hal::DeviceFault when the table refuses it.
RunDevices prepareRunDevices(hal::Bench &bench, const Plan &plan);

// What a plan needs of the bench: the sensor's detector, field, exposure and attitude
// rate, where its star centroids come from (pixels, reported, none), the table's soft
// limits, and the star simulator's magnitude range: the bench file's statement when it has
// one, else the range the star simulator states, else none.
PlanInstrument planInstrumentOf(hal::Bench &bench);

// The analysis of a closed session as the command line stores it (default options, no
// options JSON), stamped with the software version and the time.
AnalysisRecord makeAnalysisRecord(const CampaignResult &result, const std::string &software_version,
                                  const std::string &created_utc);

// The turntable's fault that only a person may clear (an Operator-class fault, or one the
// device does not class), as "the turntable reports \"emergency stop\""; nothing when the
// table is not faulted or its fault is Transient. A table that cannot be asked: nothing
// (the run's own checks report it).
std::optional<std::string> faultForAPerson(const hal::Turntable &turntable);

} // namespace starbench
