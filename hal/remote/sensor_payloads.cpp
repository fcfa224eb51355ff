#include "hal/remote/sensor_payloads.h"

#include <algorithm>

namespace starbench::hal::remote {
namespace {

std::int32_t toI32(int v) { return static_cast<std::int32_t>(v); }

void writeRegion(PayloadWriter &w, const PixelWindow &r)
{
    w.i32(toI32(r.x)).i32(toI32(r.y)).i32(toI32(r.width)).i32(toI32(r.height));
}

PixelWindow readRegion(PayloadReader &r) { return {r.i32(), r.i32(), r.i32(), r.i32()}; }

} // namespace

Payload encodeNumber(double value) { return PayloadWriter().f64(value).take(); }

double decodeNumber(PayloadView payload, const std::string &what)
{
    PayloadReader r(payload, what);
    const double v = r.f64();
    r.finish();
    return v;
}

Payload encodeWindow(const PixelWindow &window)
{
    PayloadWriter w;
    writeRegion(w, window);
    return w.take();
}

PixelWindow decodeWindow(PayloadView payload)
{
    PayloadReader r(payload, "CaptureWindow");
    const PixelWindow window = readRegion(r);
    r.finish();
    return window;
}

Payload encodeInfo(const SensorInfo &info)
{
    return PayloadWriter()
        .i32(toI32(info.width_px))
        .i32(toI32(info.height_px))
        .f64(info.field_of_view_deg)
        .i32(toI32(info.adc_bits))
        .u16(info.saturation_adu)
        .take();
}

SensorInfo decodeInfo(PayloadView payload)
{
    PayloadReader r(payload, "Info");
    SensorInfo info;
    info.width_px = r.i32();
    info.height_px = r.i32();
    info.field_of_view_deg = r.f64();
    info.adc_bits = r.i32();
    info.saturation_adu = r.u16();
    r.finish();
    return info;
}

Payload encodeFrame(const Frame &frame, double clock_s)
{
    const auto expected = static_cast<std::size_t>(std::max(frame.region.width, 0))
                          * static_cast<std::size_t>(std::max(frame.region.height, 0));
    if (frame.pixels.size() != expected)
        throw ProtocolError(ErrorCode::Malformed, "frame of " + std::to_string(frame.region.width) + " x "
                                                      + std::to_string(frame.region.height) + " px carries "
                                                      + std::to_string(frame.pixels.size()) + " pixels");
    PayloadWriter w;
    w.reserve(80 + 2 * frame.pixels.size());
    writeRegion(w, frame.region);
    w.f64(frame.timestamp_s).u64(frame.sequence).u8(frame.truth ? 1 : 0);
    if (frame.truth) {
        const FrameTruth &t = *frame.truth;
        w.u8(t.star_visible ? 1 : 0).f64(t.star_x_px).f64(t.star_y_px).f64(t.table_rotation_deg).f64(t.table_tilt_deg);
    }
    w.u32(static_cast<std::uint32_t>(frame.pixels.size())).pixels(frame.pixels).f64(clock_s);
    return w.take();
}

Frame decodeFrame(PayloadView payload, double &clock_s)
{
    PayloadReader r(payload, "Frame");
    Frame frame;
    frame.region = readRegion(r);
    if (frame.region.width < 0 || frame.region.height < 0)
        r.fail("negative region size " + std::to_string(frame.region.width) + " x "
               + std::to_string(frame.region.height));
    frame.timestamp_s = r.f64();
    frame.sequence = r.u64();
    if (r.flag()) {
        FrameTruth t;
        t.star_visible = r.flag();
        t.star_x_px = r.f64();
        t.star_y_px = r.f64();
        t.table_rotation_deg = r.f64();
        t.table_tilt_deg = r.f64();
        frame.truth = t;
    }
    const std::uint32_t count = r.u32();
    const auto expected = static_cast<std::uint64_t>(frame.region.width) * static_cast<std::uint64_t>(frame.region.height);
    if (count != expected)
        r.fail(std::to_string(count) + " pixels for a region of " + std::to_string(frame.region.width) + " x "
               + std::to_string(frame.region.height));
    r.pixels(count, frame.pixels);
    clock_s = r.f64();
    r.finish();
    return frame;
}

Payload encodeAttitude(const AttitudeSample &s, double clock_s)
{
    PayloadWriter w;
    w.f64(s.timestamp_s).f64(s.q_w).f64(s.q_x).f64(s.q_y).f64(s.q_z).i32(toI32(s.star_count)).u8(s.valid ? 1 : 0);
    w.u8(s.true_q_wxyz ? 1 : 0);
    if (s.true_q_wxyz)
        for (double q : *s.true_q_wxyz)
            w.f64(q);
    w.f64(clock_s);
    return w.take();
}

AttitudeSample decodeAttitude(PayloadView payload, double &clock_s)
{
    PayloadReader r(payload, "Attitude");
    AttitudeSample s;
    s.timestamp_s = r.f64();
    s.q_w = r.f64();
    s.q_x = r.f64();
    s.q_y = r.f64();
    s.q_z = r.f64();
    s.star_count = r.i32();
    s.valid = r.flag();
    if (r.flag()) {
        std::array<double, 4> q{};
        for (double &v : q)
            v = r.f64();
        s.true_q_wxyz = q;
    }
    clock_s = r.f64();
    r.finish();
    return s;
}

Payload encodeError(const ErrorReply &error)
{
    const std::string text = error.text.substr(0, kMaxErrorText);
    PayloadWriter w;
    w.u16(static_cast<std::uint16_t>(error.code)).u32(static_cast<std::uint32_t>(text.size()));
    w.bytes({reinterpret_cast<const std::uint8_t *>(text.data()), text.size()});
    return w.take();
}

ErrorReply decodeError(PayloadView payload)
{
    PayloadReader r(payload, "Error");
    ErrorReply e;
    e.code = static_cast<ErrorCode>(r.u16());
    const std::uint32_t length = r.u32();
    if (length > kMaxErrorText)
        r.fail("a text of " + std::to_string(length) + " bytes exceeds the limit of " + std::to_string(kMaxErrorText));
    const auto text = r.bytes(length);
    e.text.assign(reinterpret_cast<const char *>(text.data()), text.size());
    r.finish();
    return e;
}

} // namespace starbench::hal::remote
