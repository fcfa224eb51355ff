// The captures' column table (core/session/capture_columns.h) against each consumer: the
// schema creates exactly its columns, the reader gives back what the writer stored in
// every one of them, the digest covers each of them, and the older layouts are its prefixes.
#include "core/session/capture_columns.h"
#include "core/session/session_digest.h"
#include "core/session/session_schema.h"
#include "session_test_support.h"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace starbench {
namespace {

using session_schema::CaptureColumn;
using session_testing::sampleHeader;
using session_testing::withoutGuard;

class CaptureColumns : public session_testing::SessionTest {};

// A capture whose every field differs from a default CaptureRecord's.
CaptureRecord everyFieldSet()
{
    CaptureRecord c;
    c.step_index = 3; // the step committed with it
    c.capture_index = 1;
    c.timestamp_s = 12.25;
    c.frame_sequence = (std::uint64_t{1} << 63) + 5u;
    c.x_px = 511.125;
    c.y_px = 383.875;
    c.energy_adu = 25000.5;
    c.peak_adu = 3100.25;
    c.snr = 140.5;
    c.flags = kCaptureSaturated | kCaptureEdge;
    c.truth = CaptureTruthRecord{511.0625, 383.9375, 1.5, -0.75};
    c.window_x = 500;
    c.window_y = 370;
    c.window_width = 3;
    c.window_height = 2;
    c.window_pixels = {1, 2, 3, 65535, 256, 4097};
    c.readback_rotation_deg = 1.500001;
    c.readback_tilt_deg = -0.749999;
    return c;
}

StepRecords stepWith(const CaptureRecord &capture)
{
    StepRecords step = session_testing::sampleStep(3, 1);
    step.captures.push_back(capture);
    return step;
}

std::vector<std::string> namesOf(const std::vector<const CaptureColumn *> &columns)
{
    std::vector<std::string> names;
    for (const CaptureColumn *column : columns)
        names.emplace_back(column->name);
    return names;
}

// The value a column binds for `record`, as the engine then holds it.
session_db::Statement bound(const session_db::Database &db, const CaptureColumn &column,
                            const CaptureRecord &record)
{
    session_db::Statement select = db.prepare("SELECT ?1");
    column.bind(select, 1, record);
    EXPECT_TRUE(select.step());
    return select;
}

bool sameValue(const session_db::Statement &a, const session_db::Statement &b)
{
    const session_db::Statement::Value x = a.value(0);
    const session_db::Statement::Value y = b.value(0);
    return x.type == y.type && x.integer == y.integer && x.real == y.real && x.bytes == y.bytes;
}

TEST_F(CaptureColumns, aNewFileHasExactlyTheTablesColumnsWithTheirTypes)
{
    const std::string path = pathOf("schema.starbench");
    storage_->create(path, sampleHeader());
    session_db::Database db(path, session_db::Database::Access::ReadOnly);
    session_db::Statement info =
        db.prepare("SELECT name, type, \"notnull\" FROM pragma_table_info('captures') ORDER BY cid");
    std::vector<std::string> names;
    for (const CaptureColumn &column : session_schema::captureTable()) {
        ASSERT_TRUE(info.step()) << "the file lacks " << column.name;
        EXPECT_EQ(info.text(0), column.name);
        const std::string declaration = column.declaration;
        EXPECT_EQ(info.text(1), declaration.substr(0, declaration.find(' '))) << column.name;
        EXPECT_EQ(info.integer(2) != 0, declaration.find("NOT NULL") != std::string::npos) << column.name;
    }
    EXPECT_FALSE(info.step()) << "the file has a column the table lacks: " << info.text(0);
    EXPECT_EQ(session_schema::captureColumnsOf(session_schema::kSchemaVersion).size(),
              session_schema::captureTable().size());
}

TEST_F(CaptureColumns, eachOlderLayoutIsAPrefixOfTheTableAndTheDigestReadsEachVersionsColumns)
{
    const std::vector<std::string> all =
        namesOf(session_schema::captureColumnsOf(session_schema::kSchemaVersion));
    EXPECT_EQ(namesOf(session_schema::captureColumnsOf(1)).size(), 20u); // as version 1 wrote them
    for (int version = 1; version <= session_schema::kSchemaVersion; ++version) {
        SCOPED_TRACE("schema version " + std::to_string(version));
        const std::vector<std::string> names = namesOf(session_schema::captureColumnsOf(version));
        ASSERT_LE(names.size(), all.size());
        EXPECT_TRUE(std::equal(names.begin(), names.end(), all.begin()));
        EXPECT_EQ(std::string(session_digest::digestTable("captures", version).columns),
                  session_schema::captureColumnList(version));
    }
    EXPECT_EQ(session_schema::captureColumnOrNull("readback_tilt_deg", 2), "NULL");
    EXPECT_EQ(session_schema::captureColumnOrNull("readback_tilt_deg", 3), "readback_tilt_deg");
}

TEST_F(CaptureColumns, theReaderGivesBackWhatTheWriterStoredInEveryColumn)
{
    const std::string path = pathOf("round-trip.starbench");
    const CaptureRecord written = everyFieldSet();
    {
        auto session = storage_->create(path, sampleHeader());
        session->commitStep(stepWith(written));
        session->close();
    }
    auto review = storage_->open(path, SessionOpenMode::ReadOnly);
    const std::vector<CaptureRecord> captures = review->captures(3);
    ASSERT_EQ(captures.size(), 2u);
    session_testing::expectSameCapture(captures[1], written);

    // Column by column, whatever fields it carries: the value bound for the record read back
    // is the one bound for the record written, and it is not what a default record binds.
    session_db::Database db(path, session_db::Database::Access::ReadOnly);
    for (const CaptureColumn &column : session_schema::captureTable()) {
        SCOPED_TRACE(column.name);
        EXPECT_TRUE(sameValue(bound(db, column, captures[1]), bound(db, column, written)));
        EXPECT_FALSE(sameValue(bound(db, column, written), bound(db, column, CaptureRecord{})))
            << "everyFieldSet() leaves this column at its default";
    }
}

TEST_F(CaptureColumns, anEditOfAnyOneColumnOfAClosedSessionIsFound)
{
    for (const CaptureColumn &column : session_schema::captureTable()) {
        SCOPED_TRACE(column.name);
        const std::string path = pathOf(std::string(column.name) + ".starbench");
        {
            auto session = storage_->create(path, sampleHeader());
            session->commitStep(stepWith(everyFieldSet()));
            session->close();
        }
        ASSERT_TRUE(storage_->open(path, SessionOpenMode::Verify)->integrity().verified);
        const std::string name = column.name;
        const std::string declaration = column.declaration;
        const std::string changed = declaration.find("CHECK") != std::string::npos ? "1 - " + name
                                    : declaration.find("NOT NULL") != std::string::npos
                                        ? name + " + 1000"
                                        : "CASE WHEN " + name + " IS NULL THEN 1 ELSE NULL END";
        ASSERT_EQ(withoutGuard(path, "captures_append_only_update",
                               "UPDATE captures SET " + name + " = " + changed + " WHERE capture_index = 1"),
                  "");
        EXPECT_FALSE(storage_->open(path, SessionOpenMode::Verify)->integrity().verified);
    }
}

} // namespace
} // namespace starbench
