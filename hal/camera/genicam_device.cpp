#include "hal/camera/genicam_device.h"

#include "core/json/json_error.h"
#include "hal/api/device_fault.h"
#include "hal/camera/genicam_pixels.h"

#include <arv.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <cmath>
#include <sstream>

namespace starbench::hal {
namespace {

// PFNC Mono12p; Aravis 0.8.26's enums name only the GigE Vision Mono12Packed.
constexpr ArvPixelFormat kMono12p = 0x010C0047u;

std::string text(const char *s) { return s ? std::string(s) : std::string(); }


// Takes a GError out of a call: its message, and the error freed.
struct ErrorSlot {
    GError *error = nullptr;
    ~ErrorSlot() { clear(); }
    GError **out() { clear(); return &error; }
    explicit operator bool() const { return error != nullptr; }
    std::string message() const { return error ? text(error->message) : std::string(); }
    void clear()
    {
        if (error)
            g_error_free(error);
        error = nullptr;
    }
};

std::string statusName(ArvBufferStatus status)
{
    switch (status) {
    case ARV_BUFFER_STATUS_SUCCESS: return "success";
    case ARV_BUFFER_STATUS_CLEARED: return "cleared";
    case ARV_BUFFER_STATUS_TIMEOUT: return "timeout (not every packet came in time)";
    case ARV_BUFFER_STATUS_MISSING_PACKETS: return "missing packets";
    case ARV_BUFFER_STATUS_WRONG_PACKET_ID: return "wrong packet id";
    case ARV_BUFFER_STATUS_SIZE_MISMATCH: return "size mismatch (the image does not fit the buffer)";
    case ARV_BUFFER_STATUS_FILLING: return "still filling";
    case ARV_BUFFER_STATUS_ABORTED: return "aborted";
    default: break;
    }
    return "unknown status " + std::to_string(static_cast<int>(status));
}

std::string formatName(ArvPixelFormat format)
{
    if (format == ARV_PIXEL_FORMAT_MONO_8)
        return "Mono8";
    if (format == ARV_PIXEL_FORMAT_MONO_12)
        return "Mono12";
    if (format == kMono12p)
        return "Mono12p";
    if (format == ARV_PIXEL_FORMAT_MONO_12_PACKED)
        return "Mono12Packed";
    if (format == ARV_PIXEL_FORMAT_MONO_16)
        return "Mono16";
    std::ostringstream s;
    s << "0x" << std::hex << format;
    return s.str();
}

void onControlLost(ArvDevice * /*device*/, gpointer lost_flag)
{
    static_cast<std::atomic<bool> *>(lost_flag)->store(true);
}

} // namespace

struct GenicamDevice::Handles {
    ArvCamera *camera = nullptr;
    ArvStream *stream = nullptr;
    std::atomic<bool> lost{false};
    gulong lost_handler = 0;
    std::thread drainer;
    std::atomic<bool> stop{false};
    // The latest complete frame, held out of the pool until a newer one replaces it.
    mutable std::mutex slot_mutex;
    std::condition_variable slot_changed;
    ArvBuffer *latest = nullptr;
    std::uint64_t latest_sequence = 0;
    bool latest_read = false;  // a capture has had it
    std::uint64_t sequence = 0;
    std::uint64_t skipped = 0;
    std::uint64_t superseded = 0;
    std::string last_skip_status;
};

std::vector<GenicamDeviceInfo> listGenicamDevices()
{
    arv_update_device_list();
    std::vector<GenicamDeviceInfo> devices;
    for (unsigned i = 0; i < arv_get_n_devices(); ++i)
        devices.push_back({text(arv_get_device_id(i)), text(arv_get_device_serial_nbr(i)), text(arv_get_device_address(i)),
                           text(arv_get_device_vendor(i)), text(arv_get_device_model(i)),
                           text(arv_get_device_protocol(i))});
    return devices;
}

GenicamDevice::GenicamDevice(const std::string &device) : h_(std::make_unique<Handles>())
{
    const std::vector<GenicamDeviceInfo> seen = listGenicamDevices();
    std::string open_name = device;
    info_.id = device;
    for (const GenicamDeviceInfo &d : seen)
        if (d.id == device || d.serial == device || d.address == device) {
            info_ = d;
            open_name = d.id;
            break;
        }
    ErrorSlot error;
    h_->camera = arv_camera_new(open_name.c_str(), error.out());
    if (!h_->camera) {
        std::string known;
        for (const GenicamDeviceInfo &d : seen)
            known += (known.empty() ? "" : "; ") + d.id + " (serial " + d.serial + ", " + d.address + ")";
        throw DeviceFault("genicam " + device + ": no camera answers to that id, serial number or address ("
                              + (error ? error.message() : std::string("not found")) + "); cameras seen: "
                              + (known.empty() ? std::string("none") : known),
                          DeviceFaultKind::Unreachable);
    }
    if (info_.serial.empty())
        info_.serial = text(arv_camera_get_device_serial_number(h_->camera, error.out()));
    if (info_.model.empty())
        info_.model = text(arv_camera_get_model_name(h_->camera, error.out()));
    if (info_.protocol.empty())
        info_.protocol = arv_camera_is_gv_device(h_->camera) ? "GigEVision" : (arv_camera_is_uv_device(h_->camera) ? "USB3Vision" : "");
    if (info_.address.empty())
        info_.address = device;
    h_->lost_handler = g_signal_connect(arv_camera_get_device(h_->camera), "control-lost", G_CALLBACK(onControlLost),
                                        &h_->lost);
}

GenicamDevice::~GenicamDevice()
{
    stopStream();
    if (h_->camera) {
        g_signal_handler_disconnect(arv_camera_get_device(h_->camera), h_->lost_handler);
        g_object_unref(h_->camera);
    }
}

std::string GenicamDevice::describe() const
{
    return "genicam " + info_.id + " (" + (info_.protocol.empty() ? std::string("?") : info_.protocol) + " " + info_.address + ")";
}

bool GenicamDevice::hasFeature(const std::string &feature) const
{
    ErrorSlot error;
    return arv_camera_is_feature_available(h_->camera, feature.c_str(), error.out()) && !error;
}

std::optional<std::string> GenicamDevice::firstFeature(std::initializer_list<const char *> candidates) const
{
    for (const char *feature : candidates)
        if (hasFeature(feature))
            return std::string(feature);
    return std::nullopt;
}

namespace {

// Integer-typed GenICam nodes (IInteger) take integers; Float nodes doubles.
bool isIntegerFeature(ArvCamera *camera, const std::string &feature)
{
    ArvGcNode *node = arv_device_get_feature(arv_camera_get_device(camera), feature.c_str());
    return node && ARV_IS_GC_INTEGER(node) && !ARV_IS_GC_FLOAT(node);
}

} // namespace

double GenicamDevice::floatValue(const std::string &feature) const
{
    ErrorSlot error;
    const double value = isIntegerFeature(h_->camera, feature)
                             ? static_cast<double>(arv_camera_get_integer(h_->camera, feature.c_str(), error.out()))
                             : arv_camera_get_float(h_->camera, feature.c_str(), error.out());
    if (error)
        throw DeviceFault(describe() + ": cannot read " + feature + ": " + error.message());
    return value;
}

std::int64_t GenicamDevice::integerValue(const std::string &feature) const
{
    ErrorSlot error;
    const std::int64_t value = arv_camera_get_integer(h_->camera, feature.c_str(), error.out());
    if (error)
        throw DeviceFault(describe() + ": cannot read " + feature + ": " + error.message());
    return value;
}

std::string GenicamDevice::enumValue(const std::string &feature) const
{
    ErrorSlot error;
    const std::string value = text(arv_camera_get_string(h_->camera, feature.c_str(), error.out()));
    if (error)
        throw DeviceFault(describe() + ": cannot read " + feature + ": " + error.message());
    return value;
}

std::vector<std::string> GenicamDevice::enumEntries(const std::string &feature) const
{
    ErrorSlot error;
    guint n = 0;
    const char **entries = arv_camera_dup_available_enumerations_as_strings(h_->camera, feature.c_str(), &n, error.out());
    std::vector<std::string> out;
    for (guint i = 0; entries && i < n; ++i)
        out.push_back(text(entries[i]));
    g_free(entries);
    if (error)
        throw DeviceFault(describe() + ": cannot list " + feature + ": " + error.message());
    return out;
}

std::pair<double, double> GenicamDevice::numberLimits(const std::string &feature) const
{
    if (!hasFeature(feature))
        throw DeviceFault(describe() + ": the device has no " + feature + " feature");
    ErrorSlot error;
    double min = 0.0, max = 0.0;
    if (isIntegerFeature(h_->camera, feature)) {
        gint64 imin = 0, imax = 0;
        arv_camera_get_integer_bounds(h_->camera, feature.c_str(), &imin, &imax, error.out());
        min = static_cast<double>(imin);
        max = static_cast<double>(imax);
    } else {
        arv_camera_get_float_bounds(h_->camera, feature.c_str(), &min, &max, error.out());
    }
    if (error)
        throw DeviceFault(describe() + ": cannot read the limits of " + feature + ": " + error.message());
    return {min, max};
}

GenicamFeatureReply GenicamDevice::setNumber(const std::string &feature, double value)
{
    const auto [min, max] = numberLimits(feature);
    GenicamFeatureReply reply{feature, value, 0.0, min, max};
    const bool integer = isIntegerFeature(h_->camera, feature);
    ErrorSlot error;
    if (!std::isfinite(value) || value < reply.min || value > reply.max)
        throw DeviceFault(describe() + ": " + feature + " " + json::formatNumber(value) + " is outside the device's limits "
                          + json::formatNumber(reply.min) + " .. " + json::formatNumber(reply.max));
    if (integer)
        arv_camera_set_integer(h_->camera, feature.c_str(), std::llround(value), error.out());
    else
        arv_camera_set_float(h_->camera, feature.c_str(), value, error.out());
    if (error)
        throw DeviceFault(describe() + ": the device refuses " + feature + " = " + json::formatNumber(value) + ": " + error.message());
    reply.applied = floatValue(feature);
    return reply;
}

void GenicamDevice::setEnum(const std::string &feature, const std::string &value)
{
    if (!hasFeature(feature))
        throw DeviceFault(describe() + ": the device has no " + feature + " feature (asked " + value + ")");
    ErrorSlot error;
    arv_camera_set_string(h_->camera, feature.c_str(), value.c_str(), error.out());
    if (error) {
        std::string offered;
        for (const std::string &entry : enumEntries(feature))
            offered += (offered.empty() ? "" : ", ") + entry;
        throw DeviceFault(describe() + ": the device refuses " + feature + " = " + value + " (offered: " + offered + "): "
                          + error.message());
    }
}

void GenicamDevice::execute(const std::string &command)
{
    ErrorSlot error;
    arv_camera_execute_command(h_->camera, command.c_str(), error.out());
    if (error)
        throw DeviceFault(describe() + ": the device refuses the command " + command + ": " + error.message(),
                          h_->lost ? DeviceFaultKind::Unreachable : DeviceFaultKind::Failed);
}

void GenicamDevice::startStream(int buffer_count)
{
    stopStream();
    ErrorSlot error;
    const guint payload = arv_camera_get_payload(h_->camera, error.out());
    if (error || payload == 0)
        throw DeviceFault(describe() + ": cannot read PayloadSize: " + (error ? error.message() : std::string("0 bytes")));
    h_->stream = arv_camera_create_stream(h_->camera, nullptr, nullptr, error.out());
    if (!h_->stream)
        throw DeviceFault(describe() + ": cannot open a stream: " + error.message());
    for (int i = 0; i < buffer_count; ++i)
        arv_stream_push_buffer(h_->stream, arv_buffer_new_allocate(payload));
    arv_camera_set_acquisition_mode(h_->camera, ARV_ACQUISITION_MODE_CONTINUOUS, error.out());
    if (!error)
        arv_camera_start_acquisition(h_->camera, error.out());
    if (error) {
        const std::string why = error.message();
        g_object_unref(h_->stream);
        h_->stream = nullptr;
        throw DeviceFault(describe() + ": the device refuses AcquisitionMode Continuous / AcquisitionStart: " + why);
    }
    h_->stop = false;
    h_->drainer = std::thread([this] { drain(); });
}

void GenicamDevice::drain()
{
    while (!h_->stop) {
        ArvBuffer *buffer = arv_stream_timeout_pop_buffer(h_->stream, 50000);
        if (!buffer)
            continue;
        const ArvBufferStatus status = arv_buffer_get_status(buffer);
        const std::scoped_lock lock(h_->slot_mutex);
        if (status != ARV_BUFFER_STATUS_SUCCESS || arv_buffer_get_payload_type(buffer) != ARV_BUFFER_PAYLOAD_TYPE_IMAGE) {
            ++h_->skipped;
            h_->last_skip_status = status == ARV_BUFFER_STATUS_SUCCESS ? std::string("not an image payload") : statusName(status);
            arv_stream_push_buffer(h_->stream, buffer);
            continue;
        }
        if (h_->latest) {
            if (!h_->latest_read)
                ++h_->superseded;
            arv_stream_push_buffer(h_->stream, h_->latest);
        }
        h_->latest = buffer;
        h_->latest_read = false;
        h_->latest_sequence = ++h_->sequence;
        h_->slot_changed.notify_all();
    }
}

void GenicamDevice::stopStream()
{
    if (!h_->stream)
        return;
    h_->stop = true;
    if (h_->drainer.joinable())
        h_->drainer.join();
    ErrorSlot error;
    if (!h_->lost)
        arv_camera_stop_acquisition(h_->camera, error.out());
    {
        const std::scoped_lock lock(h_->slot_mutex);
        if (h_->latest)
            arv_stream_push_buffer(h_->stream, h_->latest);
        h_->latest = nullptr;
    }
    g_object_unref(h_->stream);  // stops its thread and frees its buffers
    h_->stream = nullptr;
}

bool GenicamDevice::streaming() const { return h_->stream != nullptr; }

std::uint64_t GenicamDevice::lastSequence() const
{
    const std::scoped_lock lock(h_->slot_mutex);
    return h_->sequence;
}

std::optional<GenicamImage> GenicamDevice::nextImage(std::uint64_t after_sequence, std::chrono::microseconds timeout)
{
    if (!h_->stream)
        throw DeviceFault(describe() + ": no stream is open");
    ArvBuffer *buffer = nullptr;
    GenicamImage image;
    {
        std::unique_lock lock(h_->slot_mutex);
        const bool ready = h_->slot_changed.wait_for(lock, timeout, [&] {
            return h_->lost || (h_->latest != nullptr && h_->latest_sequence > after_sequence);
        });
        if (!ready || h_->latest == nullptr || h_->latest_sequence <= after_sequence)
            return std::nullopt;
        buffer = h_->latest;  // taken out of the slot while it is read
        h_->latest = nullptr;
        image.sequence = h_->latest_sequence;
    }
    image.complete = true;
    image.status = "success";
    image.frame_id = arv_buffer_get_frame_id(buffer);
    image.device_timestamp_ns = arv_buffer_get_timestamp(buffer);
    const std::uint64_t received_ns = arv_buffer_get_system_timestamp(buffer);
    const std::int64_t now_ns = g_get_real_time() * 1000;
    image.received_ago_s =
        received_ns > 0 ? std::max(0.0, static_cast<double>(now_ns - static_cast<std::int64_t>(received_ns)) * 1e-9) : 0.0;
    image.x = arv_buffer_get_image_x(buffer);
    image.y = arv_buffer_get_image_y(buffer);
    image.width = arv_buffer_get_image_width(buffer);
    image.height = arv_buffer_get_image_height(buffer);
    image.pixel_format = formatName(arv_buffer_get_image_pixel_format(buffer));
    size_t size = 0;
    const auto *data = static_cast<const std::uint8_t *>(arv_buffer_get_image_data(buffer, &size));
    try {
        image.pixels = unpackGenicamPixels(image.pixel_format, data, size, image.width, image.height);
    } catch (const std::invalid_argument &e) {
        image.complete = false;
        image.status = e.what();
    }
    const std::scoped_lock lock(h_->slot_mutex);
    if (h_->latest == nullptr) {  // nothing newer came meanwhile: keep it as the latest
        h_->latest = buffer;
        h_->latest_read = true;
    } else {
        arv_stream_push_buffer(h_->stream, buffer);
    }
    return image;
}

GenicamStreamCounters GenicamDevice::counters() const
{
    GenicamStreamCounters c;
    {
        const std::scoped_lock lock(h_->slot_mutex);
        c.skipped = h_->skipped;
        c.superseded = h_->superseded;
        c.last_skip_status = h_->last_skip_status;
    }
    if (!h_->stream)
        return c;
    if (ARV_IS_GV_STREAM(h_->stream)) {  // Aravis turns resends off for a device without the capability
        ArvGvStreamPacketResend resend = ARV_GV_STREAM_PACKET_RESEND_NEVER;
        g_object_get(h_->stream, "packet-resend", &resend, nullptr);
        c.resend_enabled = resend != ARV_GV_STREAM_PACKET_RESEND_NEVER;
    }
    const guint n = arv_stream_get_n_infos(h_->stream);
    for (guint i = 0; i < n; ++i) {
        if (arv_stream_get_info_type(h_->stream, i) != G_TYPE_UINT64)
            continue;
        const std::string name = text(arv_stream_get_info_name(h_->stream, i));
        const std::uint64_t value = arv_stream_get_info_uint64(h_->stream, i);
        if (name == "n_completed_buffers")
            c.completed = value;
        else if (name == "n_failures")
            c.failures = value;
        else if (name == "n_underruns")
            c.underruns = value;
        else if (name == "n_missing_frames")
            c.missing_frames = value;
        else if (name == "n_missing_packets")
            c.missing_packets = value;
        else if (name == "n_resend_requests")
            c.resend_requests = value;
        else if (name == "n_resent_packets")
            c.resent_packets = value;
    }
    return c;
}

bool GenicamDevice::lost() const { return h_->lost; }

bool GenicamDevice::probe()
{
    if (h_->lost)
        return false;
    ErrorSlot error;
    guint32 value = 0;
    if (!arv_device_read_register(arv_camera_get_device(h_->camera), 0, &value, error.out()) || error)
        h_->lost = true;
    return !h_->lost;
}

} // namespace starbench::hal
