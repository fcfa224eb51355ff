// The register-map JSON reader: every field is checked where it is read, so each error
// names its dotted path; overlaps and device roles are checked once the map is whole.
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_map_roles.h"
#include "core/json/json_reader.h"

#include <QJsonArray>
#include <QJsonObject>
#include <stdexcept>

namespace starbench::hal::modbus {
namespace {

using json::JsonObjectReader;
using json::Range;

// The map's entries; each takes the reader of its own object, so every error is core/json's
// "SOURCE: PATH: expected ..., got ...".
class Parser {
public:
    explicit Parser(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string &path, const std::string &expected, const std::string &got) const
    {
        throw json::JsonFieldError(source_, path, expected, got);
    }

    JsonObjectReader object(const QJsonValue &v, const std::string &path, const std::string &expected = "an object") const
    {
        if (!v.isObject())
            fail(path, expected, json::describeValue(v));
        return {v.toObject(), source_, path};
    }

    // "text", or {"text": "...", "class": "transient"|"operator"}: who may clear the fault.
    FaultCode faultCode(const QJsonValue &v, const std::string &path) const
    {
        FaultCode code;
        if (v.isString()) {
            code.text = v.toString().toStdString();
        } else if (v.isObject()) {
            JsonObjectReader o = object(v, path);
            o.refuseUnknown({"text", "class"});
            code.text = o.string("text");
            if (o.optionalString("class").value_or("").empty())  // an empty class is the default's
                code.fault_class = FaultClass::Operator;
            else
                code.fault_class = o.choice("class", kFaultClassNames);
        } else {
            fail(path, "a text or an object {\"text\", \"class\"}", json::describeValue(v));
        }
        if (code.text.empty())
            fail(path, "a fault code with a non-empty text", "an empty text");
        return code;
    }

    static Table table(JsonObjectReader &o) { return o.choice("table", kTableNames); }

    static ValueType type(JsonObjectReader &o) { return o.choice("type", kValueTypeNames); }

    static WordOrder wordOrder(JsonObjectReader &o, WordOrder fallback)
    {
        const std::optional<std::string> text = o.optionalString("word_order");
        if (!text)
            return fallback;
        try {
            return parseWordOrder(*text);
        } catch (const std::invalid_argument &) {
            o.fail("word_order", "a word order such as ABCD, CDAB, BADC or DCBA", "\"" + *text + "\"");
        }
    }

    static double finite(JsonObjectReader &o, const char *key, double fallback)
    {
        return o.optionalNumber(key).value_or(fallback);
    }

    // A quantity's fields; `address_key` is "address", or "register_offset" inside a record.
    Quantity quantity(const QJsonValue &value, const std::string &path, const std::string &name, WordOrder order,
                      const char *address_key) const
    {
        JsonObjectReader o = object(value, path);
        o.refuseUnknown({"table", address_key, "type", "word_order", "scale", "offset", "unit", "min", "max",
                         "values", "description"});
        Quantity q;
        q.name = name;
        if (std::string(address_key) == "address") {
            q.table = table(o);
            if (isBitTable(q.table))
                o.fail("table", "a register table (holding or input) for a quantity", "\"" + tableName(q.table) + "\"");
        }
        q.type = type(o);
        q.address = o.integer(address_key, Range::between(0, 65536 - q.registers()));
        q.word_order = wordOrder(o, order);
        q.scale.scale = finite(o, "scale", 1.0);
        if (q.scale.scale == 0.0)
            o.fail("scale", "a number other than 0", "0");
        q.scale.offset = finite(o, "offset", 0.0);
        q.unit = o.optionalString("unit").value_or("");
        q.min_value = o.optionalNumber("min");
        q.max_value = o.optionalNumber("max");
        if (q.min_value && q.max_value && *q.min_value > *q.max_value)
            o.fail("min", "a number at most max (" + json::formatNumber(*q.max_value) + ")",
                   json::formatNumber(*q.min_value));
        if (std::optional<JsonObjectReader> values = o.optionalObject("values")) {
            const bool is_signed = q.type == ValueType::S16 || q.type == ValueType::S32;
            const Range raw = is_signed ? Range::between(-32768, 32767) : Range::between(0, 65535);
            const QJsonObject &vo = values->raw();
            for (auto it = vo.begin(); it != vo.end(); ++it)
                q.values[it.key().toStdString()] = values->integer(it.key().toStdString(), raw);
        }
        return q;
    }

