#pragma once

#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_world.h"

#include <algorithm>
#include <condition_variable>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace starbench::testing_support {

// A simulated bench with its world, handing out the devices a Runner drives.
struct SimRig {
    explicit SimRig(const hal::sim::SimConfig &config) : bench(hal::sim::makeSimulatedBench(config, world)) {}
    RunDevices devices()
    {
        return {*bench.turntable, *bench.star_simulator, *bench.star_sensor, *bench.environment, *bench.clock};
    }
    std::shared_ptr<hal::sim::SimWorld> world;
    hal::Bench bench;
};

// A star-captures step that puts the star on (x_px, y_px) of the nominal camera of
// `config`, as a planner does.
inline PlanStep starStep(int index, double x_px, double y_px, int captures, const hal::sim::SimConfig &config)
{
    const CameraModel camera = CameraModel::fromFieldOfView(Angle::degrees(config.optics.field_of_view_deg),
                                                            config.optics.width_px, config.optics.height_px);
    const TableAngles angles = tableAnglesForDirection(camera.unproject({x_px, y_px}));
    PlanStep step;
    step.index = index;
    step.part = Procedure::TeSingle;
    step.kind = StepKind::StarCaptures;
    step.target = {angles.rotation.inDegrees(), angles.tilt.inDegrees()};
    step.expected_x_px = x_px;
    step.expected_y_px = y_px;
    step.captures = captures;
    return step;
}

inline PlanStep attitudeStep(int index, int captures)
{
    PlanStep step;
    step.index = index;
    step.part = Procedure::TeStatic;
    step.kind = StepKind::AttitudeSeries;
    step.captures = captures;
    return step;
}

inline Plan planOf(std::vector<PlanStep> steps, Procedure procedure = Procedure::TeSingle)
{
    Plan plan;
    plan.parameters.procedure = procedure;
    plan.steps = std::move(steps);
    return plan;
}

// `count` star steps over the field, `captures` each.
inline Plan starPlan(int count, int captures, const hal::sim::SimConfig &config)
{
    std::vector<PlanStep> steps;
    for (int i = 0; i < count; ++i)
        steps.push_back(starStep(i, 300.0 + 350.0 * i, 1700.0 - 300.0 * i, captures, config));
    return planOf(std::move(steps));
}

inline bool hasEvent(const std::vector<EventRecord> &events, const std::string &text,
                     std::optional<EventLevel> level = std::nullopt)
{
    return std::any_of(events.begin(), events.end(), [&](const EventRecord &e) {
        return e.text.find(text) != std::string::npos && (!level || e.level == *level);
    });
}

// A flag one thread raises and another waits for.
class Latch {
public:
    void raise()
    {
        std::lock_guard lock(mutex_);
        raised_ = true;
        changed_.notify_all();
    }
    void wait()
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return raised_; });
    }
    bool isRaised()
    {
        std::lock_guard lock(mutex_);
        return raised_;
    }

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    bool raised_ = false;
};

// The events a runner emits, recorded from its thread; read them once the run has ended.
class RunEvents {
public:
    // `observer`, its own event handler (if any) called after the recording.
    RunObserver recording(RunObserver observer = {})
    {
        observer.event = [this, inner = std::move(observer.event)](const RunEvent &event) {
            {
                std::lock_guard lock(mutex_);
                events_.push_back(event);
            }
            if (inner)
                inner(event);
        };
        return observer;
    }
    std::vector<RunEvent> of(RunEventKind kind) const
    {
        std::lock_guard lock(mutex_);
        std::vector<RunEvent> out;
        std::copy_if(events_.begin(), events_.end(), std::back_inserter(out),
                     [kind](const RunEvent &e) { return e.kind == kind; });
        return out;
    }
    int count(RunEventKind kind) const { return static_cast<int>(of(kind).size()); }

private:
    mutable std::mutex mutex_;
    std::vector<RunEvent> events_;
};

} // namespace starbench::testing_support
