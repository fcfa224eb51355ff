// Register maps as data: the shipped maps, the parser's errors (each naming the field),
// and the encoding of quantities into registers.
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"
#include "support/expect_field_error.h"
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
    EXPECT_EQ(names, (std::vector<std::string>{"chamber-sim", "environment-sim", "star-simulator-sim", "turntable-sim"}));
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
                           "turntable-sim.json: quantities.rotation_position.type: expected one of u16, s16, u32, s32, float32, got \"f64\"");
}

TEST(RegisterMap, eachMalformedFieldIsNamed)
{
    expectInvalid([] { parseRegisterMap("{\"model\": ", "broken.json"); }, "broken.json: expected JSON, got malformed JSON at offset");
    expectInvalid([] { parseRegisterMap("[1, 2]", "list.json"); }, "list.json: expected a JSON object at the top level, got an array");
    expectTurntableInvalid("\"tilt_position\": {\"table\": \"input\"",
                           "\"tilt_position\": {\"table\": \"holding\", \"table\": \"input\"",
                           "turntable-sim.json: quantities.tilt_position.table: expected each key once, got a second \"table\"");
    expectInvalid([] { loadRegisterMap("/dev/zero"); }, "cannot read register map /dev/zero: it is a character device");
    expectTurntableInvalid("\"tilt_position\": {\"table\": \"input\"", "\"tilt_position\": {\"table\": \"inputs\"",
                           "quantities.tilt_position.table: expected one of coil, discrete_input, holding, input, got \"inputs\"");
    expectTurntableInvalid("\"scale\": 1e-6, \"unit\": \"deg\", \"description\": \"encoder angle of the rotation",
                           "\"scael\": 1e-6, \"unit\": \"deg\", \"description\": \"encoder angle of the rotation",
                           "quantities.rotation_position.scael: expected one of table, address, type, word_order, scale, offset, unit, min, max, values, description, got an unknown key");
    expectTurntableInvalid("\"rotation_position\"", "\"rotaton_position\"",
                           "quantities.rotaton_position: expected a quantity of a turntable map, one of");
    expectTurntableInvalid("\"address\": 0, \"type\": \"s32\"", "\"address\": 65535, \"type\": \"s32\"",
                           "quantities.rotation_position.address: expected a whole number in 0 .. 65534, got 65535");
    expectTurntableInvalid("\"type\": \"s32\", \"scale\": 1e-6, \"unit\": \"deg\", \"description\": \"encoder angle of the tilt",
                           "\"type\": \"s32\", \"scale\": 0, \"unit\": \"deg\", \"description\": \"encoder angle of the tilt",
                           "quantities.tilt_position.scale: expected a number other than 0, got 0");
    expectTurntableInvalid("\"rotation_target\": {\"table\": \"holding\", \"address\": 0",
                           "\"rotation_target\": {\"table\": \"input\", \"address\": 40",
                           "quantities.rotation_target.table: expected \"holding\" (the backend writes it), got \"input\"");
    expectTurntableInvalid("\"unit\": \"deg/s\"", "\"unit\": \"rpm\"",
                           "quantities.max_speed.unit: expected \"deg/s\" (convert with scale and offset), got \"rpm\"");
    expectTurntableInvalid("\"1\": {\"text\": \"emergency stop\"", "\"one\": {\"text\": \"emergency stop\"",
                           "fault_codes.one: expected a fault code, a whole number in 1 .. 65535, got \"one\"");
    expectTurntableInvalid("\"class\": \"transient\"", "\"class\": \"sometimes\"",
                           "fault_codes.2.class: expected one of transient, operator, got \"sometimes\"");
    expectTurntableInvalid("\"faulted\": {\"table\": \"input\", \"address\": 4, \"bit\": 4}",
                           "\"faulted\": {\"table\": \"input\", \"address\": 4, \"bit\": 4, \"invert\": 1}",
                           "status.faulted.invert: expected true or false, got a number 1");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}", "\"moving\": []",
                           "status.moving: expected an array of 1 to 16 status bits (their OR), got an array of 0");
    expectTurntableInvalid("\"device\": \"turntable\"", "\"device\": \"telescope\"",
                           "device: expected one of turntable, star_simulator, environment_monitor, got \"telescope\"");
    expectTurntableInvalid("\"word_order\": \"ABCD\"", "\"word_order\": \"ABDC\"", "word_order: expected a word order such as ABCD, CDAB, BADC or DCBA, got \"ABDC\"");
}

