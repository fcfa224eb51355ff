#include "hal/telemetry/telemetry_star_sensor.h"
#include "hal/api/device_fault.h"
#include "hal/telemetry/frame_encoder.h"
#include "hal/telemetry/tag_clock.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <cstring>
#include <mutex>
#include <pthread.h>
#include <sched.h>
#include <thread>

namespace starbench::hal::telemetry {
namespace {

// The last `capacity` values, for percentiles.
class Recent {
public:
    explicit Recent(std::size_t capacity) : capacity_(capacity) {}
    void add(double v)
    {
        if (values_.size() < capacity_)
            values_.push_back(v);
        else
            values_[next_++ % capacity_] = v;
        max_ = std::max(max_, v);
    }
    double percentile(double p) const
    {
        if (values_.empty())
            return 0.0;
        std::vector<double> sorted = values_;
        const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size()))) - 1;
        const auto at = std::min(k, sorted.size() - 1);
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(at), sorted.end());
        return sorted[at];
    }
    double max() const { return max_; }

private:
    std::size_t capacity_;
    std::vector<double> values_;
    std::size_t next_ = 0;
    double max_ = 0.0;
};

struct Sample {
    std::uint64_t generation = 0;
    AttitudeSample attitude;
    double exposure_s = 0.0;  // as reported by the frame, else as commanded
    std::vector<DecodedStar> stars;
};

class Sensor final : public TelemetryStarSensor {
public:
    explicit Sensor(TelemetrySensorConfig config)
        : config_(std::move(config)), decoder_(config_.description), transport_(openTransport(config_.transport))
    {
        const FrameDescription &d = config_.description;
        rate_hz_ = d.nominal_rate_hz;
        if (auto it = d.commands.find("exposure"); it != d.commands.end() && it->second.initial)
            exposure_ms_ = *it->second.initial;
        if (auto it = d.commands.find("gain"); it != d.commands.end() && it->second.initial)
            gain_ = *it->second.initial;
        if (auto it = d.commands.find("rate"); it != d.commands.end() && it->second.initial)
            rate_hz_ = *it->second.initial;
        for (std::size_t i = 0; i < d.fields.size(); ++i) {
            if (d.fields[i].name == "temperature_c")
                temperature_field_ = static_cast<int>(i);
            if (d.fields[i].name == "exposure_ms")
                exposure_field_ = static_cast<int>(i);
        }
        if (config_.realtime_priority < 0 || config_.realtime_priority > 99)
            throw DeviceFault(name() + ": realtime_priority must be 0 (the normal scheduler) or 1 .. 99, got " +
                              std::to_string(config_.realtime_priority));
        reader_ = std::thread([this] { readLoop(); });
        if (config_.realtime_priority > 0) {
            sched_param param{};
            param.sched_priority = config_.realtime_priority;
            const int error = pthread_setschedparam(reader_.native_handle(), SCHED_FIFO, &param);
            if (error != 0) {
                stopping_ = true;
                transport_->shutdown();
                reader_.join();
                throw DeviceFault(name() + ": realtime_priority " + std::to_string(config_.realtime_priority) +
                                  ": the reader thread could not be given SCHED_FIFO (" + std::strerror(error) +
                                  "); run with CAP_SYS_NICE or leave realtime_priority out");
            }
        }
    }
    ~Sensor() override
    {
        stopping_ = true;
        transport_->shutdown();
        reader_.join();
    }

