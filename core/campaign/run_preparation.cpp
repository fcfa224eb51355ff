#include "core/campaign/run_preparation.h"

#include "hal/api/device_fault.h"

#include "core/campaign/campaign_json.h"

namespace starbench {

PreparedRun prepareRun(const PlanParameters &parameters, const PlanInstrument &instrument,
                       const std::string &bench_problem)
{
    PreparedRun prepared;
    prepared.plan = buildPlan(parameters, instrument);
    prepared.dry_run = dryRun(prepared.plan);
    if (!bench_problem.empty()) {
        prepared.dry_run.problems.insert(prepared.dry_run.problems.begin(), DryRunProblem{-1, bench_problem});
        prepared.dry_run.ok = false;
    }
    return prepared;
}

SessionHeader makeRunHeader(const SessionIdentity &identity, const Plan &plan, const std::string &bench_json,
                            const RunOptions &options)
{
    SessionHeader header;
    header.identity = identity;
    header.procedure = procedureName(plan.parameters.procedure);
    header.bench_json = bench_json;
    header.plan_json = planToJson(plan);
    header.run_options_json = runOptionsToJson(options);
    return header;
}

RunDevices prepareRunDevices(hal::Bench &bench, const Plan &plan)
{
    bench.turntable->setMotionProfile(plan.instrument.max_speed_deg_s, plan.instrument.acceleration_deg_s2);
    return RunDevices{*bench.turntable, *bench.star_simulator, *bench.star_sensor, *bench.environment, *bench.clock};
}

AnalysisRecord makeAnalysisRecord(const CampaignResult &result, const std::string &software_version,
                                  const std::string &created_utc)
{
    AnalysisRecord record;
    record.procedure = result.procedure;
    record.options_json = "{}";
    record.software_version = software_version;
    record.created_utc = created_utc;
    record.result_json = campaignResultToJson(result, record.software_version, record.created_utc);
    return record;
}

std::optional<std::string> faultForAPerson(const hal::Turntable &turntable)
{
    hal::TurntableStatus status;
    try {
        status = turntable.status();
    } catch (const hal::DeviceFault &) {
        return std::nullopt;
    }
    if (!status.needsAPerson())
        return std::nullopt;
    return "the turntable reports \"" + status.fault_text + "\"";
}

PlanInstrument planInstrumentOf(hal::Bench &bench)
{
    PlanInstrument instrument;
    const hal::SensorInfo info = bench.star_sensor->info();
    instrument.width_px = info.width_px;
    instrument.height_px = info.height_px;
    instrument.field_of_view_deg = info.field_of_view_deg;
    instrument.exposure_ms = bench.star_sensor->exposureMs();
    // A sensor without an attitude output (a camera) reads 0: the plan keeps its default
    // rate, which only attitude parts use, and those the sensor refuses with a DeviceFault.
    if (const double rate_hz = bench.star_sensor->attitudeRateHz(); rate_hz > 0.0)
        instrument.attitude_rate_hz = rate_hz;
    instrument.limits = bench.turntable->limits();
    // The bench file's statement of the star simulator's range over the simulator's own.
    std::optional<hal::MagnitudeRange> range = bench.stated_star_magnitude_range;
    instrument.star_magnitude_range_source = range ? "the bench file" : "";
    if (!range && bench.star_simulator) {
        range = bench.star_simulator->magnitudeRange();
        instrument.star_magnitude_range_source = range ? "the star simulator" : "";
    }
    if (range) {
        instrument.star_magnitude_min = range->brightest;
        instrument.star_magnitude_max = range->faintest;
    }
    instrument.centroids = info.sends_pixels        ? CentroidSource::Pixels
                           : info.reports_centroids ? CentroidSource::Reported
                                                    : CentroidSource::None;
    instrument.environment_takes_setpoint = bench.environment->hasSetpoint();
    if (const std::optional<hal::ChamberRange> chamber = bench.environment->chamberRange()) {
        instrument.chamber_setpoint_min_c = chamber->setpoint_min_c;
        instrument.chamber_setpoint_max_c = chamber->setpoint_max_c;
        instrument.thermal_time_constant_s = chamber->time_constant_s;
    }
    return instrument;
}

} // namespace starbench
