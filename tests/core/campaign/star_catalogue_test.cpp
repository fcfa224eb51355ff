// A star layout read from a sensor's own catalogue: the stars of a CSV catalogue inside the
// square field about a boresight, in the sensor frame, checked against directions worked
// out by hand, and every kind of bad catalogue refused naming the file, line and column.
#include "core/campaign/star_catalogue.h"
#include "core/campaign/star_layout.h"
#include "support/expect_field_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

namespace starbench {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = std::numbers::pi / 180.0;

class StarCatalogue : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-catalogue-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string &name, const std::string &text)
    {
        const fs::path path = dir_ / name;
        std::ofstream(path) << text;
        return path;
    }
    std::string refusal(const std::string &catalogue, const CatalogueField &field)
    {
        try {
            catalogueStarsInField(write("bad.csv", catalogue).string(), field);
        } catch (const std::invalid_argument &e) {
            return e.what();
        }
        return "(accepted)";
    }
    fs::path dir_;
};

// Boresight at RA 0, Dec 0: the sensor's Z is the vernal equinox direction, X the local
// east (+RA), Y the north (+Dec). Rolled by 90 deg, X is the north and Y the west.
TEST_F(StarCatalogue, theStarsInTheFieldAreInTheSensorFrame)
{
    const fs::path csv = write("field.csv", "# a test field\n"
                                            "name, ra_deg, dec_deg, mag\n"
                                            "east, 5, 0, 3.0\n"
                                            "north, 0, 5, 4.5\n"
                                            "\n"
                                            "wrapped, 356, -3, 2.0\n"
                                            "faint, 2, 2, 7.5\n"
                                            "outside, 15, 0, 1.0\n"
                                            "corner, 9.5, 9.0, 5.0\n"
                                            "opposite, 180, 0, 0.5\n");
    CatalogueField field;
    field.field_of_view_deg = 20.0;
    field.limiting_magnitude = 6.0;
    const std::vector<Eigen::Vector3d> stars = catalogueStarsInField(csv.string(), field);
    ASSERT_EQ(stars.size(), 4u);  // east, north, wrapped, corner
    EXPECT_NEAR(stars[0].x(), std::sin(5 * kDeg), 1e-12);
    EXPECT_NEAR(stars[0].y(), 0.0, 1e-12);
    EXPECT_NEAR(stars[0].z(), std::cos(5 * kDeg), 1e-12);
    EXPECT_NEAR(stars[1].x(), 0.0, 1e-12);
    EXPECT_NEAR(stars[1].y(), std::sin(5 * kDeg), 1e-12);
    // RA 356 is 4 deg west of the boresight, at Dec -3.
    EXPECT_NEAR(stars[2].x(), std::cos(-3 * kDeg) * std::sin(-4 * kDeg), 1e-12);
    EXPECT_NEAR(stars[2].y(), std::sin(-3 * kDeg), 1e-12);
    // The corner star: tan(9.5 deg) in x, inside the field's half width tan(10 deg), and
    // y / z = tan(9 deg) / cos(9.5 deg) = 0.1610 < 0.1763.
    EXPECT_LT(std::abs(stars[3].y() / stars[3].z()), std::tan(10 * kDeg));
    EXPECT_NEAR(stars[3].y() / stars[3].z(), std::tan(9 * kDeg) / std::cos(9.5 * kDeg), 1e-12);

    field.roll_deg = 90.0;
    const std::vector<Eigen::Vector3d> rolled = catalogueStarsInField(csv.string(), field);
    ASSERT_EQ(rolled.size(), 4u);
    EXPECT_NEAR(rolled[0].y(), -std::sin(5 * kDeg), 1e-12);  // east is now -Y
    EXPECT_NEAR(rolled[1].x(), std::sin(5 * kDeg), 1e-12);   // north is +X

    // Without a limiting magnitude the faint star is in, and a field 40 deg wide takes the
    // one at RA 15 as well.
    field = CatalogueField{};
    field.field_of_view_deg = 40.0;
    EXPECT_EQ(catalogueStarsInField(csv.string(), field).size(), 6u);
}

TEST_F(StarCatalogue, aBoresightOnThePoleStillGivesAField)
{
    const fs::path csv = write("pole.csv", "ra_deg,dec_deg\n0,85\n90,85\n180,85\n270,85\n45,60\n");
    CatalogueField field;
    field.boresight_dec_deg = 90.0;
    field.field_of_view_deg = 20.0;
    const std::vector<Eigen::Vector3d> stars = catalogueStarsInField(csv.string(), field);
    ASSERT_EQ(stars.size(), 4u);
    for (const Eigen::Vector3d &s : stars) {
        EXPECT_NEAR(s.norm(), 1.0, 1e-12);
        EXPECT_NEAR(s.z(), std::cos(5 * kDeg), 1e-12);
    }
}

