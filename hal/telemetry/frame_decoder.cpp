#include "hal/telemetry/frame_decoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace starbench::hal::telemetry {

double readScalar(const Scalar &s, const std::uint8_t *p, std::int64_t *raw_out)
{
    const std::size_t n = scalarSize(s.type);
    std::uint64_t u = 0;
    if (s.byte_order == ByteOrder::Big)
        for (std::size_t i = 0; i < n; ++i)
            u = (u << 8) | p[i];
    else
        for (std::size_t i = n; i-- > 0;)
            u = (u << 8) | p[i];
    if (s.type == ScalarType::F32 || s.type == ScalarType::F64) {
        double f = 0.0;
        if (s.type == ScalarType::F32) {
            const auto w = static_cast<std::uint32_t>(u);
            float x = 0.0f;
            std::memcpy(&x, &w, sizeof x);
            f = x;
        } else {
            std::memcpy(&f, &u, sizeof f);
        }
        if (raw_out)
            *raw_out = 0;
        return f * s.scale + s.offset;
    }
    int bits = static_cast<int>(n * 8);
    if (s.bit_count > 0) {
        u >>= s.bit_lsb;
        bits = s.bit_count;
        if (bits < 64)
            u &= (std::uint64_t(1) << bits) - 1u;
    }
    std::int64_t r = 0;
    if (scalarSigned(s.type) && bits < 64 && (u >> (bits - 1)) & 1u)
        r = static_cast<std::int64_t>(u | ~((std::uint64_t(1) << bits) - 1u));
    else
        r = static_cast<std::int64_t>(u);
    if (raw_out)
        *raw_out = r;
    const double v = (scalarSigned(s.type) || bits < 64) ? static_cast<double>(r) : static_cast<double>(u);
    return v * s.scale + s.offset;
}

void writeScalar(const Scalar &s, std::int64_t raw, double value, std::uint8_t *p)
{
    const std::size_t n = scalarSize(s.type);
    std::uint64_t u = 0;
    if (s.type == ScalarType::F32) {
        const float x = static_cast<float>(value);
        std::uint32_t w = 0;
        std::memcpy(&w, &x, sizeof w);
        u = w;
    } else if (s.type == ScalarType::F64) {
        std::memcpy(&u, &value, sizeof u);
    } else if (s.bit_count > 0) {
        const std::uint64_t mask = s.bit_count < 64 ? (std::uint64_t(1) << s.bit_count) - 1u : ~std::uint64_t(0);
        u = (static_cast<std::uint64_t>(raw) & mask) << s.bit_lsb;
    } else {
        u = static_cast<std::uint64_t>(raw);
    }
    if (s.byte_order == ByteOrder::Big)
        for (std::size_t i = n; i-- > 0; u >>= 8)
            p[i] = static_cast<std::uint8_t>(u & 0xFFu);
    else
        for (std::size_t i = 0; i < n; ++i, u >>= 8)
            p[i] = static_cast<std::uint8_t>(u & 0xFFu);
}

namespace {
int fieldIndex(const FrameDescription &d, const std::string &name)
{
    for (std::size_t i = 0; i < d.fields.size(); ++i)
        if (d.fields[i].name == name)
            return static_cast<int>(i);
    return -1;
}
} // namespace

FrameDecoder::FrameDecoder(FrameDescription description) : d_(std::move(description))
{
    if (d_.check)
        checker_.emplace(d_.check->spec);
    quaternion_field_ = fieldIndex(d_, d_.attitude.quaternion);
    valid_field_ = d_.attitude.valid_field.empty() ? -1 : fieldIndex(d_, d_.attitude.valid_field);
    count_field_ = d_.attitude.star_count.empty() ? -1 : fieldIndex(d_, d_.attitude.star_count);
    stars_count_field_ = d_.stars ? fieldIndex(d_, d_.stars->count_field) : -1;
    counter_field_ = d_.attitude.counter.empty() ? -1 : fieldIndex(d_, d_.attitude.counter);
    seconds_field_ = d_.attitude.seconds.empty() ? -1 : fieldIndex(d_, d_.attitude.seconds);
    subseconds_field_ = d_.attitude.subseconds.empty() ? -1 : fieldIndex(d_, d_.attitude.subseconds);
    if (valid_field_ >= 0) {
        const Field &f = d_.fields[static_cast<std::size_t>(valid_field_)];
        for (const std::string &v : d_.attitude.valid_values) {
            bool named = false;
            for (const auto &[raw, name] : f.enumeration)
                if (name == v) {
                    valid_raw_.push_back(raw);
                    named = true;
                }
            if (!named) {
                char *end = nullptr;
                const long long n = std::strtoll(v.c_str(), &end, 0);
                if (end && *end == '\0' && !v.empty())
                    valid_raw_.push_back(n);
                else
                    throw std::invalid_argument(d_.source + ": attitude.valid.in: expected a name of " + f.name +
                                                "'s enumeration or a number, got \"" + v + "\"");
            }
        }
    }
    out_.values.assign(d_.fields.size(), 0.0);
    out_.raw.assign(d_.fields.size(), 0);
    frame_.reserve(d_.framing.max_length);
    raw_.reserve(d_.framing.max_length * 2);
}