TEST(RegisterMap, statusBitsAndCommandsAreChecked)
{
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0},", "",
                           "status.moving: expected a status bit (a turntable map needs it), got nothing");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}",
                           "\"moving\": {\"table\": \"input\", \"address\": 4}", "status.moving.bit: expected a whole number in 0 .. 15, got nothing");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}",
                           "\"moving\": {\"table\": \"discrete_input\", \"address\": 4, \"bit\": 0}",
                           "status.moving.bit: expected no bit number (a discrete_input is a bit already), got a bit number");
    expectTurntableInvalid("\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 0}",
                           "\"moving\": {\"table\": \"input\", \"address\": 4, \"bit\": 16}",
                           "status.moving.bit: expected a whole number in 0 .. 15, got 16");
    expectTurntableInvalid("\"move\": {\"table\": \"coil\"", "\"move\": {\"table\": \"discrete_input\"",
                           "commands.move.table: expected a coil or a holding register (a command is written), got \"discrete_input\"");
    expectTurntableInvalid("\"jog_delta\"", "\"jog_step\"", "quantities.jog_step: expected a quantity of a turntable map, one of");
}

TEST(RegisterMap, entriesThatShareARegisterAreRefused)
{
    expectTurntableInvalid("\"tilt_position\": {\"table\": \"input\", \"address\": 2",
                           "\"tilt_position\": {\"table\": \"input\", \"address\": 1",
                           "quantities.tilt_position: expected registers of its own, got an overlap with quantities.rotation_position (input 1)");
    expectTurntableInvalid("\"homed\": {\"table\": \"input\", \"address\": 4, \"bit\": 3}",
                           "\"homed\": {\"table\": \"input\", \"address\": 4, \"bit\": 4}",
                           "status.homed: expected registers of its own, got an overlap with status.faulted (input 4)");
    expectTurntableInvalid("\"stop\": {\"table\": \"coil\", \"address\": 1}", "\"stop\": {\"table\": \"coil\", \"address\": 0}",
                           "commands.stop: expected registers of its own, got an overlap with commands.move (coil 0)");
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
                  "star.json: catalogue.fields.z.register_offset: expected a field that fits in the record's stride of 8 registers, got an offset of 7 for 2 registers");
    std::string no_pattern = star;
    no_pattern.replace(no_pattern.find(", \"static_pattern\": 1"), 21, "");
    expectInvalid([&] { parseRegisterMap(no_pattern, "star.json"); }, "quantities.mode.values.static_pattern: expected a raw value (the mode needs one for it), got nothing");
    std::string env = shippedText("environment-sim");
    env.replace(env.find("\"hPa\""), 5, "\"Pa\"");
    expectInvalid([&] { parseRegisterMap(env, "env.json"); }, "env.json: quantities.pressure.unit: expected \"hPa\" (convert with scale and offset), got \"Pa\"");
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
    const DeviceEntry d = parseDeviceEntry(entry, "bench.json", "devices.turntable");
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
    const DeviceEntry r = parseDeviceEntry(rtu, "bench.json", "devices.turntable");
    EXPECT_EQ(r.link.kind, LinkKind::Rtu);
    EXPECT_EQ(r.link.describe(), "modbus-rtu /dev/ttyUSB0 38400 8N1 unit 7");
    QJsonObject rtu_broadcast = rtu;
    rtu_broadcast["unit_id"] = 250;
    expectInvalid([&] { parseDeviceEntry(rtu_broadcast, "bench.json", "devices.turntable"); },
                  "bench.json: devices.turntable.unit_id: expected a whole number in 0 .. 247, got 250");
}