TEST_F(StarCatalogue, aBadCatalogueIsRefusedNamingWhatIsWrong)
{
    CatalogueField field;
    field.limiting_magnitude = 6.0;
    EXPECT_NE(refusal("ra,dec\n1,2\n", field).find("line 1: the header must name the columns ra_deg and dec_deg"),
              std::string::npos);
    EXPECT_NE(refusal("ra_deg,dec_deg\n1,2\n", field).find("names no mag column"), std::string::npos);
    EXPECT_NE(refusal("ra_deg,dec_deg,mag\n1,2,3\n4,x,5\n", field).find("line 3: dec_deg: expected a finite number, got \"x\""),
              std::string::npos);
    EXPECT_NE(refusal("ra_deg,dec_deg,mag\n1,95,3\n", field).find("line 2: dec_deg: expected a declination"),
              std::string::npos);
    EXPECT_NE(refusal("ra_deg,dec_deg,mag\n1\n", field).find("line 2: no dec_deg value"), std::string::npos);
    EXPECT_NE(refusal("# only a comment\n", field).find("no header line"), std::string::npos);
    field.field_of_view_deg = 0.0;
    EXPECT_NE(refusal("ra_deg,dec_deg,mag\n", field).find("field_of_view_deg"), std::string::npos);
}

// The layout file names the catalogue and the field; the combination's layout is then the
// catalogue's stars in it.
TEST_F(StarCatalogue, aLayoutFileTakesItsStarsFromTheCatalogue)
{
    write("field.csv", "ra_deg,dec_deg,mag\n0,0,2\n3,1,3\n-2,4,4\n1,-6,5.5\n4,4,6.5\n30,0,1\n");
    const fs::path layout_file = write("layout.json", R"({"schema": "starbench.star_layout", "version": 1,
        "name": "test field", "catalogue": {"file": "field.csv", "boresight_ra_deg": 0,
        "boresight_dec_deg": 0, "field_of_view_deg": 20, "limiting_magnitude": 6}})");
    const StarLayout layout = readStarLayoutFile(layout_file.string());
    EXPECT_EQ(layout.source, StarLayoutSource::File);
    EXPECT_EQ(layout.name, "test field");
    ASSERT_EQ(layout.directions.size(), 4u);
    EXPECT_NEAR(layout.directions[1].x(), std::cos(1 * kDeg) * std::sin(3 * kDeg), 1e-12);

    const auto refused = [&](const std::string &body) {
        try {
            readStarLayoutFile(write("bad.json", R"({"schema": "starbench.star_layout", "version": 1, )" + body + "}")
                                   .string());
        } catch (const std::invalid_argument &e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    EXPECT_NE(refused(R"("catalogue": {"file": "field.csv", "boresight_ra_deg": 0, "boresight_dec_deg": 0,
        "field_of_view_deg": 20, "colour": 1})")
                  .find("bad.json: catalogue.colour: expected one of file, boresight_ra_deg, boresight_dec_deg, roll_deg, "
                        "field_of_view_deg, limiting_magnitude, got an unknown key"),
              std::string::npos);
    EXPECT_NE(refused(R"("catalogue": {"file": "field.csv", "boresight_dec_deg": 0, "field_of_view_deg": 20})")
                  .find("bad.json: catalogue.boresight_ra_deg: expected a number in deg, got nothing"),
              std::string::npos);
    EXPECT_NE(refused(R"("catalogue": {"file": "field.csv", "boresight_ra_deg": 120, "boresight_dec_deg": 0,
        "field_of_view_deg": 20})")
                  .find("bad.json: catalogue: expected a field holding at least 2 catalogue stars, got 0 catalogue stars "
                        "in the field"),
              std::string::npos);
    EXPECT_NE(refused(R"("stars": [[0, 0], [0.1, 0]], "catalogue": {})").find("bad.json: stars: expected either \"stars\" or \"catalogue\", not both, got both"), std::string::npos);
    EXPECT_NE(refused(R"("catalogue": {"file": "missing.csv", "boresight_ra_deg": 0, "boresight_dec_deg": 0,
        "field_of_view_deg": 20})")
                  .find("bad.json: catalogue.file: expected a catalogue file that can be read, got "),
              std::string::npos);
}

// A star that points out of the field is refused in the one shape: the file, the star's
// index, what a star may be and what it was.
TEST_F(StarCatalogue, aLayoutStarBehindTheSensorIsAFieldErrorOfTheOneShape)
{
    const fs::path file = write("behind.json", R"({"schema": "starbench.star_layout", "version": 1,
        "stars": [[0, 0], [0.1, 0, -1]]})");
    testing_support::expectFieldError([&] { readStarLayoutFile(file.string()); },
                                      {file.string(), "stars[1]",
                                       "[x_tan, y_tan] or [x, y, z] of finite numbers, z above 0", "z -1"});
    const fs::path two = write("two.json", R"({"schema": "starbench.star_layout", "version": 2})");
    testing_support::expectFieldError([&] { readStarLayoutFile(two.string()); },
                                      {two.string(), "version", "1, the version this build reads", "2"});
}

} // namespace
} // namespace starbench
