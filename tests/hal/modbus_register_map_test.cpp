// Register maps as data: the shipped maps, the parser's errors (each naming the field),
// and the encoding of quantities into registers.
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"
#include "support/expect_invalid.h"

#include <QFile>
#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::modbus {
namespace {

using testing_support::expectInvalid;

std::string shippedText(const std::string &name)
{
    QFile f(QString::fromStdString(":/registermaps/" + name + ".json"));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
    return f.readAll().toStdString();
}

// The shipped turntable map with one piece of text replaced.
std::string turntableWith(const std::string &from, const std::string &to)
{
    std::string text = shippedText("turntable-sim");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expectTurntableInvalid(const std::string &from, const std::string &to, const std::string &needle)
{
    expectInvalid([&] { parseRegisterMap(turntableWith(from, to), "turntable-sim.json"); }, needle);
}

TEST(RegisterMap, shippedMapsParseAndSayWhatTheDocumentationSays)
{
    const std::vector<std::string> names = shippedRegisterMaps();
    EXPECT_EQ(names, (std::vector<std::string>{"environment-sim", "star-simulator-sim", "turntable-sim"}));
    const RegisterMap t = loadRegisterMap("turntable-sim");
    EXPECT_EQ(t.device, "turntable");
    const Quantity &rotation = t.quantity("rotation_position");
    EXPECT_EQ(rotation.table, Table::Input);
    EXPECT_EQ(rotation.address, 0);
    EXPECT_EQ(rotation.type, ValueType::S32);
    EXPECT_DOUBLE_EQ(rotation.scale.scale, 1e-6);
    EXPECT_EQ(rotation.unit, "deg");
    EXPECT_EQ(t.statusBit("moving").address, 4);
    EXPECT_EQ(t.statusBit("faulted").bit, 4);
    EXPECT_EQ(t.command("move").table, Table::Coil);
    EXPECT_EQ(t.faultText(1), "emergency stop");
    EXPECT_EQ(t.faultClass(1), FaultClass::Operator);
    EXPECT_EQ(t.faultClass(2), FaultClass::Transient);  // a stall may be cleared and retried
    EXPECT_EQ(t.faultClass(77), FaultClass::Operator);  // a code the map does not know: a person looks
    EXPECT_EQ(t.faultText(77), "fault code 77");
    EXPECT_EQ(t.tableSize(Table::Input), 18);
    EXPECT_EQ(t.tableSize(Table::Coil), 7);

    const RegisterMap s = loadRegisterMap("star-simulator-sim");
    ASSERT_TRUE(s.catalogue);
    EXPECT_EQ(s.catalogue->fields.at("z").address, 6);
    EXPECT_EQ(s.quantity("mode").values.at("static_pattern"), 1);
    EXPECT_EQ(s.tableSize(Table::Input), 16 + 8 * 64);
    EXPECT_EQ(loadRegisterMap("environment-sim").quantity("pressure").type, ValueType::Float32);
}

TEST(RegisterMap, anUnknownTypeIsNamedWithItsField)
{
    expectTurntableInvalid("\"address\": 0, \"type\": \"s32\"", "\"address\": 0, \"type\": \"f64\"",
                           "turntable-sim.json: quantities.rotation_position.type: unknown type \"f64\"");
}

TEST(RegisterMap, eachMalformedFieldIsNamed)
{
    expectInvalid([] { parseRegisterMap("{\"model\": ", "broken.json"); }, "broken.json: malformed JSON at offset");
    expectInvalid([] { parseRegisterMap("[1, 2]", "list.json"); }, "list.json: a register map must be a JSON object");
    expectTurntableInvalid("\"tilt_position\": {\"table\": \"input\"",
                           "\"tilt_position\": {\"table\": \"holding\", \"table\": \"input\"",
                           "turntable-sim.json: duplicate key \"table\" in \"quantities.tilt_position\"");
    expectInvalid([] { loadRegisterMap("/dev/zero"); }, "cannot read register map /dev/zero: it is a character device");
    expectTurntableInvalid("\"tilt_position\": {\"table\": \"input\"", "\"tilt_position\": {\"table\": \"inputs\"",
                           "quantities.tilt_position.table: unknown table \"inputs\"");
    expectTurntableInvalid("\"scale\": 1e-6, \"unit\": \"deg\", \"description\": \"encoder angle of the rotation",
                           "\"scael\": 1e-6, \"unit\": \"deg\", \"description\": \"encoder angle of the rotation",
                           "quantities.rotation_position.scael: unknown key");
    expectTurntableInvalid("\"rotation_position\"", "\"rotaton_position\"",
                           "quantities.rotaton_position: not a quantity of a turntable map");
    expectTurntableInvalid("\"address\": 0, \"type\": \"s32\"", "\"address\": 65535, \"type\": \"s32\"",
                           "quantities.rotation_position.address: must be an integer in 0..65534, got 65535");
    expectTurntableInvalid("\"type\": \"s32\", \"scale\": 1e-6, \"unit\": \"deg\", \"description\": \"encoder angle of the tilt",
                           "\"type\": \"s32\", \"scale\": 0, \"unit\": \"deg\", \"description\": \"encoder angle of the tilt",
                           "quantities.tilt_position.scale: must not be zero");
    expectTurntableInvalid("\"rotation_target\": {\"table\": \"holding\", \"address\": 0",
                           "\"rotation_target\": {\"table\": \"input\", \"address\": 40",
                           "quantities.rotation_target.table: must be \"holding\"");
    expectTurntableInvalid("\"unit\": \"deg/s\"", "\"unit\": \"rpm\"",
                           "quantities.max_speed.unit: must be \"deg/s\" (convert with scale and offset), got \"rpm\"");
    expectTurntableInvalid("\"1\": {\"text\": \"emergency stop\"", "\"one\": {\"text\": \"emergency stop\"",
                           "fault_codes.one: a fault code must be an integer 1..65535");
    expectTurntableInvalid("\"class\": \"transient\"", "\"class\": \"sometimes\"",
                           "fault_codes.2.class: must be \"transient\" or \"operator\", got \"sometimes\"");
    expectTurntableInvalid("\"faulted\": {\"table\": \"input\", \"address\": 4, \"bit\": 4}",
                           "\"faulted\": {\"table\": \"input\", \"address\": 4, \"bit\": 4, \"invert\": 1}",
                           "status.faulted.invert: must be true or false");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}", "\"moving\": []",
                           "status.moving: an array of status bits needs 1 to 16 entries");
    expectTurntableInvalid("\"device\": \"turntable\"", "\"device\": \"telescope\"",
                           "device: unknown device \"telescope\" (expected turntable, star_simulator, environment_monitor)");
    expectTurntableInvalid("\"word_order\": \"ABCD\"", "\"word_order\": \"ABDC\"", "word_order: unknown word order \"ABDC\"");
}