TEST(DeviceEntry, badEntriesNameTheKey)
{
    auto parse = [](QJsonObject o) { parseDeviceEntry(o, "bench.json", "devices.turntable"); };
    const QJsonObject good{{"backend", "modbus-tcp"}, {"address", "127.0.0.1"}, {"port", 1502},
                           {"register_map", "turntable-sim"}};
    auto with = [&](const char *key, const QJsonValue &v) {
        QJsonObject o = good;
        o[QLatin1String(key)] = v;
        return o;
    };
    expectInvalid([&] { parse(with("port", 70000)); }, "bench.json: devices.turntable.port: expected a whole number in 1 .. 65535, got 70000");
    expectInvalid([&] { parse(with("backend", "modbus-udp")); }, "bench.json: devices.turntable.backend: expected one of modbus-tcp, modbus-rtu, got \"modbus-udp\"");
    expectInvalid([&] { parse(with("unit_id", 300)); }, "devices.turntable.unit_id: expected a whole number in 0 .. 255, got 300");
    expectInvalid([&] { parse(with("retries", 1.5)); }, "devices.turntable.retries: expected a whole number in -1000000000 .. 1000000000, got 1.5");
    expectInvalid([&] { parse(with("poll_rate_hz", 0)); }, "devices.turntable.poll_rate_hz: expected a number in 0 .. 10000 Hz (0 excluded), got 0");
    expectInvalid([&] { parse(with("adress", "x")); }, "bench.json: devices.turntable.adress: expected one of backend, address, port,");
    LinkConfig no_port;
    no_port.port = 0;
    expectInvalid([&] { makeModbusTurntable(no_port, loadRegisterMap("turntable-sim")); },
                  "turntable turntable-sim link: port: expected a whole number in 1 .. 65535, got 0");
    expectInvalid([&] { makeModbusStarSimulator(LinkConfig{}, loadRegisterMap("turntable-sim")); },
                  "turntable-sim.json: a star simulator needs a star_simulator register map, got device \"turntable\"");
    QJsonObject no_map = good;
    no_map.remove(QLatin1String("register_map"));
    expectInvalid([&] { parse(no_map); }, "devices.turntable.register_map: expected a string, got nothing");
}

// The one error shape, taken apart: the map's file, the key path, expected, got.
TEST(RegisterMap, anErrorNamesTheFileKeyPathExpectedAndGot)
{
    testing_support::expectFieldError(
        [&] { parseRegisterMap(turntableWith("\"bit\": 4}", "\"bit\": \"four\"}"), "turntable-sim.json"); },
        {"turntable-sim.json", "status.faulted.bit", "a whole number in 0 .. 15", "a string \"four\""});
}

TEST(RegisterMap, everyTableTypeAndWordOrderRoundTripsThroughItsName)
{
    for (Table t : kTableNames.values())
        EXPECT_EQ(kTableNames.find(tableName(t)), t);
    for (ValueType v : kValueTypeNames.values())
        EXPECT_EQ(kValueTypeNames.find(typeName(v)), v);
    for (WordOrder w : kWordOrderNames.values())
        EXPECT_EQ(parseWordOrder(kWordOrderNames.name(w)), w);
    for (LinkKind k : kLinkKindNames.values())
        EXPECT_EQ(kLinkKindNames.find(kLinkKindNames.name(k)), k);
    expectInvalid([] { parseWordOrder("ABDC"); }, "word order: expected one of ABCD, CDAB, BADC, DCBA, got \"ABDC\"");
}

TEST(DeviceEntry, registerMapsAreFoundByNameOrPath)
{
    expectInvalid([] { loadRegisterMap("turntable-real"); },
                  "unknown register map \"turntable-real\" (shipped: chamber-sim, environment-sim, star-simulator-sim, turntable-sim;");
    expectInvalid([] { loadRegisterMap("/nonexistent/table.json"); }, "cannot read register map /nonexistent/table.json");
    EXPECT_EQ(loadRegisterMap("turntable-sim").source, "turntable-sim.json");
}

} // namespace
} // namespace starbench::hal::modbus
