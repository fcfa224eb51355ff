#pragma once

#include "core/session/session_store.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <limits>
#include <sqlite3.h>
#include <stdexcept>
#include <stdlib.h>
#include <string>
#include <vector>

namespace starbench::session_testing {

// What an outside tool does: plain SQL on the file. Returns the engine's error, or "".
inline std::string runSql(const std::string &path, const std::string &statements)
{
    sqlite3 *db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
    char *message = nullptr;
    const int rc = sqlite3_exec(db, statements.c_str(), nullptr, nullptr, &message);
    std::string error = rc == SQLITE_OK ? "" : (message != nullptr ? message : "failed");
    sqlite3_free(message);
    sqlite3_close(db);
    return error;
}

// Runs `statements` with the guard `trigger` dropped and then put back as it was, as a
// careful outside tool would, so that only the data differs. Returns the error, or "".
inline std::string withoutGuard(const std::string &path, const std::string &trigger, const std::string &statements)
{
    sqlite3 *db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_stmt *saved = nullptr;
    sqlite3_prepare_v2(db, ("SELECT sql FROM sqlite_schema WHERE name = '" + trigger + "'").c_str(), -1, &saved,
                       nullptr);
    std::string definition;
    if (sqlite3_step(saved) == SQLITE_ROW)
        definition = reinterpret_cast<const char *>(sqlite3_column_text(saved, 0));
    sqlite3_finalize(saved);
    sqlite3_close(db);
    if (definition.empty())
        return "no trigger " + trigger;
    return runSql(path, "DROP TRIGGER " + trigger + "; " + statements + "; " + definition + ";");
}

// A fresh directory per test, removed afterwards.
class SessionTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "starbench-session-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr)
            throw std::runtime_error("mkdtemp failed");
        dir_ = pattern;
        storage_ = makeSqliteSessionStorage();
    }
    void TearDown() override
    {
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
    }
    std::string pathOf(const std::string &name) const { return (dir_ / name).string(); }

    std::filesystem::path dir_;
    std::unique_ptr<SessionStorage> storage_;
};

inline SessionHeader sampleHeader()
{
    SessionHeader h;
    h.identity.operator_name = "A. Operator";
    h.identity.uut_model = "ST-16";
    h.identity.uut_serial = "SN-0042";
    h.identity.uut_firmware = "3.1.4";
    h.identity.equipment = {{"turntable", "TT-7", "2026-03-31"},
                            {"collimator", "COL-2", "2025-12-01"},
                            {"13-star simulator", "SIM-13", "2028-02-29"}};
    h.identity.software_version = "0.9.0";
    h.identity.created_utc = "2025-06-01T08:00:00Z";
    h.procedure = "te-single";
    h.bench_json = R"({"bench":"sim","profile":{"detector.gain":2.5}})";
    h.plan_json = R"({"steps":[{"index":0}]})";
    h.run_options_json = R"({"max_retries":2})";
    return h;
}