TEST(RegisterMap, statusBitsAndCommandsAreChecked)
{
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0},", "",
                           "status.moving: missing (a turntable map needs it)");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}",
                           "\"moving\": {\"table\": \"input\", \"address\": 4}", "status.moving.bit: missing");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}",
                           "\"moving\": {\"table\": \"discrete_input\", \"address\": 4, \"bit\": 0}",
                           "status.moving.bit: only a bit of a register has a bit number");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}",
                           "\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 16}",
                           "status.moving.bit: must be an integer in 0..15, got 16");
    expectTurntableInvalid("\"move\": {\"table\": \"coil\"", "\"move\": {\"table\": \"discrete_input\"",
                           "commands.move.table: a command is written: it needs a coil or a holding register");
    expectTurntableInvalid("\"jog_delta\"", "\"jog_step\"", "quantities.jog_step: not a quantity of a turntable map");
}

TEST(RegisterMap, entriesThatShareARegisterAreRefused)
{
    expectTurntableInvalid("\"tilt_position\": {\"table\": \"input\", \"address\": 2",
                           "\"tilt_position\": {\"table\": \"input\", \"address\": 1",
                           "quantities.tilt_position: overlaps quantities.rotation_position (input 1)");
    expectTurntableInvalid("\"homed\": {\"table\": \"input\", \"address\": 4, \"bit\": 3}",
                           "\"homed\": {\"table\": \"input\", \"address\": 4, \"bit\": 4}",
                           "status.homed: overlaps status.faulted (input 4)");
    expectTurntableInvalid("\"stop\": {\"table\": \"coil\", \"address\": 1}", "\"stop\": {\"table\": \"coil\", \"address\": 0}",
                           "commands.stop: overlaps commands.move (coil 0)");
    // Commands that share one command word with different values are a usual layout.
    std::string shared = turntableWith("\"move\": {\"table\": \"coil\", \"address\": 0", "\"move\": {\"table\": \"holding\", \"address\": 20, \"value\": 1");
    const std::string stop_coil = "\"stop\": {\"table\": \"coil\", \"address\": 1}";
    shared.replace(shared.find(stop_coil), stop_coil.size(), "\"stop\": {\"table\": \"holding\", \"address\": 20, \"value\": 2}");
    const RegisterMap m = parseRegisterMap(shared, "shared.json");
    EXPECT_EQ(m.command("stop").value, 2);
    EXPECT_EQ(m.tableSize(Table::Holding), 21);
}

