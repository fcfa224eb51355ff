// The register-map JSON reader: every field is checked where it is read, so each error
// names its dotted path; overlaps and device roles are checked once the map is whole.
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_map_roles.h"
#include "hal/files/json_duplicate_keys.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

namespace starbench::hal::modbus {
namespace {

class Parser {
public:
    explicit Parser(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string &path, const std::string &why) const
    {
        throw std::invalid_argument(source_ + ": " + (path.empty() ? "" : path + ": ") + why);
    }

    QJsonObject object(const QJsonValue &v, const std::string &path) const
    {
        if (!v.isObject())
            fail(path, "must be a JSON object");
        return v.toObject();
    }

    void onlyKeys(const QJsonObject &o, const std::string &path, std::initializer_list<const char *> allowed) const
    {
        for (auto it = o.begin(); it != o.end(); ++it) {
            bool known = false;
            std::string list;
            for (const char *a : allowed) {
                known = known || it.key() == QLatin1String(a);
                list += (list.empty() ? "" : ", ") + std::string(a);
            }
            if (!known)
                fail(join(path, it.key().toStdString()), "unknown key (expected one of " + list + ")");
        }
    }

    std::string string(const QJsonObject &o, const char *key, const std::string &path, bool required) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined()) {
            if (required)
                fail(join(path, key), "missing");
            return {};
        }
        if (!v.isString())
            fail(join(path, key), "must be a string");
        return v.toString().toStdString();
    }

    // "text", or {"text": "...", "class": "transient"|"operator"}: who may clear the fault.
    FaultCode faultCode(const QJsonValue &v, const std::string &path) const
    {
        FaultCode code;
        if (v.isString()) {
            code.text = v.toString().toStdString();
        } else if (v.isObject()) {
            const QJsonObject o = v.toObject();
            onlyKeys(o, path, {"text", "class"});
            code.text = string(o, "text", path, true);
            const std::string fault_class = string(o, "class", path, false);
            if (fault_class == "transient")
                code.fault_class = FaultClass::Transient;
            else if (!fault_class.empty() && fault_class != "operator")
                fail(join(path, "class"), "must be \"transient\" or \"operator\", got \"" + fault_class + "\"");
        } else {
            fail(path, "must be a text or an object {\"text\", \"class\"}");
        }
        if (code.text.empty())
            fail(path, "the text of a fault code must be a non-empty string");
        return code;
    }

