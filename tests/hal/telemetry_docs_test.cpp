// docs/TELEMETRY.md's worked example is a description that works: read from the document
// itself, a frame built by it decodes back to what was put in.
#include "hal/telemetry/frame_decoder.h"
#include "hal/telemetry/frame_encoder.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace starbench::hal::telemetry {
namespace {

std::string workedExample()
{
    std::ifstream in(std::string(STARBENCH_DOCS_DIR) + "/TELEMETRY.md");
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = text.str();
    const auto section = doc.find("## Worked example");
    const auto begin = doc.find("```json\n", section);
    const auto end = doc.find("```", begin + 8);
    if (section == std::string::npos || begin == std::string::npos || end == std::string::npos)
        return {};
    return doc.substr(begin + 8, end - begin - 8);
}

TEST(TelemetryDocs, theWorkedExampleDescribesAFrameThatDecodesBack)
{
    const std::string json = workedExample();
    ASSERT_FALSE(json.empty());
    const FrameDescription d = parseFrameDescription(json, "TELEMETRY.md");
    EXPECT_EQ(d.name, "ACME ST-9");
    EXPECT_EQ(d.framing.min_length, 29u);
    EXPECT_EQ(d.framing.max_length, 77u);
    FrameContent c;
    c.q_wxyz = {0.5, 0.5, -0.5, 0.5};
    c.values = {{"mode", 2}, {"stars_used", 5}, {"seconds", 86400}, {"subseconds", 32768}};
    for (int s = 0; s < 3; ++s)
        c.stars.push_back({{"x_px", 100.24 + s}, {"y_px", 1000.5}, {"magnitude", 5.125}});
    const auto frame = encodeFrame(d, c);
    EXPECT_EQ(frame.size(), 27u + 3 * 6 + 2);
    EXPECT_EQ(frame[2], frame.size() - 3);  // byte 2 counts the bytes after it
    std::vector<DecodedFrame> got;
    FrameDecoder decoder(d);
    decoder.feed(frame.data(), frame.size(), [&](const DecodedFrame &f) { got.push_back(f); });
    ASSERT_EQ(got.size(), 1u);
    EXPECT_TRUE(got[0].valid);
    EXPECT_EQ(got[0].star_count, 5);
    EXPECT_NEAR(got[0].tag_s, 86400.5, 1e-12);
    EXPECT_NEAR(got[0].q_wxyz[2], -0.5, 1e-9);
    ASSERT_EQ(got[0].stars.size(), 3u);
    EXPECT_NEAR(got[0].stars[2].x_px, 102.24, 1e-9);
    EXPECT_NEAR(got[0].stars[2].y_px, 1000.5, 1e-9);
    EXPECT_NEAR(got[0].stars[2].values[2], 5.125, 1e-9);
}

} // namespace
} // namespace starbench::hal::telemetry