TEST(RegisterMap, theCatalogueAndTheModeAreChecked)
{
    std::string star = shippedText("star-simulator-sim");
    std::string wide = star;
    wide.replace(wide.find("\"register_offset\": 6"), 20, "\"register_offset\": 7");
    expectInvalid([&] { parseRegisterMap(wide, "star.json"); },
                  "star.json: catalogue.fields.z.register_offset: the field does not fit in the record's stride of 8");
    std::string no_pattern = star;
    no_pattern.replace(no_pattern.find(", \"static_pattern\": 1"), 21, "");
    expectInvalid([&] { parseRegisterMap(no_pattern, "star.json"); }, "quantities.mode.values.static_pattern: missing");
    std::string env = shippedText("environment-sim");
    env.replace(env.find("\"hPa\""), 5, "\"Pa\"");
    expectInvalid([&] { parseRegisterMap(env, "env.json"); }, "env.json: quantities.pressure.unit: must be \"hPa\"");
}

Quantity quantity(ValueType type, double scale, double offset = 0.0, WordOrder order = WordOrder::ABCD)
{
    Quantity q;
    q.name = "q";
    q.type = type;
    q.scale = {scale, offset};
    q.word_order = order;
    q.unit = "deg";
    return q;
}

TEST(RegisterValues, quantitiesEncodeAtTheirScaleAndOrder)
{
    const Quantity micro = quantity(ValueType::S32, 1e-6);
    EXPECT_EQ(encodeQuantity(micro, 0.25), (std::vector<std::uint16_t>{0x0003, 0xD090}));
    EXPECT_EQ(encodeQuantity(micro, -0.000021), (std::vector<std::uint16_t>{0xFFFF, 0xFFEB}));
    EXPECT_NEAR(decodeQuantity(micro, std::vector<std::uint16_t>{0x0003, 0xD090}), 0.25, 1e-12);
    const Quantity swapped = quantity(ValueType::S32, 1e-6, 0.0, WordOrder::CDAB);
    EXPECT_EQ(encodeQuantity(swapped, 0.25), (std::vector<std::uint16_t>{0xD090, 0x0003}));
    const Quantity centi = quantity(ValueType::S16, 0.01);
    EXPECT_EQ(encodeQuantity(centi, -1.5), (std::vector<std::uint16_t>{0xFF6A}));
    const Quantity kelvin = quantity(ValueType::U16, 0.1, -273.15);
    EXPECT_EQ(encodeQuantity(kelvin, 26.85), (std::vector<std::uint16_t>{3000}));
    EXPECT_NEAR(decodeQuantity(kelvin, std::vector<std::uint16_t>{2982}), 25.05, 1e-9);
    const Quantity f = quantity(ValueType::Float32, 1.0, 0.0, WordOrder::CDAB);
    EXPECT_FLOAT_EQ(static_cast<float>(decodeQuantity(f, encodeQuantity(f, 12.625))), 12.625f);
    EXPECT_EQ(encodeQuantity(quantity(ValueType::U32, 1.0), 3e9), (std::vector<std::uint16_t>{0xB2D0, 0x5E00}));
}