    SensorInfo info() const override
    {
        SensorInfo i;
        i.width_px = config_.description.detector.width_px;
        i.height_px = config_.description.detector.height_px;
        i.field_of_view_deg = config_.description.detector.field_of_view_deg;
        i.sends_pixels = false;
        i.reports_centroids = config_.description.stars.has_value();
        return i;
    }
    void setExposure(double exposure_ms) override
    {
        if (exposure_ms != exposure_ms_ || !(exposure_ms > 0.0))  // the exposure it has needs no command
            exposure_ms_ = command("exposure", exposure_ms);
    }
    double exposureMs() const override { return exposure_ms_; }
    void setGain(double gain) override { gain_ = command("gain", gain); }
    double gainEPerAdu() const override { return gain_; }
    Frame captureFull() override { noPixels(); }
    Frame captureWindow(const PixelWindow &) override { noPixels(); }
    double temperatureC() const override
    {
        std::lock_guard lock(mutex_);
        return temperature_c_;
    }
    void setAttitudeRate(double rate_hz) override
    {
        if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
            throw DeviceFault(name() + ": attitude rate " + std::to_string(rate_hz) + " Hz is not a rate");
        if (config_.description.commands.count("rate")) {
            if (rate_hz != rate_hz_)  // the rate it already sends at needs no command
                rate_hz_ = command("rate", rate_hz);
            return;
        }
        if (rate_hz_ > 0.0 && std::fabs(rate_hz - rate_hz_) <= 1e-9 * rate_hz_)
            return;
        throw DeviceFault(name() + ": the sensor sends at its own rate (" + std::to_string(rate_hz_) +
                          " Hz); its description has no \"rate\" command");
    }
    double attitudeRateHz() const override { return rate_hz_; }

    AttitudeSample nextAttitude() override
    {
        const Sample s = nextSample();
        return s.attitude;
    }
    ReportedStars nextReportedStars() override
    {
        if (!config_.description.stars)
            throw DeviceFault(name() + ": the description has no star block, so the sensor reports no centroids");
        const Sample s = nextSample();
        ReportedStars out;
        out.timestamp_s = s.attitude.timestamp_s;
        out.sequence = s.generation;
        out.stars.reserve(s.stars.size());
        for (const DecodedStar &star : s.stars)
            out.stars.push_back({star.x_px, star.y_px});
        return out;
    }

    LinkStats linkStats() const override
    {
        std::lock_guard lock(mutex_);
        LinkStats s;
        s.link = transport_->describe();
        s.realtime_priority = config_.realtime_priority;
        s.decoder = counters_;
        s.samples = generation_;
        s.bytes_received = bytes_received_;
        s.first_frame_s = first_frame_s_;
        s.last_frame_s = last_frame_s_;
        if (generation_ > 1 && last_frame_s_ > first_frame_s_)
            s.rate_hz = static_cast<double>(generation_ - 1) / (last_frame_s_ - first_frame_s_);
        s.frames_dropped = dropped_;
        s.decode_latency_p50_s = decode_latency_.percentile(0.5);
        s.decode_latency_p99_s = decode_latency_.percentile(0.99);
        s.decode_latency_max_s = decode_latency_.max();
        s.time_tagged = time_tagged_;
        s.tag_offset_s = tag_clock_.offsetS();
        s.tag_latency_p50_s = tag_latency_.percentile(0.5);
        s.tag_latency_p99_s = tag_latency_.percentile(0.99);
        s.tag_latency_max_s = tag_latency_.max();
        s.fault = fault_;
        return s;
    }
    SensorLinkStatus linkStatus() const override
    {
        const LinkStats s = linkStats();
        SensorLinkStatus status;
        status.has_link = true;
        status.connected = s.fault.empty();
        status.link = s.link;
        status.frame_rate_hz = s.rate_hz;
        status.frames_good = s.decoder.frames_good;
        status.frames_bad = s.decoder.frames_bad;
        status.bad_check = s.decoder.bad_check;
        status.bad_length = s.decoder.bad_length;
        status.bad_truncated = s.decoder.bad_truncated;
        status.bad_layout = s.decoder.bad_layout;
        status.bad_value = s.decoder.bad_value;
        status.frames_dropped = s.frames_dropped;
        status.latency_ms = (s.time_tagged ? s.tag_latency_p99_s : s.decode_latency_p99_s) * 1e3;
        status.fault = s.fault;
        return status;
    }
    std::vector<DecodedStar> lastStars() const override
    {
        std::lock_guard lock(mutex_);
        return last_stars_;
    }
    void setMode(const std::string &mode_name) override { send(encodeCommand(config_.description, "mode", std::nullopt, mode_name)); }
    void reset() override { send(encodeCommand(config_.description, "reset", std::nullopt)); }

private:
    // The next output measured after this call: the first sample whose exposure began at or
    // after now (its mid-exposure time less half the exposure, when that is known).
    Sample nextSample()
    {
        const double asked_s = config_.clock->nowS();
        std::unique_lock lock(mutex_);
        const std::uint64_t after = generation_;
        const Sample *found = nullptr;
        auto fresh = [&] {
            for (const Sample &s : samples_)
                if (s.generation > after && s.attitude.timestamp_s - s.exposure_s / 2 >= asked_s - 1e-9) {
                    found = &s;
                    return true;
                }
            return false;
        };
        const auto deadline = std::chrono::steady_clock::now() + config_.timeout;
        arrived_.wait_until(lock, deadline, [&] { return fresh() || !fault_.empty(); });
        if (found) {
            last_stars_ = found->stars;
            return *found;
        }
        if (!fault_.empty())
            throw DeviceFault(name() + ": " + fault_, DeviceFaultKind::Unreachable);
        const DecoderCounters &c = counters_;
        throw DeviceFault(name() + ": no good frame for " + std::to_string(config_.timeout.count()) + " ms (" +
                              std::to_string(c.frames_good) + " good, " + std::to_string(c.frames_bad) + " bad frames, " +
                              std::to_string(c.bytes_skipped) + " bytes skipped so far)",
                          DeviceFaultKind::Unreachable);
    }
    std::string name() const { return "telemetry star sensor \"" + config_.description.name + "\" on " + transport_->describe(); }
    [[noreturn]] void noPixels() const
    {
        throw DeviceFault(name() + ": the sensor's telemetry carries attitudes and centroids, no pixels");
    }
    double command(const std::string &what, double value)
    {
        if (!std::isfinite(value) || !(value > 0.0))
            throw DeviceFault(name() + ": " + what + " " + std::to_string(value) + " is out of range");
        send(encodeCommand(config_.description, what, value));  // checks the range, throws DeviceFault
        return value;
    }
    void send(const std::vector<std::uint8_t> &bytes)
    {
        {
            std::lock_guard lock(mutex_);
            if (!fault_.empty())
                throw DeviceFault(name() + ": " + fault_, DeviceFaultKind::Unreachable);
        }
        transport_->write(bytes.data(), bytes.size());
    }