    // One bit, or an array of bits whose condition is their OR.
    BitRef bits(const QJsonValue &value, const std::string &path, const std::string &name) const
    {
        if (!value.isArray())
            return bit(value, path, name);
        const QJsonArray list = value.toArray();
        if (list.isEmpty() || list.size() > 16)
            fail(path, "an array of 1 to 16 status bits (their OR)", "an array of " + std::to_string(list.size()));
        BitRef first = bit(list.at(0), json::indexPath(path, 0), name);
        for (qsizetype i = 1; i < list.size(); ++i)
            first.any_of.push_back(bit(list.at(i), json::indexPath(path, std::size_t(i)), name));
        return first;
    }

    BitRef bit(const QJsonValue &value, const std::string &path, const std::string &name) const
    {
        JsonObjectReader o = object(value, path, "an object (a status bit) or an array of them");
        o.refuseUnknown({"table", "address", "bit", "invert", "description"});
        BitRef b;
        b.name = name;
        b.table = table(o);
        b.address = o.integer("address", Range::between(0, 65535));
        if (isBitTable(b.table) && o.has("bit"))
            o.fail("bit", "no bit number (a " + tableName(b.table) + " is a bit already)", "a bit number");
        if (!isBitTable(b.table))
            b.bit = o.integer("bit", Range::between(0, 15));
        b.inverted = o.optionalBoolean("invert").value_or(false);
        return b;
    }

    StaticLimits limits(const QJsonValue &value, const std::string &path) const
    {
        JsonObjectReader o = object(value, path);
        o.refuseUnknown({"rotation_min_deg", "rotation_max_deg", "tilt_min_deg", "tilt_max_deg", "description"});
        StaticLimits l;
        l.rotation_min_deg = o.number("rotation_min_deg", Range::any("deg"));
        l.rotation_max_deg = o.number("rotation_max_deg", Range::any("deg"));
        l.tilt_min_deg = o.number("tilt_min_deg", Range::any("deg"));
        l.tilt_max_deg = o.number("tilt_max_deg", Range::any("deg"));
        if (!(l.rotation_min_deg < l.rotation_max_deg))
            o.fail("rotation_max_deg", "a number above rotation_min_deg (" + json::formatNumber(l.rotation_min_deg) + " deg)",
                   json::formatNumber(l.rotation_max_deg));
        if (!(l.tilt_min_deg < l.tilt_max_deg))
            o.fail("tilt_max_deg", "a number above tilt_min_deg (" + json::formatNumber(l.tilt_min_deg) + " deg)",
                   json::formatNumber(l.tilt_max_deg));
        return l;
    }

    CommandRef command(const QJsonValue &value, const std::string &path, const std::string &name) const
    {
        JsonObjectReader o = object(value, path);
        o.refuseUnknown({"table", "address", "value", "done_value", "handshake_timeout_ms", "description"});
        CommandRef c;
        c.name = name;
        c.table = table(o);
        if (c.table != Table::Coil && c.table != Table::Holding)
            o.fail("table", "a coil or a holding register (a command is written)", "\"" + tableName(c.table) + "\"");
        c.address = o.integer("address", Range::between(0, 65535));
        if (c.table == Table::Coil && o.has("value"))
            o.fail("value", "no value (a coil command always writes 1)", "a value");
        if (c.table == Table::Holding)
            c.value = static_cast<std::uint16_t>(o.integer("value", Range::between(0, 65535)));
        if (o.has("done_value")) {
            if (c.table != Table::Holding)
                o.fail("done_value", "no done_value (a handshake needs a holding command register to read back)",
                       "a done_value");
            c.done_value = static_cast<std::uint16_t>(o.integer("done_value", Range::between(0, 65535)));
            if (*c.done_value == c.value)
                o.fail("done_value", "a value other than value (or the command could never be seen taken)",
                       std::to_string(*c.done_value));
        }
        c.handshake_timeout_ms = o.optionalInteger("handshake_timeout_ms", Range::between(1, 60000, "ms"))
                                     .value_or(c.handshake_timeout_ms);
        return c;
    }

