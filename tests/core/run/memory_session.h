#pragma once

#include "core/session/session_store.h"

#include <algorithm>
#include <map>
#include <mutex>

namespace starbench::testing_support {

// A Session in memory for the runner's tests: stores what it is given, refuses a step
// committed twice, and can be told to fail its writes. Thread-safe, so a test may read it
// while a run writes to it.
class MemorySession final : public Session {
public:
    std::string path() const override { return "memory"; }
    int schemaVersion() const override { return 1; }
    bool isReadOnly() const override { return false; }
    const SessionHeader &header() const override { return header_; }
    std::string planJson() const override { return header_.plan_json; }
    SessionIntegrity integrity() const override { return {}; }

    void commitStep(const StepRecords &step) override
    {
        std::lock_guard lock(mutex_);
        if (fail_writes_)
            throw SessionError("memory session: write refused");
        if (steps_.count(step.outcome.step_index))
            throw SessionError("memory session: step " + std::to_string(step.outcome.step_index) + " already committed");
        steps_[step.outcome.step_index] = step;
        events_.insert(events_.end(), step.events.begin(), step.events.end());
        environment_.insert(environment_.end(), step.environment.begin(), step.environment.end());
    }
    void appendEvents(const std::vector<EventRecord> &events) override
    {
        std::lock_guard lock(mutex_);
        if (fail_writes_)
            throw SessionError("memory session: write refused");
        events_.insert(events_.end(), events.begin(), events.end());
    }
    void appendEnvironment(const std::vector<EnvironmentRecord> &readings) override
    {
        std::lock_guard lock(mutex_);
        if (fail_writes_)
            throw SessionError("memory session: write refused");
        environment_.insert(environment_.end(), readings.begin(), readings.end());
    }

    std::vector<StepOutcome> steps() const override
    {
        std::lock_guard lock(mutex_);
        std::vector<StepOutcome> out;
        for (const auto &[index, step] : steps_)
            out.push_back(step.outcome);
        return out;
    }
    std::vector<int> committedStepIndices() const override
    {
        std::lock_guard lock(mutex_);
        std::vector<int> out;
        for (const auto &[index, step] : steps_)
            out.push_back(index);
        return out;
    }
    std::vector<CaptureRecord> captures(int step_index) const override
    {
        std::lock_guard lock(mutex_);
        const auto it = steps_.find(step_index);
        return it == steps_.end() ? std::vector<CaptureRecord>{} : it->second.captures;
    }
    std::vector<CaptureRecord> allCaptures() const override
    {
        std::lock_guard lock(mutex_);
        std::vector<CaptureRecord> out;
        for (const auto &[index, step] : steps_)
            out.insert(out.end(), step.captures.begin(), step.captures.end());
        return out;
    }
    void forEachStepCentroids(const StepCentroidVisitor &visit) const override
    {
        std::lock_guard lock(mutex_);
        for (const auto &[index, step] : steps_) {
            std::vector<CaptureCentroid> centroids;
            for (const CaptureRecord &c : step.captures)
                centroids.push_back({c.step_index, c.capture_index, c.x_px, c.y_px, c.energy_adu, c.flags,
                                     c.readback_rotation_deg, c.readback_tilt_deg, c.timestamp_s});
            if (!centroids.empty())
                visit(index, centroids);
        }
    }
    std::vector<AttitudeRecord> attitudes() const override
    {
        std::lock_guard lock(mutex_);
        std::vector<AttitudeRecord> out;
        for (const auto &[index, step] : steps_)
            out.insert(out.end(), step.attitudes.begin(), step.attitudes.end());
        return out;
    }
    std::vector<EnvironmentRecord> environment() const override
    {
        std::lock_guard lock(mutex_);
        std::vector<EnvironmentRecord> out = environment_;
        std::stable_sort(out.begin(), out.end(),
                         [](const EnvironmentRecord &a, const EnvironmentRecord &b) { return a.timestamp_s < b.timestamp_s; });
        return out;
    }
    std::vector<EventRecord> events() const override
    {
        std::lock_guard lock(mutex_);
        return events_;
    }
    int addAnalysis(const AnalysisRecord &) override { return 0; }
    std::vector<AnalysisRecord> analyses() const override { return {}; }
    void close() override {}

    // The records of one committed step as they were given.
    StepRecords step(int step_index) const
    {
        std::lock_guard lock(mutex_);
        return steps_.at(step_index);
    }
    void failWrites(bool fail)
    {
        std::lock_guard lock(mutex_);
        fail_writes_ = fail;
    }

private:
    SessionHeader header_;
    mutable std::mutex mutex_;
    std::map<int, StepRecords> steps_;
    std::vector<EventRecord> events_;
    std::vector<EnvironmentRecord> environment_;
    bool fail_writes_ = false;
};

} // namespace starbench::testing_support
