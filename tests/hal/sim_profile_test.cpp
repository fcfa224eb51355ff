#include "hal/sim/sim_profile.h"

#include "support/expect_field_error.h"

#include <QFile>
#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

QByteArray shipped(const char *name)
{
    QFile f(QStringLiteral(STARBENCH_PROFILES_DIR "/%1.json").arg(QString::fromLatin1(name)));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
    return f.readAll();
}

std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SimProfile, shippedDefaultProfileIsTheBuiltInDefaultKeyForKey)
{
    const SimProfile p = parseProfile(shipped("default"), "default.json");
    EXPECT_EQ(p.name, "default");
    EXPECT_EQ(profileToJson(p), profileToJson(SimProfile{"default", p.description, SimConfig{}}));
}

TEST(SimProfile, aKeyGivenTwiceIsRefusedNamingItsObjectAndLine)
{
    const std::string error = errorOf(
        [] { parseProfile(QByteArray("{\"optics\": {\"width_px\": 1024,\n \"width_px\": 2048}}"), "lab.json"); });
    EXPECT_NE(error.find("lab.json: optics.width_px: expected each key once, got a second \"width_px\" (line 2)"),
              std::string::npos)
        << error;
}

TEST(SimProfile, aProfileFileIsReadOnlyIfItIsARegularFile)
{
    const std::string device = errorOf([] { readProfileFile("/dev/zero"); });
    EXPECT_NE(device.find("cannot read profile file /dev/zero: it is a character device"), std::string::npos) << device;
    const std::string missing = errorOf([] { readProfileFile("/no/such/profile.json"); });
    EXPECT_NE(missing.find("/no/such/profile.json: No such file or directory"), std::string::npos) << missing;
    EXPECT_EQ(profileToJson(readProfileFile(STARBENCH_PROFILES_DIR "/ideal.json")),
              profileToJson(parseProfile(shipped("ideal"), "ideal.json")));
}

TEST(SimProfile, shippedIdealProfileIsTheIdealConfigKeyForKey)
{
    const SimProfile p = parseProfile(shipped("ideal"), "ideal.json");
    EXPECT_EQ(profileToJson(p), profileToJson(SimProfile{"ideal", p.description, idealConfig()}));
    EXPECT_FALSE(p.config.detector.shot_noise);
    EXPECT_EQ(p.config.optics.width_px, 2048);  // what it leaves out keeps the defaults
}

TEST(SimProfile, effectiveProfileListsEveryKey)
{
    const QJsonObject json = profileToJson({"x", "", SimConfig{}});
    for (const ProfileKey &k : profileKeys()) {
        QJsonValue v = json;
        for (const QString &part : QString::fromStdString(k.key).split(QLatin1Char('.')))
            v = v.toObject().value(part);
        EXPECT_FALSE(v.isUndefined()) << k.key;
    }
    EXPECT_GE(profileKeys().size(), 30u);
}

TEST(SimProfile, badProfilesNameTheProblem)
{
    EXPECT_NE(errorOf([] { parseProfile("{ not json", "p.json"); }).find("p.json: expected JSON, got malformed JSON"),
              std::string::npos);
    EXPECT_NE(errorOf([] { parseProfile("[1, 2]", "p.json"); }).find("p.json: expected a JSON object"),
              std::string::npos);
    EXPECT_EQ(errorOf([] { parseProfile(R"({"detector": {"read_noise": 3}})", "p.json"); }),
              "p.json: detector.read_noise: expected a parameter of the profile (`starbench profile show default` "
              "lists them all), got an unknown key");
    EXPECT_EQ(errorOf([] { parseProfile(R"({"spot": {"psf_sigma_x_px": "wide"}})", "p.json"); }),
              "p.json: spot.psf_sigma_x_px: expected a number in 0.1 .. 20, got a string \"wide\"");
    EXPECT_EQ(errorOf([] { parseProfile(R"({"optics": {"width_px": 20.5}})", "p.json"); }),
              "p.json: optics.width_px: expected a whole number in 16 .. 16384, got 20.5");
    EXPECT_EQ(errorOf([] { parseProfile(R"({"detector": {"gain_e_per_adu": -1}})", "p.json"); }),
              "p.json: detector.gain_e_per_adu: expected a number in 0.01 .. 1000, got -1");
    EXPECT_EQ(errorOf([] { parseProfile(R"({"faults": {"lamp_failure": 1}})", "p.json"); }),
              "p.json: faults.lamp_failure: expected true or false, got a number 1");
    EXPECT_EQ(errorOf([] { parseProfile(R"({"profile": 3})", "p.json"); }),
              "p.json: profile: expected a string, got a number 3");
}

