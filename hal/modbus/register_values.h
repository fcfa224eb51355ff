#pragma once

#include "hal/modbus/register_map.h"

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

namespace starbench::hal::modbus {

// Raw words of a quantity for its engineering value (rounded to the nearest count).
// Throws std::invalid_argument naming the quantity for a value that is not finite,
// lies outside the quantity's min..max, or does not fit its type.
std::vector<std::uint16_t> encodeQuantity(const Quantity &q, double value);
// The engineering value of a quantity's raw words (q.registers() of them).
double decodeQuantity(const Quantity &q, std::span<const std::uint16_t> words);

// Read access to the tables of one unit, for decoding by map entry.
class RegisterView {
public:
    virtual ~RegisterView() = default;
    // Throw std::out_of_range when the address was not read (client) or is not served (server).
    virtual std::uint16_t word(Table table, int address) const = 0;
    virtual bool bit(Table table, int address) const = 0;

    double quantity(const Quantity &q) const;
    bool statusBit(const BitRef &b) const;
};

// What a client read in one poll: the blocks of a ReadPlan, by table and address.
class RegisterImage final : public RegisterView {
public:
    void storeWords(Table table, int first, std::span<const std::uint16_t> words);
    void storeBits(Table table, int first, const std::vector<bool> &bits);
    std::uint16_t word(Table table, int address) const override;
    bool bit(Table table, int address) const override;

private:
    std::array<std::map<int, std::uint16_t>, 4> tables_;
};

// The tables a server holds for one unit, each starting at address 0.
class RegisterBank final : public RegisterView {
public:
    RegisterBank(int coils, int discrete_inputs, int holding, int input);
    explicit RegisterBank(const RegisterMap &map);  // sized to what the map spans

    int size(Table table) const;
    std::uint16_t word(Table table, int address) const override;
    bool bit(Table table, int address) const override;
    void setWord(Table table, int address, std::uint16_t value);
    void setBit(Table table, int address, bool value);
    void setQuantity(const Quantity &q, double value);  // encodeQuantity's checks
    void setStatusBit(const BitRef &b, bool value);     // read-modify-write for a register bit
    // Raw storage, for the server's libmodbus mapping.
    const std::vector<std::uint16_t> &words(Table table) const;
    const std::vector<std::uint8_t> &bits(Table table) const;

private:
    std::array<std::vector<std::uint8_t>, 2> bits_;        // coils, discrete inputs
    std::array<std::vector<std::uint16_t>, 2> registers_;  // holding, input
};

// The read requests that fetch a set of entries: neighbouring addresses of one table
// merged into one request where they touch, each request
// within the Modbus limits (125 registers, 2000 bits).
struct ReadBlock {
    Table table;
    int address;
    int count;
};
class ReadPlan {
public:
    void add(Table table, int address, int count);
    void add(const Quantity &q) { add(q.table, q.address, q.registers()); }
    void add(const BitRef &b)
    {
        add(b.table, b.address, 1);
        for (const BitRef &other : b.any_of)
            add(other);
    }
    std::vector<ReadBlock> blocks() const;

private:
    std::vector<ReadBlock> wanted_;
};

} // namespace starbench::hal::modbus
