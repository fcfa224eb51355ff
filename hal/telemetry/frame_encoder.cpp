#include "hal/telemetry/frame_encoder.h"
#include "hal/telemetry/frame_decoder.h"
#include "hal/api/device_fault.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace starbench::hal::telemetry {
namespace {

std::int64_t rawOf(const Scalar &s, double value, const std::string &what)
{
    const double r = std::nearbyint((value - s.offset) / s.scale);
    const int bits = s.bit_count > 0 ? s.bit_count : static_cast<int>(scalarSize(s.type) * 8);
    double lo = 0.0;
    double hi = std::ldexp(1.0, bits) - 1.0;
    if (scalarSigned(s.type)) {
        lo = -std::ldexp(1.0, bits - 1);
        hi = std::ldexp(1.0, bits - 1) - 1.0;
    }
    if (!std::isfinite(r) || r < lo || r > hi)
        throw std::invalid_argument(what + ": " + std::to_string(value) + " does not fit its " + std::to_string(bits) + " bits");
    return static_cast<std::int64_t>(r);
}

void put(const Scalar &s, double value, std::uint8_t *p, const std::string &what)
{
    if (scalarFloat(s.type)) {
        writeScalar(s, 0, (value - s.offset) / s.scale, p);
        return;
    }
    if (s.bit_count > 0) {  // a bit field shares its bytes: merged into what is there
        Scalar whole = s;
        whole.bit_count = 0;
        whole.bit_lsb = 0;
        whole.scale = 1.0;
        whole.offset = 0.0;
        std::int64_t there = 0;
        readScalar(whole, p, &there);
        const std::uint64_t mask = (s.bit_count < 64 ? (std::uint64_t(1) << s.bit_count) - 1u : ~std::uint64_t(0)) << s.bit_lsb;
        const std::uint64_t merged = (static_cast<std::uint64_t>(there) & ~mask) |
                                     ((static_cast<std::uint64_t>(rawOf(s, value, what)) << s.bit_lsb) & mask);
        writeScalar(whole, static_cast<std::int64_t>(merged), 0.0, p);
        return;
    }
    writeScalar(s, rawOf(s, value, what), 0.0, p);
}

void putCheck(const FrameCheck &c, std::uint32_t value, std::uint8_t *p)
{
    const std::size_t n = c.spec.size_bytes();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t shift = c.byte_order == ByteOrder::Big ? 8 * (n - 1 - i) : 8 * i;
        p[i] = static_cast<std::uint8_t>((value >> shift) & 0xFFu);
    }
}

} // namespace

std::vector<std::uint8_t> escapeFrame(const Framing &f, const std::vector<std::uint8_t> &frame)
{
    if (!f.escape_marker)
        return frame;
    std::vector<std::uint8_t> out(frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(f.sync.size()));
    for (std::size_t i = f.sync.size(); i < frame.size(); ++i) {
        const std::uint8_t b = frame[i];
        if (b == *f.escape_marker || std::find(f.sync.begin(), f.sync.end(), b) != f.sync.end()) {
            out.push_back(*f.escape_marker);
            out.push_back(b ^ f.escape_xor);
        } else {
            out.push_back(b);
        }
    }
    return out;
}

std::vector<std::uint8_t> encodeFrame(const FrameDescription &d, const FrameContent &content)
{
    const Framing &f = d.framing;
    const std::size_t check_tail = d.check ? static_cast<std::size_t>(-d.check->at_from_end) : 0;
    std::size_t length = f.fixed_length;
    if (length == 0) {
        std::size_t end = f.min_length;
        for (const Field &field : d.fields)
            end = std::max(end, field.at + scalarSize(field.scalar.type) * (field.quaternion ? 4 : 1) + check_tail);
        if (d.stars)
            end = std::max(end, d.stars->at + d.stars->stride * content.stars.size() + check_tail);
        length = end;
        if (length > f.max_length)
            throw std::invalid_argument(d.source + ": a frame of " + std::to_string(length) + " bytes is longer than " +
                                        std::to_string(f.max_length));
    }
    std::vector<std::uint8_t> frame(length, 0);
    std::copy(f.sync.begin(), f.sync.end(), frame.begin());
    if (f.fixed_length == 0)
        put(f.length_scalar, static_cast<double>(static_cast<std::int64_t>(length) - f.length_adds), frame.data() + f.length_at,
            "framing.length");
    std::map<std::string, double> values = content.values;
    if (d.stars) {
        if (content.stars.size() > d.stars->max_stars)
            throw std::invalid_argument(d.source + ": " + std::to_string(content.stars.size()) + " stars, the block holds " +
                                        std::to_string(d.stars->max_stars));
        values[d.stars->count_field] = static_cast<double>(content.stars.size());
    }
    for (const Field &field : d.fields) {
        if (field.quaternion) {
            const std::size_t es = scalarSize(field.scalar.type);
            const auto &q = content.q_wxyz;
            const double ordered[4] = {field.scalar_first ? q[0] : q[1], field.scalar_first ? q[1] : q[2],
                                       field.scalar_first ? q[2] : q[3], field.scalar_first ? q[3] : q[0]};
            for (int k = 0; k < 4; ++k)
                put(field.scalar, ordered[k], frame.data() + field.at + es * static_cast<std::size_t>(k), field.name);
            continue;
        }
        const auto it = values.find(field.name);
        put(field.scalar, it == values.end() ? field.scalar.offset : it->second, frame.data() + field.at, field.name);
    }
    if (d.stars)
        for (std::size_t s = 0; s < content.stars.size(); ++s)
            for (const Field &sf : d.stars->fields) {
                const auto it = content.stars[s].find(sf.name);
                put(sf.scalar, it == content.stars[s].end() ? sf.scalar.offset : it->second,
                    frame.data() + d.stars->at + d.stars->stride * s + sf.at, sf.name);
            }
    if (d.check) {
        const Checker checker(d.check->spec);
        const auto to = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(length) + d.check->to_from_end);
        const auto at = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(length) + d.check->at_from_end);
        putCheck(*d.check, checker.compute(frame.data() + d.check->from, to - d.check->from), frame.data() + at);
    }
    return escapeFrame(f, frame);
}

