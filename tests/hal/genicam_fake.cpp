#include "genicam_fake.h"

#include "hal/camera/genicam_device.h"
#include "hal/sim/background_model.h"
#include "hal/sim/fast_random.h"
#include "hal/sim/spot_renderer.h"

#include <arv.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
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

hal::GenicamConfig stockFakeConfig(const std::string &serial)
{
    hal::GenicamConfig c;
    c.device = serial;
    c.field_of_view_deg = 20.0;
    c.pixel_format = "Mono16";
    c.region = hal::GenicamRegion{0, 0, 512, 512};
    c.exposure_ms = 10.0;
    c.gain = 1.0;  // GainRaw 0 .. 10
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
};

namespace {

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
    scene.gain_e_per_adu = std::max(1.0, static_cast<double>(gain));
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
    } else if (pixel_format == ARV_PIXEL_FORMAT_MONO_8) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = static_cast<std::uint8_t>(std::min<std::uint16_t>(s.pixels[i] >> 8, 255));
    }
    ++s.frames;
}

} // namespace

StarFakeCamera::StarFakeCamera(std::string serial, FakeStar star, hal::sim::DetectorConfig detector,
                               hal::sim::SpotConfig spot)
    : serial_(std::move(serial)), state_(std::make_unique<State>())
{
    state_->star = star;
    state_->detector = detector;
    state_->spot = spot;
    state_->gv = arv_gv_fake_camera_new("127.0.0.1", serial_.c_str());
    if (!state_->gv || !arv_gv_fake_camera_is_running(state_->gv)) {
        if (state_->gv)
            g_object_unref(state_->gv);
        throw std::runtime_error("the in-process fake camera " + serial_ + " cannot listen on 127.0.0.1");
    }
    arv_fake_camera_set_fill_pattern(arv_gv_fake_camera_get_fake_camera(state_->gv), renderStar, state_.get());
    if (!waitForCamera(serial_, 10.0))
        throw std::runtime_error("the in-process fake camera " + serial_ + " was not discovered within 10 s");
}

StarFakeCamera::~StarFakeCamera()
{
    g_object_unref(state_->gv);  // stops its thread before the state goes
}

const FakeStar &StarFakeCamera::star() const { return state_->star; }

void StarFakeCamera::setStar(FakeStar star)
{
    const std::scoped_lock lock(state_->mutex);
    state_->star = star;
}

void StarFakeCamera::setLostPacketRatio(double ratio) { g_object_set(state_->gv, "gvsp-lost-ratio", ratio, nullptr); }

std::uint64_t StarFakeCamera::framesRendered() const { return state_->frames; }

} // namespace starbench::test