    RecordArray records(const QJsonValue &value, const std::string &path, WordOrder order) const
    {
        JsonObjectReader o = object(value, path);
        o.refuseUnknown({"table", "address", "stride", "max_count", "fields", "description"});
        RecordArray r;
        r.table = table(o);
        if (isBitTable(r.table))
            o.fail("table", "a register table (holding or input) for records", "\"" + tableName(r.table) + "\"");
        r.address = o.integer("address", Range::between(0, 65535));
        r.stride = o.integer("stride", Range::between(1, 125, "registers"));
        r.max_count = o.integer("max_count", Range::between(1, 4096));
        if (r.address + r.stride * r.max_count > 65536)
            o.fail("max_count", "records that end by register 65535 (at most "
                                    + std::to_string((65536 - r.address) / r.stride) + ")",
                   std::to_string(r.max_count));
        const std::string fpath = o.pathOf("fields");
        const JsonObjectReader fields = o.object("fields");
        const QJsonObject &entries = fields.raw();
        for (auto it = entries.begin(); it != entries.end(); ++it) {
            const std::string name = it.key().toStdString();
            const std::string qpath = json::keyPath(fpath, name);
            Quantity q = quantity(it.value(), qpath, name, order, "register_offset");
            q.table = r.table;
            if (q.address + q.registers() > r.stride)
                fail(json::keyPath(qpath, "register_offset"),
                     "a field that fits in the record's stride of " + std::to_string(r.stride) + " registers",
                     "an offset of " + std::to_string(q.address) + " for " + std::to_string(q.registers())
                         + " registers");
            r.fields[name] = q;
        }
        return r;
    }

    const std::string &source() const { return source_; }

private:
    std::string source_;
};

// Registers and bits each entry occupies, so that two entries cannot share one by mistake.
// Commands in one holding register (a command word with several values) may share it.
class Occupancy {
public:
    explicit Occupancy(const Parser &p) : parser_(p) {}

