#include "genicam_fake.h"

#include "hal/camera/genicam_device.h"
#include "hal/sim/background_model.h"
#include "hal/sim/fast_random.h"
#include "hal/sim/spot_renderer.h"

#include <arv.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

extern char **environ;

namespace starbench::test {

std::string fakeCameraExecutable() { return STARBENCH_ARV_FAKE_CAMERA; }

hal::GenicamConversionGain fakeConversionGain() { return {4.0, 1.0, hal::GenicamGainScale::Linear}; }

hal::GenicamConfig starFakeConfig(const std::string &serial)
{
    hal::GenicamConfig c;
    c.device = serial;
    c.field_of_view_deg = 8.0;
    c.pixel_format = "Mono16";
    c.region = hal::GenicamRegion{0, 0, 256, 256};
    c.exposure_ms = 10.0;
    c.gain = 4.0;  // 1 e-/ADU
    c.conversion_gain = fakeConversionGain();
    c.frame_rate_hz = 40.0;
    c.frame_timeout_ms = 1000;
    return c;
}

hal::GenicamConfig stockFakeConfig(const std::string &serial)
{
    hal::GenicamConfig c;
    c.device = serial;
    c.field_of_view_deg = 20.0;
    c.pixel_format = "Mono16";
    c.region = hal::GenicamRegion{0, 0, 512, 512};
    c.exposure_ms = 10.0;
    c.gain = 4.0;  // GainRaw 0 .. 10: 1 e-/ADU
    c.conversion_gain = fakeConversionGain();
    c.frame_rate_hz = 50.0;
    c.frame_timeout_ms = 1000;
    return c;
}

bool isWholeRamp(const hal::Frame &f)
{
    const int w = f.region.width;
    for (int y = 1; y < f.region.height; ++y)
        for (int x = 0; x + 1 < w; ++x)
            if (f.pixels[static_cast<std::size_t>(y) * w + x] != f.pixels[static_cast<std::size_t>(y - 1) * w + x + 1])
                return false;
    return true;
}

std::string fakeSerial(const std::string &tag) { return "SB" + tag + std::to_string(::getpid()); }

bool waitForCamera(const std::string &serial, double timeout_s)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        for (const hal::GenicamDeviceInfo &d : hal::listGenicamDevices())
            if (d.serial == serial)
                return true;
    }
    return false;
}