TEST(RegisterValues, valuesARegisterCannotCarryAreRefused)
{
    expectInvalid([] { encodeQuantity(quantity(ValueType::U16, 1.0), -1.0); }, "q: -1 deg does not fit a u16 register");
    expectInvalid([] { encodeQuantity(quantity(ValueType::S32, 1e-6), 3000.0); }, "does not fit a s32 register at scale 1e-06");
    expectInvalid([] { encodeQuantity(quantity(ValueType::S32, 1e-6), std::nan("")); }, "q: nan is not a finite value");
    Quantity magnitude = quantity(ValueType::S16, 0.01);
    magnitude.min_value = -2.0;
    magnitude.max_value = 12.0;
    expectInvalid([&] { encodeQuantity(magnitude, 40.0); }, "q: 40 deg is outside -2..12 deg");
}

TEST(RegisterValues, statusBitsShareAWordAndReadPlansMergeWhatTouches)
{
    RegisterBank bank(2, 0, 0, 6);
    bank.setStatusBit({"moving", Table::Input, 4, 0, false, {}}, true);
    bank.setStatusBit({"homed", Table::Input, 4, 3, false, {}}, true);
    EXPECT_EQ(bank.word(Table::Input, 4), 9);
    bank.setStatusBit({"homed", Table::Input, 4, 3, false, {}}, false);
    EXPECT_EQ(bank.word(Table::Input, 4), 1);
    EXPECT_TRUE(bank.statusBit({"moving", Table::Input, 4, 0, false, {}}));
    EXPECT_THROW(bank.word(Table::Input, 6), std::out_of_range);

    ReadPlan plan;
    plan.add(Table::Input, 2, 2);
    plan.add(Table::Input, 0, 2);
    plan.add(Table::Input, 4, 1);
    plan.add(Table::Input, 10, 2);  // not touching: a separate request
    plan.add(Table::Coil, 0, 1);
    plan.add(Table::Holding, 100, 300);  // longer than one request allows
    const std::vector<ReadBlock> blocks = plan.blocks();
    ASSERT_EQ(blocks.size(), 6u);
    EXPECT_EQ(blocks[0].table, Table::Coil);
    EXPECT_EQ(blocks[1].count, 125);
    EXPECT_EQ(blocks[3].count, 50);
    EXPECT_EQ(blocks[3].address, 350);
    EXPECT_EQ(blocks[4].address, 0);
    EXPECT_EQ(blocks[4].count, 5);
    EXPECT_EQ(blocks[5].address, 10);
}