    void readLoop()
    {
        std::vector<std::uint8_t> buffer(65536);
        const FrameDescription &d = config_.description;
        while (!stopping_) {
            std::size_t n = 0;
            try {
                n = transport_->read(buffer.data(), buffer.size(), std::chrono::milliseconds(100));
            } catch (const DeviceFault &e) {
                std::lock_guard lock(mutex_);
                if (!stopping_)
                    fault_ = e.what();
                arrived_.notify_all();
                return;
            }
            if (n == 0)
                continue;
            const double arrival_s = config_.clock->nowS();
            std::lock_guard lock(mutex_);
            bytes_received_ += n;
            decoder_.feed(buffer.data(), n, [&](const DecodedFrame &f) {
                Sample s;
                s.generation = generation_ + 1;
                AttitudeSample &a = s.attitude;
                a.q_w = f.q_wxyz[0];
                a.q_x = f.q_wxyz[1];
                a.q_y = f.q_wxyz[2];
                a.q_z = f.q_wxyz[3];
                a.star_count = f.star_count;
                a.valid = f.valid;
                if (exposure_field_ >= 0)
                    exposure_ms_ = f.values[static_cast<std::size_t>(exposure_field_)];
                s.exposure_s = exposure_ms_ / 1000.0;
                if (f.has_time_tag) {
                    double latency = 0.0;
                    const double sent_after_s = d.attitude.latency_s + d.attitude.latency_exposures * s.exposure_s;
                    a.timestamp_s = tag_clock_.map(f.tag_s, f.tag_wrap_s, arrival_s - sent_after_s, &latency);
                    tag_latency_.add(latency);
                    time_tagged_ = true;
                } else {
                    a.timestamp_s = arrival_s;
                }
                s.stars = f.stars;
                if (temperature_field_ >= 0)
                    temperature_c_ = f.values[static_cast<std::size_t>(temperature_field_)];
                // A gap of more than a period at the sensor's rate: the periods it lost. The
                // gap is the sensor's own (its time tags, a wrap undone) when it tags its
                // frames, the arrivals' otherwise.
                const double at_s = f.has_time_tag ? f.tag_s : arrival_s;
                const double rate = rate_hz_;
                if (generation_ > 0 && rate > 0.0) {
                    double gap_s = at_s - last_sample_s_;
                    if (f.has_time_tag && gap_s < 0.0 && f.tag_wrap_s > 0.0)
                        gap_s += f.tag_wrap_s;
                    const double periods = std::nearbyint(gap_s * rate);
                    if (periods > 1.0)  // a tag that went backwards (a reset) loses nothing
                        dropped_ += static_cast<std::uint64_t>(periods) - 1;
                }
                last_sample_s_ = at_s;
                if (generation_ == 0)
                    first_frame_s_ = arrival_s;
                last_frame_s_ = arrival_s;
                samples_.push_back(std::move(s));
                if (samples_.size() > kKeep)
                    samples_.pop_front();
                ++generation_;
                decode_latency_.add(config_.clock->nowS() - arrival_s);
            });
            counters_ = decoder_.counters();
            arrived_.notify_all();
        }
    }

