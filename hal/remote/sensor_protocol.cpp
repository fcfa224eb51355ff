#include "hal/remote/sensor_protocol.h"

#include <bit>
#include <cstdio>
#include <cstring>

namespace starbench::hal::remote {
namespace {

std::string hex(std::uint32_t v, int digits)
{
    char text[16];
    std::snprintf(text, sizeof text, "0x%0*X", digits, static_cast<unsigned>(v));
    return text;
}

template <typename T> void putLittle(std::vector<std::uint8_t> &out, T v)
{
    for (std::size_t i = 0; i < sizeof(T); ++i)
        out.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu));
}

template <typename T> T getLittle(std::span<const std::uint8_t> in)
{
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
        v = static_cast<T>(v | (static_cast<T>(in[i]) << (8 * i)));
    return v;
}

} // namespace

std::string messageTypeName(std::uint16_t type)
{
    switch (static_cast<MessageType>(type)) {
    case MessageType::GetInfo: return "GetInfo";
    case MessageType::SetExposure: return "SetExposure";
    case MessageType::GetExposure: return "GetExposure";
    case MessageType::SetGain: return "SetGain";
    case MessageType::GetGain: return "GetGain";
    case MessageType::CaptureFull: return "CaptureFull";
    case MessageType::CaptureWindow: return "CaptureWindow";
    case MessageType::GetTemperature: return "GetTemperature";
    case MessageType::SetAttitudeRate: return "SetAttitudeRate";
    case MessageType::GetAttitudeRate: return "GetAttitudeRate";
    case MessageType::NextAttitude: return "NextAttitude";
    case MessageType::Ok: return "Ok";
    case MessageType::Info: return "Info";
    case MessageType::Number: return "Number";
    case MessageType::Frame: return "Frame";
    case MessageType::Attitude: return "Attitude";
    case MessageType::Error: return "Error";
    }
    return "type " + hex(type, 4);
}

bool isRequest(std::uint16_t type)
{
    return type >= static_cast<std::uint16_t>(MessageType::GetInfo)
           && type <= static_cast<std::uint16_t>(MessageType::NextAttitude);
}

std::string errorCodeName(ErrorCode code)
{
    switch (code) {
    case ErrorCode::DeviceFault: return "device fault";
    case ErrorCode::Malformed: return "malformed message";
    case ErrorCode::UnsupportedVersion: return "unsupported version";
    case ErrorCode::UnknownType: return "unknown message type";
    case ErrorCode::TooLarge: return "message too large";
    case ErrorCode::BadMagic: return "not a star-sensor protocol message";
    case ErrorCode::ServerFailure: return "server failure";
    }
    return "error " + std::to_string(static_cast<int>(code));
}

MessageHeader readHeader(std::span<const std::uint8_t> bytes)
{
    if (bytes.size() < kHeaderBytes)
        throw ProtocolError(ErrorCode::Malformed, "truncated header: " + std::to_string(bytes.size()) + " of "
                                                      + std::to_string(kHeaderBytes) + " bytes");
    MessageHeader h;
    h.magic = getLittle<std::uint32_t>(bytes.subspan(0, 4));
    h.version = getLittle<std::uint16_t>(bytes.subspan(4, 2));
    h.type = getLittle<std::uint16_t>(bytes.subspan(6, 2));
    h.request_id = getLittle<std::uint32_t>(bytes.subspan(8, 4));
    h.payload_length = getLittle<std::uint32_t>(bytes.subspan(12, 4));
    return h;
}

void checkHeader(const MessageHeader &header, std::uint32_t max_payload)
{
    if (header.magic != kMagic)
        throw ProtocolError(ErrorCode::BadMagic, "bad magic " + hex(header.magic, 8) + " (expected " + hex(kMagic, 8)
                                                     + ", \"SBSP\"): not a star-sensor protocol message");
    if (header.version != kProtocolVersion)
        throw ProtocolError(ErrorCode::UnsupportedVersion, "protocol version " + std::to_string(header.version)
                                                               + " is not supported (this side speaks version "
                                                               + std::to_string(kProtocolVersion) + ")");
    if (header.payload_length > max_payload)
        throw ProtocolError(ErrorCode::TooLarge, messageTypeName(header.type) + " payload of "
                                                     + std::to_string(header.payload_length)
                                                     + " bytes exceeds the limit of " + std::to_string(max_payload));
}

