#pragma once

// The star-sensor protocol over TCP (docs/SENSOR_PROTOCOL.md): length-prefixed binary
// messages, little-endian. Every message is a 16-byte header and a payload:
//
//   u32 magic (kMagic)  u16 version  u16 type  u32 request id  u32 payload length
//
// A client sends one request and waits for its reply (same request id) before the next.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench::hal::remote {

constexpr std::uint32_t kMagic = 0x50534253;  // "SBSP" on the wire
constexpr std::uint16_t kProtocolVersion = 1;
constexpr std::size_t kHeaderBytes = 16;
// The largest payloads accepted: requests are a few numbers; a reply carries at most a
// 8192 x 8192 frame.
constexpr std::uint32_t kMaxRequestPayload = 64;
constexpr std::uint32_t kMaxReplyPayload = 8192u * 8192u * 2u + 256u;
constexpr std::size_t kMaxErrorText = 4096;

enum class MessageType : std::uint16_t {
    // Requests.
    GetInfo = 0x01,
    SetExposure = 0x02,      // f64 exposure_ms
    GetExposure = 0x03,
    SetGain = 0x04,          // f64 gain_e_per_adu
    GetGain = 0x05,
    CaptureFull = 0x06,
    CaptureWindow = 0x07,    // i32 x, y, width, height
    GetTemperature = 0x08,
    SetAttitudeRate = 0x09,  // f64 rate_hz
    GetAttitudeRate = 0x0A,
    NextAttitude = 0x0B,
    // Replies.
    Ok = 0x80,
    Info = 0x81,
    Number = 0x82,
    Frame = 0x83,
    Attitude = 0x84,
    Error = 0xFF,
};

// "GetInfo", "Frame", ...; "type 0x1234" for a value the protocol does not define.
std::string messageTypeName(std::uint16_t type);
bool isRequest(std::uint16_t type);

// What an Error reply says went wrong.
enum class ErrorCode : std::uint16_t {
    DeviceFault = 1,         // the sensor refused or failed (the text is the DeviceFault's)
    Malformed = 2,           // a payload of the wrong length or with bad values
    UnsupportedVersion = 3,  // the request's protocol version is not this server's
    UnknownType = 4,         // not a request this protocol defines
    TooLarge = 5,            // a payload longer than the limit
    BadMagic = 6,            // not a message of this protocol
    ServerFailure = 7,       // anything else that went wrong in the server
};
std::string errorCodeName(ErrorCode code);

// A message that breaks the protocol; what() names what was wrong.
class ProtocolError : public std::runtime_error {
public:
    ProtocolError(ErrorCode code, const std::string &what) : std::runtime_error(what), code_(code) {}
    ErrorCode code() const { return code_; }

private:
    ErrorCode code_;
};

struct MessageHeader {
    std::uint32_t magic = kMagic;
    std::uint16_t version = kProtocolVersion;
    std::uint16_t type = 0;
    std::uint32_t request_id = 0;
    std::uint32_t payload_length = 0;
};

// The header's fields as they arrived, unchecked (bytes: kHeaderBytes of them).
MessageHeader readHeader(std::span<const std::uint8_t> bytes);
// Throws ProtocolError for a wrong magic (BadMagic), another version
// (UnsupportedVersion) or a payload longer than `max_payload` (TooLarge).
void checkHeader(const MessageHeader &header, std::uint32_t max_payload);

// A whole message: the header (with payload_length set from `payload`) and the payload.
std::vector<std::uint8_t> encodeMessage(MessageType type, std::uint32_t request_id,
                                        std::span<const std::uint8_t> payload);

// Appends little-endian values to a payload.
class PayloadWriter {
public:
    PayloadWriter &u8(std::uint8_t v);
    PayloadWriter &u16(std::uint16_t v);
    PayloadWriter &u32(std::uint32_t v);
    PayloadWriter &u64(std::uint64_t v);
    PayloadWriter &i32(std::int32_t v);
    PayloadWriter &f64(double v);
    PayloadWriter &bytes(std::span<const std::uint8_t> v);
    PayloadWriter &pixels(std::span<const std::uint16_t> v);
    std::vector<std::uint8_t> take() { return std::move(bytes_); }
    void reserve(std::size_t n) { bytes_.reserve(n); }

private:
    std::vector<std::uint8_t> bytes_;
};

// Reads little-endian values from a payload of message `what` ("Frame"); running past
// its end or leaving bytes unread (finish) throws ProtocolError(Malformed) naming it.
class PayloadReader {
public:
    PayloadReader(std::span<const std::uint8_t> payload, std::string what) : data_(payload), what_(std::move(what)) {}
    std::uint8_t u8();
    std::uint16_t u16();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int32_t i32();
    double f64();
    bool flag();  // a u8 that must be 0 or 1
    std::span<const std::uint8_t> bytes(std::size_t n);
    void pixels(std::size_t count, std::vector<std::uint16_t> &into);
    std::size_t remaining() const { return data_.size() - offset_; }
    void finish() const;
    [[noreturn]] void fail(const std::string &why) const;

private:
    std::span<const std::uint8_t> need(std::size_t n, const char *what);
    std::span<const std::uint8_t> data_;
    std::size_t offset_ = 0;
    std::string what_;
};

} // namespace starbench::hal::remote