// The refusal as fields: the file, the key's path, what it takes and what it was.
TEST(SimProfile, aProfileRefusalIsAFieldErrorOfTheOneShape)
{
    testing_support::expectFieldError(
        [] { parseProfile(R"({"turntable": {"limits": {"tilt_min_deg": 40}}})", "lab.json"); },
        {"lab.json", "turntable.limits.tilt_min_deg",
         "a number below turntable.limits.tilt_max_deg 30 (limits have min < max)", "40"});
    testing_support::expectFieldError([] { parseProfile(R"({"seed": -3})", "lab.json"); },
                                      {"lab.json", "seed", "a whole number in 0 .. 9007199254740992", "-3"});
}

TEST(SimProfile, overridesSetOneKeyOrNameTheProblem)
{
    SimConfig c;
    applyOverride(c, "detector.read_noise_e=3.5");
    EXPECT_EQ(c.detector.read_noise_e, 3.5);
    applyOverride(c, "detector.shot_noise=false");
    EXPECT_FALSE(c.detector.shot_noise);
    applyOverride(c, "seed=77");
    EXPECT_EQ(c.seed, 77u);
    EXPECT_NE(errorOf([&] { applyOverride(c, "detector.read_noise_e"); }).find("key=value"), std::string::npos);
    EXPECT_EQ(errorOf([&] { applyOverride(c, "optics.fov=3"); }),
              "--set: optics.fov: expected a parameter of the profile (`starbench profile show default` lists them "
              "all), got an unknown key");
    EXPECT_EQ(errorOf([&] { applyOverride(c, "exposure_ms=fast"); }),
              "--set: exposure_ms: expected a number in 0.001 .. 10000, got \"fast\"");
    const double before = c.exposure_ms;
    EXPECT_EQ(errorOf([&] { applyOverride(c, "exposure_ms=0"); }),
              "--set: exposure_ms: expected a number in 0.001 .. 10000, got 0");
    EXPECT_EQ(errorOf([&] { applyOverride(c, "turntable.limits.tilt_max_deg=-40"); }),
              "--set: turntable.limits.tilt_max_deg=-40: turntable.limits.tilt_min_deg: expected a number below "
              "turntable.limits.tilt_max_deg -40 (limits have min < max), got -30");
    EXPECT_EQ(c.exposure_ms, before);  // a refused override changes nothing
}

// The kind of problem, the key and the value, as fields: a caller places the error without reading its text.
OverrideError overrideErrorOf(std::string_view assignment)
{
    SimConfig c;
    try {
        applyOverride(c, assignment);
    } catch (const OverrideError &e) {
        return e;
    }
    ADD_FAILURE() << assignment << " was accepted";
    return OverrideError(OverrideProblem::NotAnAssignment, "", "", "", "", "");
}

TEST(SimProfile, aRefusedOverrideSaysWhichKeyWhatValueAndWhatIsWrong)
{
    struct Case {
        std::string_view assignment;
        OverrideProblem problem;
        std::string key;
        std::string value;
    };
    for (const Case &c : {
             Case{"detector.read_noise_e", OverrideProblem::NotAnAssignment, "", "detector.read_noise_e"},
             Case{"=3", OverrideProblem::NotAnAssignment, "", "=3"},
             Case{"optics.fov=3", OverrideProblem::UnknownKey, "optics.fov", "3"},
             Case{"exposure_ms=fast", OverrideProblem::WrongType, "exposure_ms", "fast"},
             Case{"detector.shot_noise=1", OverrideProblem::WrongType, "detector.shot_noise", "1"},
             Case{"exposure_ms=0", OverrideProblem::OutOfRange, "exposure_ms", "0"},
             Case{"optics.width_px=100.5", OverrideProblem::NotWholeNumber, "optics.width_px", "100.5"},
             Case{"turntable.limits.tilt_max_deg=-40", OverrideProblem::Inconsistent, "turntable.limits.tilt_max_deg",
                  "-40"},
         }) {
        const OverrideError e = overrideErrorOf(c.assignment);
        EXPECT_EQ(e.problem(), c.problem) << c.assignment;
        EXPECT_EQ(e.key(), c.key) << c.assignment;
        EXPECT_EQ(e.value(), c.value) << c.assignment;
        EXPECT_EQ(std::string(e.what()), "--set: " + e.detail()) << c.assignment;
        EXPECT_EQ(e.detail().find("--set"), std::string::npos) << e.detail();
        if (!c.key.empty()) {  // the detail names the key, whatever the problem
            EXPECT_NE(e.detail().find(c.key), std::string::npos) << e.detail();
        }
    }
}

} // namespace
} // namespace starbench::hal::sim