// A step with `captures` centroids and `samples` attitude outputs; every value depends on
// the indices, so that a row read back in the wrong place shows.
inline StepRecords sampleStep(int step_index, int captures, int samples = 0)
{
    StepRecords s;
    s.outcome.step_index = step_index;
    s.outcome.status = StepStatus::Done;
    s.outcome.attempts = 1;
    s.outcome.readback_rotation_deg = 10.0 + step_index * 0.25;
    s.outcome.readback_tilt_deg = -5.0 + step_index * 0.125;
    s.outcome.started_s = 100.0 * step_index;
    s.outcome.finished_s = 100.0 * step_index + 42.5;
    for (int k = 0; k < captures; ++k) {
        CaptureRecord c;
        c.step_index = step_index;
        c.capture_index = k;
        c.timestamp_s = s.outcome.started_s + 0.1 * k;
        c.frame_sequence = static_cast<std::uint64_t>(step_index) * 100000u + static_cast<std::uint64_t>(k);
        c.x_px = 512.0 + step_index + k * 1e-3;
        c.y_px = 384.0 - step_index + k * 2e-3;
        c.energy_adu = 25000.0 + k;
        c.peak_adu = 3000.0 + k;
        c.snr = 120.0 + 0.5 * k;
        // The table's readback with the capture; the fourth reports none.
        if (k != 3) {
            c.readback_rotation_deg = 10.0 + step_index * 0.25 + k * 1e-6;
            c.readback_tilt_deg = -5.0 + step_index * 0.125 - k * 2e-6;
        }
        s.captures.push_back(c);
    }
    for (int k = 0; k < samples; ++k) {
        AttitudeRecord a;
        a.step_index = step_index;
        a.sample_index = k;
        a.timestamp_s = s.outcome.started_s + 0.2 * k;
        a.q_wxyz = {0.5, 0.5 + 1e-6 * k, 0.5, -0.5};
        a.star_count = 13;
        a.valid = true;
        if (k != 1) {  // the second sample: the table reported no position
            a.readback_rotation_deg = 0.5 + step_index * 1e-3 + k * 1e-7;
            a.readback_tilt_deg = -0.25 - k * 3e-7;
        }
        s.attitudes.push_back(a);
    }
    return s;
}

inline bool sameDouble(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

inline void expectSameCapture(const CaptureRecord &a, const CaptureRecord &b)
{
    SCOPED_TRACE("capture " + std::to_string(a.capture_index) + " of step " + std::to_string(a.step_index));
    EXPECT_EQ(a.step_index, b.step_index);
    EXPECT_EQ(a.capture_index, b.capture_index);
    EXPECT_TRUE(sameDouble(a.timestamp_s, b.timestamp_s)) << a.timestamp_s << " " << b.timestamp_s;
    EXPECT_EQ(a.frame_sequence, b.frame_sequence);
    EXPECT_TRUE(sameDouble(a.x_px, b.x_px)) << a.x_px << " " << b.x_px;
    EXPECT_TRUE(sameDouble(a.y_px, b.y_px)) << a.y_px << " " << b.y_px;
    EXPECT_TRUE(sameDouble(a.energy_adu, b.energy_adu));
    EXPECT_TRUE(sameDouble(a.peak_adu, b.peak_adu));
    EXPECT_TRUE(sameDouble(a.snr, b.snr));
    EXPECT_EQ(a.flags, b.flags);
    ASSERT_EQ(a.truth.has_value(), b.truth.has_value());
    if (a.truth) {
        EXPECT_TRUE(sameDouble(a.truth->star_x_px, b.truth->star_x_px));
        EXPECT_TRUE(sameDouble(a.truth->star_y_px, b.truth->star_y_px));
        EXPECT_TRUE(sameDouble(a.truth->table_rotation_deg, b.truth->table_rotation_deg));
        EXPECT_TRUE(sameDouble(a.truth->table_tilt_deg, b.truth->table_tilt_deg));
    }
    EXPECT_EQ(a.window_x, b.window_x);
    EXPECT_EQ(a.window_y, b.window_y);
    EXPECT_EQ(a.window_width, b.window_width);
    EXPECT_EQ(a.window_height, b.window_height);
    EXPECT_EQ(a.window_pixels, b.window_pixels);
    EXPECT_TRUE(sameDouble(a.readback_rotation_deg, b.readback_rotation_deg))
        << a.readback_rotation_deg << " " << b.readback_rotation_deg;
    EXPECT_TRUE(sameDouble(a.readback_tilt_deg, b.readback_tilt_deg))
        << a.readback_tilt_deg << " " << b.readback_tilt_deg;
}

inline std::string readBytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::string &path, const std::string &bytes)
{
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects `call` to throw SessionError whose message holds every one of `needles`.
inline void expectSessionError(auto call, const std::vector<std::string> &needles)
{
    try {
        call();
        ADD_FAILURE() << "expected a SessionError";
    } catch (const SessionError &e) {
        for (const std::string &needle : needles)
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
                << "'" << needle << "' not in: " << e.what();
    }
}

} // namespace starbench::session_testing
