#pragma once

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/unit_specification.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "core/session/session_records.h"
#include "core/session/session_store.h"
#include "hal/api/bench.h"

#include <QString>
#include <QStringList>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QSettings;

namespace starbench::ui {

class OperatorSession;

// An interrupted run opened to be continued: its session (opened to resume), the recorded
// plan and run options, and a fresh bench of the header's description.
struct ResumableRun {
    std::unique_ptr<Session> session;
    Plan plan;
    RunOptions run_options;
    std::optional<hal::Bench> bench;
};

// What a test wizard needs from the application: the bench it checks, aligns and runs on,
// the bench's description for the session header, where sessions go, and the defaults of
// the run. The application builds it (ui cannot see the composition root).
struct WizardContext {
    explicit WizardContext(hal::Bench &bench_) : bench(bench_) {}

    hal::Bench &bench;
    PlanInstrument instrument;        // the planner's view of `bench` (detector, limits, timings)
    std::string bench_json;           // the header's bench description, as `starbench run` writes it
    // The lab folder: new sessions go to {sessions_folder}/{model}/{serial}/{procedure}-{utc}
    // (UnitFolders), their reports beside them unless `reports_folder` is set.
    QString sessions_folder;
    QString reports_folder;           // reports are proposed here; empty: beside the session
    // Where the wizard remembers the operator, the model and the last parameters
    // (WizardMemory, in the workstation's settings); null: it remembers nothing.
    QSettings *memory = nullptr;
    // Who is signed in at the workstation; when set, a test records that operator (the
    // name in the header, the role as the session's sign-in event) and will not start
    // while nobody is signed in. Null: the operator is typed on the conditions page.
    OperatorSession *operator_session = nullptr;
    std::uint64_t seed = 1;           // the plan's seed (and the simulated bench's)
    RunOptions run_options;           // lab limits and policies of the runner
    SpecificationLimits limits;       // pass/fail limits of the figures (3 sigma, arcsec)
    // Optional: the unit model's specification file (app/unit_specifications.h), whose
    // limits judge a run where `limits` sets none for a quantity; may throw
    // std::invalid_argument naming a broken or ambiguous file.
    std::function<std::optional<UnitSpecification>(const std::string &uut_model)> specification_for_model;
    // The bench check refuses a sensor's link whose bad or dropped frames exceed this share
    // of its frames (0.01: 1 %; the workstation setting "bench/max_link_loss_pct").
    double max_link_loss_share = 0.01;
    std::string software_version;     // stored with the identity and every analysis
    // Optional, for a deterministic bench (simulated, virtual clock): builds a fresh bench
    // for the run, as `starbench run` would open it, so that the bench check and the
    // alignment do not change what the run records: the session then equals the command
    // line's with the same seed, and `starbench run --resume` can replay it. When empty the
    // run uses `bench`.
    std::function<hal::Bench()> open_run_bench;
    // Optional: opens an OPEN session to continue it with the checks of `starbench run
    // --resume` (app::openRecordedRun: closed, in use or damaged refused; the header's plan,
    // bench and run options; the bench opened on the virtual clock; a table fault a person
    // must clear refused). Throws std::exception saying why not. Empty: no resuming here.
    std::function<ResumableRun(const QString &session_path)> open_resumable;
    // Optional: called on the UI thread with the session's path when the run has closed it,
    // and again when a result is saved into it; the application queues it for the lab
    // archive (docs/ARCHIVE.md). Must not throw.
    std::function<void(const QString &session_path)> queue_for_archive;
    // Optional: the bench's equipment named by archive registry entry (NAME:SERIAL), resolved
    // as `starbench run --registered-equipment` resolves it: the items with their due dates,
    // and in `events` one event text per item naming its certificate. Throws
    // std::invalid_argument naming an entry that is malformed or not in the registry, or an
    // archive that cannot be read. Empty: the wizard takes no registry entries.
    std::function<std::vector<CalibratedEquipment>(const QStringList &entries, std::vector<std::string> &events)>
        registered_equipment;
    // Optional: the items past their calibration due date today (the command line's bench check).
    std::function<std::vector<CalibratedEquipment>(const std::vector<CalibratedEquipment> &items)> expired_equipment;
};

} // namespace starbench::ui