    static constexpr std::size_t kKeep = 256;
    TelemetrySensorConfig config_;
    FrameDecoder decoder_;  // the reader's, under mutex_
    std::unique_ptr<Transport> transport_;
    std::thread reader_;
    std::atomic<bool> stopping_{false};
    std::atomic<double> exposure_ms_{0.0};
    std::atomic<double> gain_{0.0};
    std::atomic<double> rate_hz_{0.0};
    int temperature_field_ = -1;
    int exposure_field_ = -1;  // a field the sensor reports its exposure in

    mutable std::mutex mutex_;  // guards everything below, and decoder_
    std::condition_variable arrived_;
    std::deque<Sample> samples_;
    std::uint64_t generation_ = 0;
    std::vector<DecodedStar> last_stars_;
    DecoderCounters counters_;
    std::uint64_t bytes_received_ = 0;
    double first_frame_s_ = 0.0;
    double last_frame_s_ = 0.0;
    double last_sample_s_ = 0.0;   // the last sample's tag (or arrival), for the gaps
    std::uint64_t dropped_ = 0;
    double temperature_c_ = std::nan("");
    TagClock tag_clock_;
    bool time_tagged_ = false;
    Recent decode_latency_{4096};
    Recent tag_latency_{4096};
    std::string fault_;
};

} // namespace

std::string describeLinkStats(const LinkStats &s)
{
    auto ms = [](double seconds) {
        char text[32];
        std::snprintf(text, sizeof text, "%.2f ms", seconds * 1e3);
        return std::string(text);
    };
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.2f Hz", s.rate_hz);
    const DecoderCounters &c = s.decoder;
    const std::string reader =
        s.realtime_priority > 0 ? " (reader SCHED_FIFO " + std::to_string(s.realtime_priority) + ")" : "";
    std::string text = s.link + reader + ": " + std::to_string(c.frames_good) + " good frames, " + std::to_string(c.frames_bad) +
                       " bad (check " + std::to_string(c.bad_check) + ", length " + std::to_string(c.bad_length) +
                       ", cut short " + std::to_string(c.bad_truncated) + ", layout " + std::to_string(c.bad_layout) +
                       ", value " + std::to_string(c.bad_value) + "), " + std::to_string(c.bytes_skipped) +
                       " bytes skipped, " + rate + "; decode p99 " + ms(s.decode_latency_p99_s);
    if (s.time_tagged)
        text += "; time tags: latency p50 " + ms(s.tag_latency_p50_s) + ", p99 " + ms(s.tag_latency_p99_s) + ", max " +
                ms(s.tag_latency_max_s);
    if (!s.fault.empty())
        text += "; link lost: " + s.fault;
    return text;
}

std::unique_ptr<TelemetryStarSensor> openTelemetrySensor(TelemetrySensorConfig config)
{
    if (!config.clock)
        throw std::invalid_argument("telemetry star sensor: no bench clock");
    return std::make_unique<Sensor>(std::move(config));
}

} // namespace starbench::hal::telemetry
