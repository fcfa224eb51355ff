// Writes the seeds the fuzz targets' corpora take from StarBench's own writers:
//  - session_file/: a small closed session and a small open one, each with one step of
//    two captures (one with a window image), attitudes, environment, events, an analysis;
//  - plan_json/: small plans of each procedure (planToJson);
//  - run_options_json/: the default runner options (runOptionsToJson).
// Not a test; run by hand when a schema changes:  make_seeds tests/fuzz/corpus
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "core/session/session_store.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

starbench::StepRecords oneStep(int index)
{
    starbench::StepRecords step;
    step.outcome.step_index = index;
    step.outcome.reason = "settled";
    step.outcome.readback_rotation_deg = 1.5;
    step.outcome.started_s = 1.0;
    step.outcome.finished_s = 2.0;
    starbench::CaptureRecord with_window;
    with_window.step_index = index;
    with_window.capture_index = 0;
    with_window.x_px = 10.25;
    with_window.y_px = 11.5;
    with_window.truth = starbench::CaptureTruthRecord{10.2, 11.4, 1.5, 0.0};
    with_window.window_x = 8;
    with_window.window_y = 9;
    with_window.window_width = 3;
    with_window.window_height = 2;
    with_window.window_pixels = {1, 2, 3, 4, 5, 6};
    starbench::CaptureRecord lost;
    lost.step_index = index;
    lost.capture_index = 1;
    lost.x_px = std::nan("");
    lost.y_px = std::nan("");
    lost.flags = starbench::kCaptureLost;
    step.captures = {with_window, lost};
    starbench::AttitudeRecord attitude;
    attitude.step_index = index;
    attitude.star_count = 13;
    attitude.valid = true;
    attitude.true_q_wxyz = std::array<double, 4>{1.0, 0.0, 0.0, 0.0};
    step.attitudes = {attitude};
    step.environment = {{1.5, 21.0, 40.0, 1013.0, 22.0, true}};
    step.events = {{1.5, "2026-01-01T00:00:01Z", starbench::EventLevel::Warning, "a warning"}};
    return step;
}

void writeText(const std::filesystem::path &path, const std::string &text)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    std::printf("wrote %s (%zu bytes)\n", path.c_str(), text.size());
}

void writePlans(const std::filesystem::path &folder)
{
    starbench::PlanInstrument instrument;
    instrument.width_px = 256;
    instrument.height_px = 256;
    for (const starbench::Procedure procedure : {starbench::Procedure::TeStatic, starbench::Procedure::TeSingle,
                                                 starbench::Procedure::Hsfe, starbench::Procedure::Lsfe}) {
        starbench::PlanParameters parameters;
        parameters.procedure = procedure;
        parameters.te_static.duration_s = 120.0;
        parameters.te_single.positions = 3;
        parameters.te_single.captures = 2;
        parameters.hsfe.steps_per_route = 2;
        parameters.hsfe.captures_per_step = 2;
        parameters.lsfe.positions = 3;
        parameters.lsfe.captures = 2;
        const starbench::Plan plan = starbench::buildPlan(parameters, instrument);
        writeText(folder / (starbench::procedureName(procedure) + ".json"), starbench::planToJson(plan));
    }
}

void writeSessions(const std::filesystem::path &folder)
{
    std::filesystem::create_directories(folder);
    starbench::SessionHeader header;
    header.identity.operator_name = "fuzz";
    header.identity.uut_model = "model";
    header.identity.equipment = {{"turntable", "T-1", "2027-01-01"}};
    header.identity.created_utc = "2026-01-01T00:00:00Z";
    header.procedure = "te-single";
    header.bench_json = "{}";
    header.plan_json = "{}";
    header.run_options_json = "{}";
    const auto storage = starbench::makeSqliteSessionStorage();
    for (const bool closed : {true, false}) {
        const std::filesystem::path path = folder / (closed ? "closed.starbench" : "open.starbench");
        std::filesystem::remove(path);
        auto session = storage->create(path.string(), header);
        session->commitStep(oneStep(0));
        session->addAnalysis({0, "te-single", "{}", "{\"te_arcsec\": 1.0}", "0.1.0", "2026-01-01T00:00:03Z"});
        if (closed)
            session->close();
        session.reset();
        std::printf("wrote %s (%ju bytes)\n", path.c_str(), static_cast<std::uintmax_t>(std::filesystem::file_size(path)));
    }
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_seeds CORPUS_FOLDER\n");
        return 2;
    }
    const std::filesystem::path corpus = argv[1];
    writeSessions(corpus / "session_file");
    writePlans(corpus / "plan_json");
    writeText(corpus / "run_options_json" / "default.json", starbench::runOptionsToJson(starbench::RunOptions{}));
    return 0;
}