TEST(DeviceEntry, aBenchEntryGivesTheLinkAndTheMap)
{
    const QJsonObject entry{{"backend", "modbus-tcp"}, {"address", "127.0.0.1"}, {"port", 1502}, {"unit_id", 1},
                            {"register_map", "turntable-sim"}, {"poll_rate_hz", 50}};
    const DeviceEntry d = parseDeviceEntry(entry, "bench.json: turntable");
    EXPECT_EQ(d.link.kind, LinkKind::Tcp);
    EXPECT_EQ(d.link.address, "127.0.0.1");
    EXPECT_EQ(d.link.port, 1502);
    EXPECT_EQ(d.link.unit_id, 1);
    EXPECT_DOUBLE_EQ(d.link.poll_rate_hz, 50.0);
    EXPECT_EQ(d.register_map, "turntable-sim");
    EXPECT_EQ(d.link.describe(), "modbus-tcp 127.0.0.1:1502 unit 1");
    // Defaults: 250 ms per request, 2 retries, 20 Hz polling.
    const LinkConfig defaults;
    EXPECT_EQ(defaults.effectiveCommandTimeout().count(), 2 * (3 * 250 + 20 * 3) + 500);
    EXPECT_DOUBLE_EQ(defaults.effectiveStaleAfterS(), 1.0);

    const QJsonObject rtu{{"backend", "modbus-rtu"}, {"device", "/dev/ttyUSB0"}, {"baud", 38400}, {"parity", "N"},
                          {"unit_id", 7}, {"register_map", "my-table.json"}};
    const DeviceEntry r = parseDeviceEntry(rtu, "bench.json: turntable");
    EXPECT_EQ(r.link.kind, LinkKind::Rtu);
    EXPECT_EQ(r.link.describe(), "modbus-rtu /dev/ttyUSB0 38400 8N1 unit 7");
    QJsonObject rtu_broadcast = rtu;
    rtu_broadcast["unit_id"] = 250;
    expectInvalid([&] { parseDeviceEntry(rtu_broadcast, "bench.json: turntable"); }, "unit_id: must be 0..247, got 250");
}

TEST(DeviceEntry, badEntriesNameTheKey)
{
    auto parse = [](QJsonObject o) { parseDeviceEntry(o, "bench.json: turntable"); };
    const QJsonObject good{{"backend", "modbus-tcp"}, {"address", "127.0.0.1"}, {"port", 1502},
                           {"register_map", "turntable-sim"}};
    auto with = [&](const char *key, const QJsonValue &v) {
        QJsonObject o = good;
        o[QLatin1String(key)] = v;
        return o;
    };
    expectInvalid([&] { parse(with("port", 70000)); }, "bench.json: turntable: port: must be 1..65535, got 70000");
    expectInvalid([&] { parse(with("backend", "modbus-udp")); }, "backend: unknown backend \"modbus-udp\"");
    expectInvalid([&] { parse(with("unit_id", 300)); }, "unit_id: must be 0..255, got 300");
    expectInvalid([&] { parse(with("retries", 1.5)); }, "retries: must be an integer");
    expectInvalid([&] { parse(with("poll_rate_hz", 0)); }, "poll_rate_hz: must be in (0, 10000]");
    expectInvalid([&] { parse(with("adress", "x")); }, "bench.json: turntable: adress: unknown key");
    LinkConfig no_port;
    no_port.port = 0;
    expectInvalid([&] { makeModbusTurntable(no_port, loadRegisterMap("turntable-sim")); },
                  "turntable turntable-sim link: port: must be 1..65535, got 0");
    expectInvalid([&] { makeModbusStarSimulator(LinkConfig{}, loadRegisterMap("turntable-sim")); },
                  "turntable-sim.json: a star simulator needs a star_simulator register map, got device \"turntable\"");
    QJsonObject no_map = good;
    no_map.remove(QLatin1String("register_map"));
    expectInvalid([&] { parse(no_map); }, "register_map: missing");
}

TEST(DeviceEntry, registerMapsAreFoundByNameOrPath)
{
    expectInvalid([] { loadRegisterMap("turntable-real"); },
                  "unknown register map \"turntable-real\" (shipped: environment-sim, star-simulator-sim, turntable-sim;");
    expectInvalid([] { loadRegisterMap("/nonexistent/table.json"); }, "cannot read register map /nonexistent/table.json");
    EXPECT_EQ(loadRegisterMap("turntable-sim").source, "turntable-sim.json");
}

} // namespace
} // namespace starbench::hal::modbus