    void claimWords(Table t, int first, int count, const std::string &owner)
    {
        for (int a = first; a < first + count; ++a)
            claim(t, a, owner, Kind::Whole, 0);
    }
    void claimBit(const BitRef &b, const std::string &owner)
    {
        claim(b.table, b.address, owner, b.bit < 0 ? Kind::Whole : Kind::Bits, b.bit < 0 ? 0 : 1 << b.bit);
    }
    void claimCommand(const CommandRef &c, const std::string &owner)
    {
        claim(c.table, c.address, owner, c.table == Table::Holding ? Kind::Command : Kind::Whole, 0);
    }

private:
    enum class Kind { Whole, Bits, Command };
    struct Use {
        std::string owner;
        Kind kind;
        int mask;
    };
    void claim(Table t, int address, const std::string &owner, Kind kind, int mask)
    {
        const auto key = std::make_pair(static_cast<int>(t), address);
        auto it = used_.find(key);
        if (it == used_.end()) {
            used_[key] = {owner, kind, mask};
            if (kind == Kind::Bits)
                bit_owners_[key][mask] = owner;
            return;
        }
        Use &u = it->second;
        if (u.kind == Kind::Bits && kind == Kind::Bits) {
            if ((u.mask & mask) == 0) {
                u.mask |= mask;
                bit_owners_[key][mask] = owner;
                return;
            }
            const auto owners = bit_owners_.find(key);
            const auto first = owners == bit_owners_.end() ? std::string() : owners->second[mask];
            parser_.fail(owner, "registers of its own", "an overlap with " + (first.empty() ? u.owner : first) + " ("
                                                          + tableName(t) + " " + std::to_string(address) + ")");
        }
        if (u.kind == Kind::Command && kind == Kind::Command)
            return;
        parser_.fail(owner, "registers of its own",
                     "an overlap with " + u.owner + " (" + tableName(t) + " " + std::to_string(address) + ")");
    }
    const Parser &parser_;
    std::map<std::pair<int, int>, Use> used_;
    std::map<std::pair<int, int>, std::map<int, std::string>> bit_owners_;  // by register, by bit mask
};

} // namespace

StaticLimits parseStaticLimits(const QJsonValue &value, const std::string &source, const std::string &path)
{
    return Parser(source).limits(value, path);
}

RegisterMap parseRegisterMap(const std::string &json, const std::string &source)
{
    const Parser p(source);
    JsonObjectReader root = json::parseJsonObject(json, source);
    root.refuseUnknown({"format", "model", "device", "description", "word_order", "quantities", "status", "commands",
                        "fault_codes", "catalogue", "limits"});
    if (const std::optional<std::string> format = root.optionalString("format");
        format && !format->empty() && *format != "starbench-registermap/1")
        root.fail("format", "\"starbench-registermap/1\"", "\"" + *format + "\"");

    RegisterMap m;
    m.source = source;
    m.model = root.string("model");
    m.device = root.string("device");
    m.description = root.optionalString("description").value_or("");
    m.word_order = Parser::wordOrder(root, WordOrder::ABCD);

    Occupancy occupancy(p);
    auto section = [&](const char *key) {
        const std::optional<JsonObjectReader> v = root.optionalObject(key);
        return v ? v->raw() : QJsonObject();
    };
    const QJsonObject quantities = section("quantities");
    for (auto it = quantities.begin(); it != quantities.end(); ++it) {
        const std::string name = it.key().toStdString();
        const std::string path = "quantities." + name;
        const Quantity q = p.quantity(it.value(), path, name, m.word_order, "address");
        occupancy.claimWords(q.table, q.address, q.registers(), path);
        m.quantities[name] = q;
    }
    const QJsonObject status = section("status");
    for (auto it = status.begin(); it != status.end(); ++it) {
        const std::string name = it.key().toStdString();
        const BitRef b = p.bits(it.value(), "status." + name, name);
        occupancy.claimBit(b, "status." + name);
        for (const BitRef &other : b.any_of)
            occupancy.claimBit(other, "status." + name);
        m.status[name] = b;
    }
    const QJsonObject commands = section("commands");
    for (auto it = commands.begin(); it != commands.end(); ++it) {
        const std::string name = it.key().toStdString();
        const CommandRef c = p.command(it.value(), "commands." + name, name);
        occupancy.claimCommand(c, "commands." + name);
        m.commands[name] = c;
    }
    const QJsonObject faults = section("fault_codes");
    for (auto it = faults.begin(); it != faults.end(); ++it) {
        const std::string path = "fault_codes." + it.key().toStdString();
        bool ok = false;
        const int code = it.key().toInt(&ok);
        if (!ok || code < 1 || code > 65535)
            p.fail(path, "a fault code, a whole number in 1 .. 65535", "\"" + it.key().toStdString() + "\"");
        m.fault_codes[code] = p.faultCode(it.value(), path);
    }
    if (root.has("catalogue")) {
        m.catalogue = p.records(root.take("catalogue"), "catalogue", m.word_order);
        occupancy.claimWords(m.catalogue->table, m.catalogue->address, m.catalogue->stride * m.catalogue->max_count,
                             "catalogue");
    }
    if (root.has("limits"))
        m.limits = p.limits(root.take("limits"), "limits");
    checkRoles(m);
    return m;
}

} // namespace starbench::hal::modbus