    std::optional<double> number(const QJsonObject &o, const char *key, const std::string &path) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return std::nullopt;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            fail(join(path, key), "must be a finite number");
        return v.toDouble();
    }

    int integer(const QJsonObject &o, const char *key, const std::string &path, int lo, int hi,
                std::optional<int> fallback = std::nullopt) const
    {
        const std::optional<double> v = number(o, key, path);
        if (!v) {
            if (fallback)
                return *fallback;
            fail(join(path, key), "missing");
        }
        if (*v != std::floor(*v) || *v < lo || *v > hi)
            fail(join(path, key), "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got "
                                      + QString::number(*v).toStdString());
        return static_cast<int>(*v);
    }

    Table table(const QJsonObject &o, const std::string &path) const
    {
        const std::string t = string(o, "table", path, true);
        if (t == "coil") return Table::Coil;
        if (t == "discrete_input") return Table::DiscreteInput;
        if (t == "holding") return Table::Holding;
        if (t == "input") return Table::Input;
        fail(join(path, "table"), "unknown table \"" + t + "\" (expected coil, discrete_input, holding or input)");
    }

    ValueType type(const QJsonObject &o, const std::string &path) const
    {
        const std::string t = string(o, "type", path, true);
        for (ValueType v : {ValueType::U16, ValueType::S16, ValueType::U32, ValueType::S32, ValueType::Float32})
            if (typeName(v) == t)
                return v;
        fail(join(path, "type"), "unknown type \"" + t + "\" (expected u16, s16, u32, s32 or float32)");
    }

    WordOrder wordOrder(const QJsonObject &o, const std::string &path, WordOrder fallback) const
    {
        const std::string text = string(o, "word_order", path, false);
        if (text.empty())
            return fallback;
        try {
            return parseWordOrder(text);
        } catch (const std::invalid_argument &e) {
            fail(join(path, "word_order"), e.what());
        }
    }

    // A quantity's fields; `address_key` is "address", or "register_offset" inside a record.
    Quantity quantity(const QJsonValue &value, const std::string &path, const std::string &name, WordOrder order,
                      const char *address_key) const
    {
        const QJsonObject o = object(value, path);
        onlyKeys(o, path, {"table", address_key, "type", "word_order", "scale", "offset", "unit", "min", "max",
                           "values", "description"});
        Quantity q;
        q.name = name;
        if (std::string(address_key) == "address") {
            q.table = table(o, path);
            if (isBitTable(q.table))
                fail(join(path, "table"), "a quantity needs a register table (holding or input), got \""
                                              + tableName(q.table) + "\"");
        }
        q.type = type(o, path);
        q.address = integer(o, address_key, path, 0, 65536 - q.registers());
        q.word_order = wordOrder(o, path, order);
        q.scale.scale = number(o, "scale", path).value_or(1.0);
        if (q.scale.scale == 0.0)
            fail(join(path, "scale"), "must not be zero");
        q.scale.offset = number(o, "offset", path).value_or(0.0);
        q.unit = string(o, "unit", path, false);
        q.min_value = number(o, "min", path);
        q.max_value = number(o, "max", path);
        if (q.min_value && q.max_value && *q.min_value > *q.max_value)
            fail(join(path, "min"), "is above max");
        const QJsonValue values = o.value(QLatin1String("values"));
        if (!values.isUndefined()) {
            const std::string vpath = join(path, "values");
            const QJsonObject vo = object(values, vpath);
            const bool is_signed = q.type == ValueType::S16 || q.type == ValueType::S32;
            for (auto it = vo.begin(); it != vo.end(); ++it)
                q.values[it.key().toStdString()] =
                    integer(vo, it.key().toUtf8().constData(), vpath, is_signed ? -32768 : 0, is_signed ? 32767 : 65535);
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
            fail(path, "an array of status bits needs 1 to 16 entries (their OR), got " + std::to_string(list.size()));
        BitRef first = bit(list.at(0), path + "[0]", name);
        for (qsizetype i = 1; i < list.size(); ++i)
            first.any_of.push_back(bit(list.at(i), path + "[" + std::to_string(i) + "]", name));
        return first;
    }

    BitRef bit(const QJsonValue &value, const std::string &path, const std::string &name) const
    {
        const QJsonObject o = object(value, path);
        onlyKeys(o, path, {"table", "address", "bit", "invert", "description"});
        BitRef b;
        b.name = name;
        b.table = table(o, path);
        b.address = integer(o, "address", path, 0, 65535);
        const bool has_bit = o.contains(QLatin1String("bit"));
        if (isBitTable(b.table) && has_bit)
            fail(join(path, "bit"), "only a bit of a register has a bit number; a " + tableName(b.table)
                                        + " is a bit already");
        if (!isBitTable(b.table))
            b.bit = integer(o, "bit", path, 0, 15);
        b.inverted = boolean(o, "invert", path, false);
        return b;
    }

    bool boolean(const QJsonObject &o, const char *key, const std::string &path, bool fallback) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return fallback;
        if (!v.isBool())
            fail(join(path, key), "must be true or false");
        return v.toBool();
    }

    StaticLimits limits(const QJsonValue &value, const std::string &path) const
    {
        const QJsonObject o = object(value, path);
        onlyKeys(o, path, {"rotation_min_deg", "rotation_max_deg", "tilt_min_deg", "tilt_max_deg", "description"});
        auto need = [&](const char *key) {
            const std::optional<double> v = number(o, key, path);
            if (!v)
                fail(join(path, key), "missing");
            return *v;
        };
        StaticLimits l{need("rotation_min_deg"), need("rotation_max_deg"), need("tilt_min_deg"), need("tilt_max_deg")};
        if (!(l.rotation_min_deg < l.rotation_max_deg))
            fail(join(path, "rotation_max_deg"), "must be above rotation_min_deg");
        if (!(l.tilt_min_deg < l.tilt_max_deg))
            fail(join(path, "tilt_max_deg"), "must be above tilt_min_deg");
        return l;
    }

    CommandRef command(const QJsonValue &value, const std::string &path, const std::string &name) const
    {
        const QJsonObject o = object(value, path);
        onlyKeys(o, path, {"table", "address", "value", "done_value", "handshake_timeout_ms", "description"});
        CommandRef c;
        c.name = name;
        c.table = table(o, path);
        if (c.table != Table::Coil && c.table != Table::Holding)
            fail(join(path, "table"), "a command is written: it needs a coil or a holding register, got \""
                                          + tableName(c.table) + "\"");
        c.address = integer(o, "address", path, 0, 65535);
        if (c.table == Table::Coil && o.contains(QLatin1String("value")))
            fail(join(path, "value"), "a coil command always writes 1");
        if (c.table == Table::Holding)
            c.value = static_cast<std::uint16_t>(integer(o, "value", path, 0, 65535));
        if (o.contains(QLatin1String("done_value"))) {
            if (c.table != Table::Holding)
                fail(join(path, "done_value"), "a handshake needs a holding command register to read back");
            c.done_value = static_cast<std::uint16_t>(integer(o, "done_value", path, 0, 65535));
            if (*c.done_value == c.value)
                fail(join(path, "done_value"), "must differ from value, or the command could never be seen taken");
        }
        if (o.contains(QLatin1String("handshake_timeout_ms")))
            c.handshake_timeout_ms = integer(o, "handshake_timeout_ms", path, 1, 60000);
        return c;
    }

    RecordArray records(const QJsonValue &value, const std::string &path, WordOrder order) const
    {
        const QJsonObject o = object(value, path);
        onlyKeys(o, path, {"table", "address", "stride", "max_count", "fields", "description"});
        RecordArray r;
        r.table = table(o, path);
        if (isBitTable(r.table))
            fail(join(path, "table"), "records need a register table (holding or input)");
        r.address = integer(o, "address", path, 0, 65535);
        r.stride = integer(o, "stride", path, 1, 125);
        r.max_count = integer(o, "max_count", path, 1, 4096);
        if (r.address + r.stride * r.max_count > 65536)
            fail(join(path, "max_count"), "the records run past register 65535");
        const std::string fpath = join(path, "fields");
        const QJsonObject fields = object(o.value(QLatin1String("fields")), fpath);
        for (auto it = fields.begin(); it != fields.end(); ++it) {
            const std::string name = it.key().toStdString();
            Quantity q = quantity(it.value(), join(fpath, name), name, order, "register_offset");
            q.table = r.table;
            if (q.address + q.registers() > r.stride)
                fail(join(join(fpath, name), "register_offset"), "the field does not fit in the record's stride of "
                                                            + std::to_string(r.stride) + " registers");
            r.fields[name] = q;
        }
        return r;
    }

    static std::string join(const std::string &path, const std::string &key) { return path.empty() ? key : path + "." + key; }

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
            parser_.fail(owner, "overlaps " + (first.empty() ? u.owner : first) + " (" + tableName(t) + " "
                                    + std::to_string(address) + ")");
        }
        if (u.kind == Kind::Command && kind == Kind::Command)
            return;
        parser_.fail(owner, "overlaps " + u.owner + " (" + tableName(t) + " " + std::to_string(address) + ")");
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
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
    if (doc.isNull())
        p.fail("", "malformed JSON at offset " + std::to_string(error.offset) + ": " + error.errorString().toStdString());
    if (!doc.isObject())
        p.fail("", "a register map must be a JSON object");
    files::rejectDuplicateJsonKeys(json, source);
    const QJsonObject root = doc.object();
    p.onlyKeys(root, "", {"format", "model", "device", "description", "word_order", "quantities", "status", "commands",
                          "fault_codes", "catalogue", "limits"});
    const std::string format = p.string(root, "format", "", false);
    if (!format.empty() && format != "starbench-registermap/1")
        p.fail("format", "unknown format \"" + format + "\" (expected starbench-registermap/1)");

    RegisterMap m;
    m.source = source;
    m.model = p.string(root, "model", "", true);
    m.device = p.string(root, "device", "", true);
    m.description = p.string(root, "description", "", false);
    m.word_order = p.wordOrder(root, "", WordOrder::ABCD);

    Occupancy occupancy(p);
    auto section = [&](const char *key) {
        const QJsonValue v = root.value(QLatin1String(key));
        return v.isUndefined() ? QJsonObject() : p.object(v, key);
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
            p.fail(path, "a fault code must be an integer 1..65535");
        m.fault_codes[code] = p.faultCode(it.value(), path);
    }
    if (root.contains(QLatin1String("catalogue"))) {
        m.catalogue = p.records(root.value(QLatin1String("catalogue")), "catalogue", m.word_order);
        occupancy.claimWords(m.catalogue->table, m.catalogue->address, m.catalogue->stride * m.catalogue->max_count,
                             "catalogue");
    }
    if (root.contains(QLatin1String("limits")))
        m.limits = p.limits(root.value(QLatin1String("limits")), "limits");
    checkRoles(m);
    return m;
}

} // namespace starbench::hal::modbus