std::vector<std::uint8_t> encodeMessage(MessageType type, std::uint32_t request_id, std::span<const std::uint8_t> payload)
{
    std::vector<std::uint8_t> out;
    out.reserve(kHeaderBytes + payload.size());
    putLittle(out, kMagic);
    putLittle(out, kProtocolVersion);
    putLittle(out, static_cast<std::uint16_t>(type));
    putLittle(out, request_id);
    putLittle(out, static_cast<std::uint32_t>(payload.size()));
    out.insert(out.end(), payload.begin(), payload.end());
    return out;
}

PayloadWriter &PayloadWriter::u8(std::uint8_t v)
{
    bytes_.push_back(v);
    return *this;
}
PayloadWriter &PayloadWriter::u16(std::uint16_t v)
{
    putLittle(bytes_, v);
    return *this;
}
PayloadWriter &PayloadWriter::u32(std::uint32_t v)
{
    putLittle(bytes_, v);
    return *this;
}
PayloadWriter &PayloadWriter::u64(std::uint64_t v)
{
    putLittle(bytes_, v);
    return *this;
}
PayloadWriter &PayloadWriter::i32(std::int32_t v) { return u32(static_cast<std::uint32_t>(v)); }
PayloadWriter &PayloadWriter::f64(double v) { return u64(std::bit_cast<std::uint64_t>(v)); }
PayloadWriter &PayloadWriter::bytes(std::span<const std::uint8_t> v)
{
    bytes_.insert(bytes_.end(), v.begin(), v.end());
    return *this;
}

PayloadWriter &PayloadWriter::pixels(std::span<const std::uint16_t> v)
{
    if (v.empty())
        return *this;  // memcpy from an empty span's null data() is undefined
    const std::size_t at = bytes_.size();
    bytes_.resize(at + 2 * v.size());
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(bytes_.data() + at, v.data(), 2 * v.size());
    } else {
        for (std::size_t i = 0; i < v.size(); ++i) {
            bytes_[at + 2 * i] = static_cast<std::uint8_t>(v[i] & 0xFFu);
            bytes_[at + 2 * i + 1] = static_cast<std::uint8_t>(v[i] >> 8);
        }
    }
    return *this;
}

std::span<const std::uint8_t> PayloadReader::need(std::size_t n, const char *what)
{
    if (remaining() < n)
        fail("truncated at byte " + std::to_string(offset_) + ": " + what + " needs " + std::to_string(n)
             + " bytes, " + std::to_string(remaining()) + " left");
    const auto part = data_.subspan(offset_, n);
    offset_ += n;
    return part;
}

std::uint8_t PayloadReader::u8() { return need(1, "u8")[0]; }
std::uint16_t PayloadReader::u16() { return getLittle<std::uint16_t>(need(2, "u16")); }
std::uint32_t PayloadReader::u32() { return getLittle<std::uint32_t>(need(4, "u32")); }
std::uint64_t PayloadReader::u64() { return getLittle<std::uint64_t>(need(8, "u64")); }
std::int32_t PayloadReader::i32() { return static_cast<std::int32_t>(getLittle<std::uint32_t>(need(4, "i32"))); }
double PayloadReader::f64() { return std::bit_cast<double>(getLittle<std::uint64_t>(need(8, "f64"))); }

bool PayloadReader::flag()
{
    const std::size_t at = offset_;
    const std::uint8_t v = u8();
    if (v > 1)
        fail("byte " + std::to_string(at) + " is a flag (0 or 1), got " + std::to_string(v));
    return v == 1;
}

std::span<const std::uint8_t> PayloadReader::bytes(std::size_t n) { return need(n, "text"); }

void PayloadReader::pixels(std::size_t count, std::vector<std::uint16_t> &into)
{
    if (count > remaining() / 2)
        fail("truncated at byte " + std::to_string(offset_) + ": " + std::to_string(count) + " pixels need "
             + std::to_string(2 * count) + " bytes, " + std::to_string(remaining()) + " left");
    const auto raw = need(2 * count, "pixels");
    into.resize(count);
    if (count == 0)
        return;  // an empty region: memcpy into an empty vector's null data() is undefined
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(into.data(), raw.data(), 2 * count);
    } else {
        for (std::size_t i = 0; i < count; ++i)
            into[i] = static_cast<std::uint16_t>(raw[2 * i] | (raw[2 * i + 1] << 8));
    }
}

void PayloadReader::finish() const
{
    if (remaining() != 0)
        fail(std::to_string(remaining()) + " unexpected bytes after byte " + std::to_string(offset_));
}

void PayloadReader::fail(const std::string &why) const
{
    throw ProtocolError(ErrorCode::Malformed, what_ + " payload of " + std::to_string(data_.size()) + " bytes: " + why);
}

} // namespace starbench::hal::remote