FakeCameraProcess::FakeCameraProcess(std::string serial, double lost_packets_per_thousand) : serial_(std::move(serial))
{
    const std::string exe = fakeCameraExecutable();
    const std::string ratio = std::to_string(lost_packets_per_thousand);
    std::vector<std::string> args{exe, "-i", "127.0.0.1", "-s", serial_};
    if (lost_packets_per_thousand > 0.0) {
        args.push_back("-r");
        args.push_back(ratio);
    }
    std::vector<char *> argv;
    for (std::string &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    const int rc = posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
    if (!waitForCamera(serial_, 10.0)) {
        kill();
        throw std::runtime_error(exe + " -s " + serial_ + " was not discovered on 127.0.0.1 within 10 s");
    }
}

FakeCameraProcess::~FakeCameraProcess() { kill(); }

void FakeCameraProcess::kill()
{
    if (pid_ <= 0)
        return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
}

struct StarFakeCamera::State {
    ArvGvFakeCamera *gv = nullptr;
    mutable std::mutex mutex;
    FakeStar star;
    hal::sim::DetectorConfig detector;
    hal::sim::SpotConfig spot;
    std::unique_ptr<hal::sim::SpotRenderer> renderer;
    int renderer_width = 0;
    int renderer_height = 0;
    hal::sim::Xoshiro256pp rng{12345};
    std::vector<std::uint16_t> pixels;
    std::atomic<std::uint64_t> frames{0};
    std::filesystem::path xml_path;
    // The pulse train on Line0.
    std::thread pulser;
    std::mutex pulse_mutex;
    std::condition_variable pulse_stop_changed;
    bool pulse_stop = false;
    std::atomic<std::uint64_t> pulses{0};
};

namespace {

constexpr ArvPixelFormat kMono12p = 0x010C0047u;  // PFNC; not among Aravis 0.8.26's names
// GigE Vision bootstrap register "GVCP Capability" and its PacketResend bit.
constexpr std::uint32_t kGvcpCapabilityRegister = 0x0934;
constexpr std::uint32_t kGvcpCapabilityPacketResend = 1u << 2;

// Replaces the text of the first <Value> after `from` (the value of an EnumEntry).
void replaceNextValue(std::string &xml, std::size_t from, const std::string &value)
{
    const std::size_t open = xml.find("<Value>", from);
    const std::size_t close = xml.find("</Value>", open);
    if (from == std::string::npos || open == std::string::npos || close == std::string::npos)
        throw std::runtime_error("the fake camera's GenICam XML has no EnumEntry value where expected");
    xml.replace(open + 7, close - open - 7, value);
}

// The stock fake's GenICam XML with Mono12 and Mono12p offered, and Line0 optionally
// routed to the trigger register the fake reads (the value of its Software source).
std::string starFakeXml(const StarFakeOptions &options)
{
    ArvFakeCamera *stock = arv_fake_camera_new("SBXML");
    std::size_t size = 0;
    const char *text = arv_fake_camera_get_genicam_xml(stock, &size);
    std::string xml = text ? std::string(text, size) : std::string();
    g_object_unref(stock);
    const std::size_t enumeration = xml.find("<Enumeration Name=\"PixelFormat\"");
    const std::size_t value_register = xml.find("<pValue>PixelFormatRegister</pValue>", enumeration);
    if (enumeration == std::string::npos || value_register == std::string::npos)
        throw std::runtime_error("the fake camera's GenICam XML has no PixelFormat enumeration");
    xml.insert(value_register, "<EnumEntry Name=\"Mono12\" NameSpace=\"Standard\"><Value>" + std::to_string(ARV_PIXEL_FORMAT_MONO_12)
                                   + "</Value></EnumEntry>\n<EnumEntry Name=\"Mono12p\" NameSpace=\"Standard\"><Value>"
                                   + std::to_string(kMono12p) + "</Value></EnumEntry>\n");
    if (options.line0_pulsed_by_test) {
        const std::size_t source = xml.find("<Enumeration Name=\"TriggerSource\"");
        replaceNextValue(xml, xml.find("<EnumEntry Name=\"Line0\"", source), "1");
        replaceNextValue(xml, xml.find("<EnumEntry Name=\"Software\"", source), "0");
    }
    return xml;
}

// The fake camera's fill pattern: called in its streaming thread with a buffer whose
// image part (size, offsets, format) it has set and whose data it will send as it is.
// The buffer was allocated for the whole payload (width x height x the format's bytes).
void renderStar(ArvBuffer *buffer, void *data, guint32 exposure_time_us, guint32 gain, ArvPixelFormat pixel_format)
{
    auto &s = *static_cast<StarFakeCamera::State *>(data);
    const int width = arv_buffer_get_image_width(buffer);
    const int height = arv_buffer_get_image_height(buffer);
    const int x0 = arv_buffer_get_image_x(buffer);
    const int y0 = arv_buffer_get_image_y(buffer);
    if (width < 1 || height < 1)
        return;
    const std::scoped_lock lock(s.mutex);
    const int sensor_w = x0 + width;
    const int sensor_h = y0 + height;
    if (!s.renderer || s.renderer_width < sensor_w || s.renderer_height < sensor_h) {
        s.renderer = std::make_unique<hal::sim::SpotRenderer>(s.detector, s.spot, sensor_w, sensor_h, 7);
        s.renderer_width = sensor_w;
        s.renderer_height = sensor_h;
    }
    hal::sim::ExposureScene scene;
    scene.exposure_s = exposure_time_us * 1e-6;
    scene.gain_e_per_adu = fakeConversionGain().ePerAduAt(std::max(1.0, static_cast<double>(gain)));
    scene.stars.push_back({s.star.x_px, s.star.y_px, s.star.photons_per_s * scene.exposure_s});
    const hal::sim::AliasTable background = hal::sim::makeBackgroundTable(s.renderer->backgroundLevel(scene));
    s.renderer->render(scene, {x0, y0, width, height}, background, s.pixels, s.rng);
    auto *out = static_cast<std::uint8_t *>(const_cast<void *>(arv_buffer_get_data(buffer, nullptr)));
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (pixel_format == ARV_PIXEL_FORMAT_MONO_16) {
        for (std::size_t i = 0; i < n; ++i) {
            out[2 * i] = static_cast<std::uint8_t>(s.pixels[i] & 0xFF);
            out[2 * i + 1] = static_cast<std::uint8_t>(s.pixels[i] >> 8);
        }
    } else if (pixel_format == ARV_PIXEL_FORMAT_MONO_12) {
        // A 12-bit ADC's top bits of the 16-bit render, in 16-bit little-endian containers.
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint16_t v = static_cast<std::uint16_t>(s.pixels[i] >> 4);
            out[2 * i] = static_cast<std::uint8_t>(v & 0xFF);
            out[2 * i + 1] = static_cast<std::uint8_t>(v >> 8);
        }
    } else if (pixel_format == kMono12p) {
        // PFNC Mono12p: pixel pairs in 3 bytes, least significant bits first.
        for (std::size_t i = 0; i < n; i += 2) {
            const std::uint16_t a = static_cast<std::uint16_t>(s.pixels[i] >> 4);
            const std::uint16_t b = i + 1 < n ? static_cast<std::uint16_t>(s.pixels[i + 1] >> 4) : 0;
            std::uint8_t *o = out + 3 * (i / 2);
            o[0] = static_cast<std::uint8_t>(a & 0xFF);
            o[1] = static_cast<std::uint8_t>((a >> 8) | ((b & 0x0F) << 4));
            if (i + 1 < n)
                o[2] = static_cast<std::uint8_t>(b >> 4);
        }
    } else if (pixel_format == ARV_PIXEL_FORMAT_MONO_8) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = static_cast<std::uint8_t>(std::min<std::uint16_t>(s.pixels[i] >> 8, 255));
    }
    ++s.frames;
}

} // namespace

