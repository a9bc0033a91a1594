#pragma once
// The robot link's framing: every message is a 16-byte header and a payload, little-endian.
//
//   offset  size  field
//   0       4     magic "PDKR"
//   4       2     protocol version (kProtocolVersion)
//   6       2     message type (MessageType)
//   8       4     request id: a reply carries the id of its request; 0 for unsolicited messages
//   12      4     payload length in bytes, at most kMaxPayload
//
// A payload may end in up to kMaxPadding zero bytes after its last field (the length counts
// them): robot programs whose sockets carry fixed 16-byte records (KUKA EthernetKRL) pad every
// message to a multiple of 16 bytes.
//
// The framer takes bytes as they arrive and hands out whole frames; whatever is wrong with the
// stream (magic, version, type, length) is an error naming the field, never a crash, and the
// stream is to be closed after it (a length cannot be trusted once one header was wrong).

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.hpp"

namespace pdk::robot_link {

inline constexpr std::array<std::uint8_t, 4> kMagic = {'P', 'D', 'K', 'R'};
inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderSize = 16;
/// The largest payload either side sends or accepts (64 KiB: over 1100 waypoints of 6 joints).
inline constexpr std::uint32_t kMaxPayload = 64 * 1024;
/// The longest text field (names, fault texts).
inline constexpr std::size_t kMaxText = 1024;
/// The most zero bytes a payload may carry after its last field.
inline constexpr std::size_t kMaxPadding = 15;
/// The most joints a robot may have on this link.
inline constexpr std::size_t kMaxJoints = 32;
/// The port robot programs listen on unless configured otherwise.
inline constexpr int kDefaultPort = 30010;

enum class MessageType : std::uint16_t {
  Hello = 1,        ///< client -> robot: who connects
  HelloReply = 2,   ///< robot -> client: the robot's joints and state period
  GetState = 3,     ///< client -> robot
  State = 4,        ///< robot -> client: reply, or streamed during a motion (request id 0)
  Move = 5,         ///< client -> robot: one chunk of time-stamped waypoints
  Ack = 6,          ///< robot -> client: the request was accepted
  Stop = 7,         ///< client -> robot: halt at once
  SetOutput = 8,    ///< client -> robot
  ReadInput = 9,    ///< client -> robot
  InputValue = 10,  ///< robot -> client
  Fault = 11,       ///< robot -> client: a refused request, or a fault during a motion
  MotionDone = 12,  ///< robot -> client: the motion reached its last waypoint
  SetSpeed = 13,    ///< client -> robot: speed override for the next motions
};

/// Name of a message type ("move"), or "unknown".
std::string_view toString(MessageType type);
/// True for the types of this protocol version.
bool isKnownType(std::uint16_t type);

struct Header {
  std::uint16_t version = kProtocolVersion;
  MessageType type = MessageType::Hello;
  std::uint32_t request = 0;
  std::uint32_t length = 0;
};

struct Frame {
  Header header;
  std::vector<std::uint8_t> payload;
};

/// Header and payload as bytes; LimitExceeded when the payload is larger than kMaxPayload.
/// With `padTo` 16, zero bytes are added so that the frame's size is a multiple of 16.
Result<std::vector<std::uint8_t>> encodeFrame(MessageType type, std::uint32_t request,
                                              std::span<const std::uint8_t> payload,
                                              std::uint16_t version = kProtocolVersion,
                                              std::size_t padTo = 1);

/// Checks a header: FormatError (magic, type), Unsupported (version), LimitExceeded (length).
Result<Header> decodeHeader(std::span<const std::uint8_t, kHeaderSize> bytes);

/// Cuts a byte stream into frames.
class Framer {
 public:
  void append(std::span<const std::uint8_t> bytes);
  /// The next whole frame, nothing while one is incomplete, or the error of a bad header. After
  /// an error the framer stays failed.
  Result<std::optional<Frame>> next();
  /// Bytes received but not yet handed out.
  std::size_t buffered() const { return buffer_.size() - start_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
  std::optional<Error> failed_;
};

/// Appends little-endian values to a payload.
class Writer {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void f64(double v);
  /// u16 length and the bytes, cut at kMaxText.
  void text(std::string_view s);
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads little-endian values from a payload; after the first short read every read fails and
/// error() names the message, the field and how many bytes were missing.
class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, std::string_view message)
      : bytes_(bytes), message_(message) {}
  std::uint8_t u8(const char* field);
  std::uint16_t u16(const char* field);
  std::uint32_t u32(const char* field);
  double f64(const char* field);
  std::string text(const char* field);
  std::size_t remaining() const { return ok() ? bytes_.size() - at_ : 0; }
  bool ok() const { return !error_; }
  /// Fails with `problem` (a field's value is out of range).
  void refuse(std::string problem);
  /// FormatError: the first problem, or bytes after the last field other than padding.
  Status finish() const;

 private:
  bool take(std::size_t n, const char* field);
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  std::string message_;
  std::optional<std::string> error_;
};

}  // namespace pdk::robot_link