void FrameDecoder::reset()
{
    counters_.bytes_skipped += raw_.size() + (in_frame_ ? 0 : sync_matched_);
    in_frame_ = false;
    sync_matched_ = 0;
    raw_.clear();
    frame_.clear();
    rescan_.clear();
}

std::size_t FrameDecoder::syncAdvance(std::size_t matched, std::uint8_t b) const
{
    const auto &sync = d_.framing.sync;
    if (matched < sync.size() && sync[matched] == b)
        return matched + 1;
    // The longest prefix of the sync word that ends the bytes seen (matched sync bytes, then b).
    for (std::size_t k = std::min(matched, sync.size() - 1); k > 0; --k) {
        // candidate: sync[matched-k+1 .. matched-1] + b == sync[0..k-1]
        if (sync[k - 1] != b)
            continue;
        if (std::equal(sync.begin() + static_cast<std::ptrdiff_t>(matched - k + 1),
                       sync.begin() + static_cast<std::ptrdiff_t>(matched), sync.begin()))
            return k;
    }
    return 0;
}

void FrameDecoder::beginFrame()
{
    in_frame_ = true;
    escape_pending_ = false;
    sync_matched_ = 0;
    frame_.assign(d_.framing.sync.begin(), d_.framing.sync.end());
    raw_.assign(d_.framing.sync.begin(), d_.framing.sync.end());
    expected_length_ = d_.framing.fixed_length;
}

void FrameDecoder::feed(const std::uint8_t *data, std::size_t size, const Sink &sink)
{
    const bool escaped = d_.framing.escape_marker.has_value();
    for (std::size_t i = 0; i < size;) {
        if (in_frame_ && !escaped && expected_length_ > frame_.size()) {
            // The body of a plain frame of known length: copied whole.
            const std::size_t take = std::min(expected_length_ - frame_.size(), size - i);
            frame_.insert(frame_.end(), data + i, data + i + take);
            raw_.insert(raw_.end(), data + i, data + i + take);
            i += take;
            if (frame_.size() == expected_length_)
                complete(sink);
        } else {
            byte(data[i++], sink);
        }
        while (!rescan_.empty()) {
            std::vector<std::uint8_t> again;
            again.swap(rescan_);
            for (std::size_t k = 0; k < again.size(); ++k) {
                byte(again[k], sink);
                if (!rescan_.empty()) {  // another bad frame inside: its rescan first, then the rest
                    rescan_.insert(rescan_.end(), again.begin() + static_cast<std::ptrdiff_t>(k + 1), again.end());
                    break;
                }
            }
        }
    }
}

void FrameDecoder::byte(std::uint8_t b, const Sink &sink)
{
    const Framing &f = d_.framing;
    if (!in_frame_) {
        const std::size_t m = syncAdvance(sync_matched_, b);
        counters_.bytes_skipped += sync_matched_ + 1 - m;
        sync_matched_ = m;
        if (m == f.sync.size())
            beginFrame();
        return;
    }
    raw_.push_back(b);
    if (f.escape_marker) {
        sync_matched_ = syncAdvance(sync_matched_, b);
        if (sync_matched_ == f.sync.size()) {  // an unescaped sync word: the frame was cut short
            reject(Bad::Truncated, sink);
            return;
        }
        if (escape_pending_) {
            frame_.push_back(b ^ f.escape_xor);
            escape_pending_ = false;
        } else if (b == *f.escape_marker) {
            escape_pending_ = true;
            return;
        } else {
            frame_.push_back(b);
        }
    } else {
        frame_.push_back(b);
    }
    if (expected_length_ == 0) {
        const std::size_t need = f.length_at + scalarSize(f.length_scalar.type);
        if (frame_.size() < need)
            return;
        const double v = readScalar(f.length_scalar, frame_.data() + f.length_at, nullptr) + static_cast<double>(f.length_adds);
        if (!(v >= static_cast<double>(std::max(f.min_length, need))) || v > static_cast<double>(f.max_length) ||
            v != std::floor(v)) {
            reject(Bad::Length, sink);
            return;
        }
        expected_length_ = static_cast<std::size_t>(v);
    }
    if (frame_.size() >= expected_length_)
        complete(sink);
}

void FrameDecoder::reject(Bad why, const Sink &)
{
    ++counters_.frames_bad;
    switch (why) {
    case Bad::Check: ++counters_.bad_check; break;
    case Bad::Length: ++counters_.bad_length; break;
    case Bad::Truncated: ++counters_.bad_truncated; break;
    case Bad::Layout: ++counters_.bad_layout; break;
    case Bad::Value: ++counters_.bad_value; break;
    }
    in_frame_ = false;
    sync_matched_ = 0;
    counters_.bytes_skipped += 1;  // the bad frame's first sync byte; the rest is searched again
    rescan_.insert(rescan_.begin(), raw_.begin() + 1, raw_.end());
    raw_.clear();
}