StarFakeCamera::StarFakeCamera(std::string serial, FakeStar star, hal::sim::DetectorConfig detector,
                               hal::sim::SpotConfig spot, StarFakeOptions options)
    : serial_(std::move(serial)), state_(std::make_unique<State>())
{
    state_->star = star;
    state_->detector = detector;
    state_->spot = spot;
    state_->xml_path = std::filesystem::temp_directory_path() / ("starbench-fake-" + serial_ + ".xml");
    std::ofstream(state_->xml_path) << starFakeXml(options);
    state_->gv = arv_gv_fake_camera_new_full("127.0.0.1", serial_.c_str(), state_->xml_path.c_str());
    if (!state_->gv || !arv_gv_fake_camera_is_running(state_->gv)) {
        if (state_->gv)
            g_object_unref(state_->gv);
        std::filesystem::remove(state_->xml_path);
        throw std::runtime_error("the in-process fake camera " + serial_ + " cannot listen on 127.0.0.1");
    }
    ArvFakeCamera *fake = arv_gv_fake_camera_get_fake_camera(state_->gv);
    arv_fake_camera_set_fill_pattern(fake, renderStar, state_.get());
    if (options.advertise_packet_resend)
        arv_fake_camera_write_register(fake, kGvcpCapabilityRegister, kGvcpCapabilityPacketResend);
    if (!waitForCamera(serial_, 10.0))
        throw std::runtime_error("the in-process fake camera " + serial_ + " was not discovered within 10 s");
}

StarFakeCamera::~StarFakeCamera()
{
    stopPulses();
    g_object_unref(state_->gv);  // stops its thread before the state goes
    std::error_code ignored;
    std::filesystem::remove(state_->xml_path, ignored);
}

const FakeStar &StarFakeCamera::star() const { return state_->star; }

void StarFakeCamera::setStar(FakeStar star)
{
    const std::scoped_lock lock(state_->mutex);
    state_->star = star;
}

void StarFakeCamera::setLostPacketRatio(double ratio) { g_object_set(state_->gv, "gvsp-lost-ratio", ratio, nullptr); }

std::uint64_t StarFakeCamera::framesRendered() const { return state_->frames; }

void StarFakeCamera::setTriggerFrequency(double frequency_hz)
{
    arv_fake_camera_set_trigger_frequency(arv_gv_fake_camera_get_fake_camera(state_->gv), frequency_hz);
}

void StarFakeCamera::writeRegister(std::uint32_t address, std::uint32_t value)
{
    arv_fake_camera_write_register(arv_gv_fake_camera_get_fake_camera(state_->gv), address, value);
}

void StarFakeCamera::pulseLine0()
{
    writeRegister(ARV_FAKE_CAMERA_REGISTER_TRIGGER_SOFTWARE, 1);
    ++state_->pulses;
}

void StarFakeCamera::startPulses(double rate_hz)
{
    stopPulses();
    state_->pulse_stop = false;
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    state_->pulser = std::thread([this, period] {
        // Each pulse a period after the last one was sent: a pulse the host's scheduling
        // delays makes that one interval longer, never a burst of catch-up pulses closer
        // than the period (which a pulse generator would never send).
        std::unique_lock lock(state_->pulse_mutex);
        while (!state_->pulse_stop_changed.wait_for(lock, period, [this] { return state_->pulse_stop; }))
            pulseLine0();
    });
}

void StarFakeCamera::stopPulses()
{
    if (!state_->pulser.joinable())
        return;
    {
        const std::scoped_lock lock(state_->pulse_mutex);
        state_->pulse_stop = true;
    }
    state_->pulse_stop_changed.notify_all();
    state_->pulser.join();
}

std::uint64_t StarFakeCamera::pulsesSent() const { return state_->pulses; }

} // namespace starbench::test
