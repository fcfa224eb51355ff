// te-single end to end through a real GigE Vision stack: this program hosts an in-process
// Aravis fake camera whose frames show a star (hal/sim's spot renderer), writes the shipped
// resources/benches/genicam-fake.json with the camera's serial, and runs
// `starbench run te-single` on it; the star is found and measured at every position.
#include "genicam_fake.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace starbench::test {
namespace {

struct Result {
    int exit_code = -1;
    std::string output;
};

Result runStarbench(const std::string &args)
{
    Result r;
    const std::string command = std::string(STARBENCH_EXECUTABLE) + " " + args + " 2>&1";
    FILE *pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        return r;
    std::array<char, 4096> chunk{};
    while (std::fgets(chunk.data(), chunk.size(), pipe))
        r.output += chunk.data();
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string readText(const std::filesystem::path &path)
{
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(GenicamE2e, teSingleRunsOnTheShippedGenicamBenchWithAStarRenderingCamera)
{
    StarFakeCamera camera(fakeSerial("E"), FakeStar{256.3, 255.6, 2.0e6});
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("starbench-genicam-e2e-" + camera.serial());
    std::filesystem::create_directories(dir);
    std::string bench = readText(STARBENCH_BENCHES_DIR "/genicam-fake.json");
    const std::string shipped_device = "\"device\": \"GV01\"";
    const auto at = bench.find(shipped_device);
    ASSERT_NE(at, std::string::npos) << "the shipped bench names its camera as " << shipped_device;
    bench.replace(at, shipped_device.size(), "\"device\": \"" + camera.serial() + "\"");
    const std::filesystem::path bench_path = dir / "genicam.json";
    std::ofstream(bench_path) << bench;
    const std::filesystem::path session = dir / "te-single.starbench";
    std::filesystem::remove_all(session);

    const Result run = runStarbench("run te-single --bench " + bench_path.string()
                                    + " --param te_single.positions=2 --param te_single.captures=20"
                                      " --param te_single.field_fraction=0.02 --acquisition-window 128 --out "
                                    + session.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("genicam"), std::string::npos) << run.output;
    EXPECT_GE(camera.framesRendered(), 40u);

    const Result analysis = runStarbench("analyze " + session.string() + " --json");
    ASSERT_EQ(analysis.exit_code, 0) << analysis.output;
    EXPECT_NE(analysis.output.find("\"te_single\""), std::string::npos) << analysis.output;
    EXPECT_NE(analysis.output.find("\"positions\": 2"), std::string::npos) << analysis.output;
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace starbench::test