std::vector<std::uint8_t> encodeCommand(const FrameDescription &d, const std::string &name, std::optional<double> value,
                                        const std::string &named)
{
    const auto it = d.commands.find(name);
    if (it == d.commands.end())
        throw DeviceFault(d.name + ": the sensor's description has no \"" + name + "\" command");
    const Command &cmd = it->second;
    if (cmd.max_value > 0.0 && value && !(*value >= cmd.min_value && *value <= cmd.max_value))
        throw DeviceFault(d.name + ": " + name + " " + std::to_string(*value) + " outside " + std::to_string(cmd.min_value) +
                          " .. " + std::to_string(cmd.max_value));
    std::vector<std::uint8_t> out;
    for (const CommandPart &part : cmd.parts) {
        switch (part.kind) {
        case CommandPart::Kind::Bytes: out.insert(out.end(), part.bytes.begin(), part.bytes.end()); break;
        case CommandPart::Kind::Parameter: {
            double v = 0.0;
            if (!named.empty()) {
                const auto n = part.names.find(named);
                if (n == part.names.end())
                    throw DeviceFault(d.name + ": " + name + " has no value named \"" + named + "\"");
                v = static_cast<double>(n->second) * part.scalar.scale + part.scalar.offset;
            } else if (value) {
                v = *value;
            } else {
                throw DeviceFault(d.name + ": " + name + " needs a value");
            }
            const std::size_t at = out.size();
            out.resize(at + scalarSize(part.scalar.type), 0);
            try {
                put(part.scalar, v, out.data() + at, name);
            } catch (const std::invalid_argument &e) {
                throw DeviceFault(d.name + ": " + e.what());
            }
            break;
        }
        case CommandPart::Kind::Check: {
            const Checker checker(part.check.spec);
            const std::size_t at = out.size();
            out.resize(at + part.check.spec.size_bytes(), 0);
            putCheck(part.check, checker.compute(out.data() + part.check.from, at - part.check.from), out.data() + at);
            break;
        }
        }
    }
    return escapeFrame(d.framing, out);
}

std::optional<ReceivedCommand> matchCommand(const FrameDescription &d, const std::uint8_t *data, std::size_t size,
                                            std::size_t *consumed)
{
    bool partial = false;
    for (const auto &[name, cmd] : d.commands) {
        std::size_t at = 0;
        bool ok = true;
        ReceivedCommand got;
        got.name = name;
        for (const CommandPart &part : cmd.parts) {
            const std::size_t n = part.kind == CommandPart::Kind::Bytes       ? part.bytes.size()
                                  : part.kind == CommandPart::Kind::Parameter ? scalarSize(part.scalar.type)
                                                                              : part.check.spec.size_bytes();
            if (at + n > size) {  // the rest has not arrived: a command still possible if what came matches
                if (part.kind == CommandPart::Kind::Bytes)
                    ok = std::equal(data + at, data + size, part.bytes.begin());
                partial = partial || ok;
                ok = false;
                break;
            }
            if (part.kind == CommandPart::Kind::Bytes) {
                ok = std::equal(part.bytes.begin(), part.bytes.end(), data + at);
            } else if (part.kind == CommandPart::Kind::Parameter) {
                std::int64_t raw = 0;
                got.value = readScalar(part.scalar, data + at, &raw);
                for (const auto &[label, number] : part.names)
                    if (number == raw)
                        got.named = label;
                ok = part.names.empty() || !got.named.empty();
            } else {
                std::uint32_t sent = 0;
                for (std::size_t i = 0; i < n; ++i)
                    sent = part.check.byte_order == ByteOrder::Big ? (sent << 8) | data[at + i]
                                                                   : sent | (std::uint32_t(data[at + i]) << (8 * i));
                ok = Checker(part.check.spec).compute(data + part.check.from, at - part.check.from) == sent;
            }
            if (!ok)
                break;
            at += n;
        }
        if (ok) {
            *consumed = at;
            return got;
        }
    }
    *consumed = partial ? 0 : 1;
    return std::nullopt;
}

} // namespace starbench::hal::telemetry