void FrameDecoder::complete(const Sink &sink)
{
    const std::size_t len = frame_.size();
    if (checker_) {
        const FrameCheck &c = *d_.check;
        const auto at = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(len) + c.at_from_end);
        const auto to = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(len) + c.to_from_end);
        const std::size_t n = c.spec.size_bytes();
        std::uint32_t sent = 0;
        for (std::size_t i = 0; i < n; ++i)
            sent = c.byte_order == ByteOrder::Big ? (sent << 8) | frame_[at + i] : sent | (std::uint32_t(frame_[at + i]) << (8 * i));
        if (to <= c.from || checker_->compute(frame_.data() + c.from, to - c.from) != sent) {
            reject(Bad::Check, sink);
            return;
        }
    }
    if (!decodeFields())
        return reject(out_.star_count < 0 ? Bad::Layout : Bad::Value, sink);
    ++counters_.frames_good;
    in_frame_ = false;
    sync_matched_ = 0;
    raw_.clear();
    sink(out_);
}

bool FrameDecoder::decodeFields()
{
    const std::size_t len = frame_.size();
    out_.length = len;
    const std::uint8_t *p = frame_.data();
    for (std::size_t i = 0; i < d_.fields.size(); ++i) {
        const Field &f = d_.fields[i];
        if (f.quaternion) {
            out_.values[i] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        out_.values[i] = readScalar(f.scalar, p + f.at, &out_.raw[i]);
    }
    // The quaternion.
    const Field &qf = d_.fields[static_cast<std::size_t>(quaternion_field_)];
    const std::size_t es = scalarSize(qf.scalar.type);
    double q[4];
    for (int k = 0; k < 4; ++k)
        q[k] = readScalar(qf.scalar, p + qf.at + es * static_cast<std::size_t>(k), nullptr);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    out_.q_norm = norm;
    out_.star_count = 0;
    if (!std::isfinite(norm) || norm < 0.9 || norm > 1.1)
        return false;  // Value
    if (qf.scalar_first)
        out_.q_wxyz = {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
    else
        out_.q_wxyz = {q[3] / norm, q[0] / norm, q[1] / norm, q[2] / norm};
    // The star block.
    out_.stars.clear();
    if (d_.stars) {
        const StarBlock &b = *d_.stars;
        const std::int64_t count = out_.raw[static_cast<std::size_t>(stars_count_field_)];
        const std::size_t room = d_.check ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(len) + d_.check->at_from_end) : len;
        if (count < 0 || static_cast<std::size_t>(count) > b.max_stars || b.at + b.stride * static_cast<std::size_t>(count) > room) {
            out_.star_count = -1;  // Layout
            return false;
        }
        out_.stars.resize(static_cast<std::size_t>(count));
        for (std::size_t s = 0; s < out_.stars.size(); ++s) {
            DecodedStar &star = out_.stars[s];
            star.values.resize(b.fields.size());
            const std::uint8_t *e = p + b.at + b.stride * s;
            for (std::size_t k = 0; k < b.fields.size(); ++k) {
                const Field &sf = b.fields[k];
                star.values[k] = readScalar(sf.scalar, e + sf.at, nullptr);
                if (sf.name == "x_px")
                    star.x_px = star.values[k];
                else if (sf.name == "y_px")
                    star.y_px = star.values[k];
            }
        }
        out_.star_count = static_cast<int>(count);
    }
    if (count_field_ >= 0)
        out_.star_count = static_cast<int>(out_.raw[static_cast<std::size_t>(count_field_)]);
    out_.valid = true;
    if (valid_field_ >= 0) {
        const std::int64_t v = out_.raw[static_cast<std::size_t>(valid_field_)];
        out_.valid = std::find(valid_raw_.begin(), valid_raw_.end(), v) != valid_raw_.end();
    }
    // The time tag.
    out_.has_time_tag = false;
    if (counter_field_ >= 0) {
        const Field &cf = d_.fields[static_cast<std::size_t>(counter_field_)];
        const int bits = cf.scalar.bit_count > 0 ? cf.scalar.bit_count : static_cast<int>(scalarSize(cf.scalar.type) * 8);
        const auto ticks = static_cast<std::uint64_t>(out_.raw[static_cast<std::size_t>(counter_field_)]);
        out_.tag_s = static_cast<double>(ticks) / d_.attitude.counter_rate_hz;
        out_.tag_wrap_s = bits >= 64 ? 0.0 : std::ldexp(1.0, bits) / d_.attitude.counter_rate_hz;
        out_.has_time_tag = true;
    } else if (seconds_field_ >= 0) {
        out_.tag_s = out_.values[static_cast<std::size_t>(seconds_field_)];
        if (subseconds_field_ >= 0)
            out_.tag_s += out_.values[static_cast<std::size_t>(subseconds_field_)] / d_.attitude.subseconds_per_second;
        out_.tag_wrap_s = 0.0;
        out_.has_time_tag = std::isfinite(out_.tag_s);
        if (!out_.has_time_tag)
            return false;  // Value
    }
    return true;
}

} // namespace starbench::hal::telemetry
