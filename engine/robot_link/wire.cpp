#include "engine/robot_link/wire.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "engine/core/text.hpp"

namespace pdk::robot_link {

namespace {

std::uint32_t load32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}
std::uint16_t load16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}
void store32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void store16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

}  // namespace

std::string_view toString(MessageType type) {
  switch (type) {
    case MessageType::Hello: return "hello";
    case MessageType::HelloReply: return "hello reply";
    case MessageType::GetState: return "get state";
    case MessageType::State: return "state";
    case MessageType::Move: return "move";
    case MessageType::Ack: return "ack";
    case MessageType::Stop: return "stop";
    case MessageType::SetOutput: return "set output";
    case MessageType::ReadInput: return "read input";
    case MessageType::InputValue: return "input value";
    case MessageType::Fault: return "fault";
    case MessageType::MotionDone: return "motion done";
    case MessageType::SetSpeed: return "set speed";
  }
  return "unknown";
}

bool isKnownType(std::uint16_t type) {
  return type >= static_cast<std::uint16_t>(MessageType::Hello) &&
         type <= static_cast<std::uint16_t>(MessageType::SetSpeed);
}

Result<std::vector<std::uint8_t>> encodeFrame(MessageType type, std::uint32_t request,
                                              std::span<const std::uint8_t> payload,
                                              std::uint16_t version, std::size_t padTo) {
  const std::size_t padding =
      padTo > 1 ? std::min(kMaxPadding, (padTo - payload.size() % padTo) % padTo) : 0;
  if (payload.size() + padding > kMaxPayload)
    return fail(ErrorCode::LimitExceeded,
                formatText("a %s message of %zu bytes is larger than the robot link's limit of "
                           "%u bytes",
                           std::string(toString(type)).c_str(), payload.size(), kMaxPayload));
  std::vector<std::uint8_t> out;
  out.reserve(kHeaderSize + payload.size());
  out.insert(out.end(), kMagic.begin(), kMagic.end());
  store16(out, version);
  store16(out, static_cast<std::uint16_t>(type));
  store32(out, request);
  store32(out, static_cast<std::uint32_t>(payload.size() + padding));
  out.insert(out.end(), payload.begin(), payload.end());
  out.insert(out.end(), padding, 0);
  return out;
}

Result<Header> decodeHeader(std::span<const std::uint8_t, kHeaderSize> b) {
  if (!std::equal(kMagic.begin(), kMagic.end(), b.begin()))
    return fail(ErrorCode::FormatError,
                formatText("the peer sent bytes that are no robot link message (magic %02x %02x "
                           "%02x %02x, expected \"PDKR\"); is another program listening at that "
                           "port?",
                           b[0], b[1], b[2], b[3]));
  Header h;
  h.version = load16(&b[4]);
  const std::uint16_t type = load16(&b[6]);
  h.request = load32(&b[8]);
  h.length = load32(&b[12]);
  if (h.version != kProtocolVersion)
    return fail(ErrorCode::Unsupported,
                formatText("the peer speaks robot link protocol version %u, this side version %u; "
                           "install the robot program of the same version",
                           h.version, kProtocolVersion));
  if (!isKnownType(type))
    return fail(ErrorCode::FormatError,
                formatText("unknown robot link message type %u (version %u knows 1..%u)", type,
                           kProtocolVersion, static_cast<unsigned>(MessageType::SetSpeed)));
  h.type = static_cast<MessageType>(type);
  if (h.length > kMaxPayload)
    return fail(ErrorCode::LimitExceeded,
                formatText("a %s message announces %u payload bytes, more than the limit of %u",
                           std::string(toString(h.type)).c_str(), h.length, kMaxPayload));
  return h;
}

void Framer::append(std::span<const std::uint8_t> bytes) {
  if (start_ > 0 && start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

Result<std::optional<Frame>> Framer::next() {
  if (failed_) return std::unexpected(*failed_);
  if (buffered() < kHeaderSize) return std::optional<Frame>{};
  auto header = decodeHeader(std::span<const std::uint8_t, kHeaderSize>(buffer_.data() + start_,
                                                                         kHeaderSize));
  if (!header) {
    failed_ = header.error();
    return std::unexpected(*failed_);
  }
  if (buffered() < kHeaderSize + header->length) return std::optional<Frame>{};
  Frame frame{*header, {}};
  const auto first = buffer_.begin() + static_cast<std::ptrdiff_t>(start_ + kHeaderSize);
  frame.payload.assign(first, first + header->length);
  start_ += kHeaderSize + header->length;
  if (start_ > 4 * kMaxPayload) {  // keep the buffer small on a long stream
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  return std::optional<Frame>(std::move(frame));
}

void Writer::u16(std::uint16_t v) { store16(bytes_, v); }
void Writer::u32(std::uint32_t v) { store32(bytes_, v); }
void Writer::f64(double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  store32(bytes_, static_cast<std::uint32_t>(bits));
  store32(bytes_, static_cast<std::uint32_t>(bits >> 32));
}
void Writer::text(std::string_view s) {
  const auto n = std::min(s.size(), kMaxText);
  u16(static_cast<std::uint16_t>(n));
  bytes_.insert(bytes_.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
}

bool Reader::take(std::size_t n, const char* field) {
  if (error_) return false;
  if (bytes_.size() - at_ < n) {
    error_ = formatText("a %s message ends inside its field '%s' (%zu of %zu bytes there)",
                        message_.c_str(), field, bytes_.size() - at_, n);
    return false;
  }
  return true;
}
std::uint8_t Reader::u8(const char* field) {
  if (!take(1, field)) return 0;
  return bytes_[at_++];
}
std::uint16_t Reader::u16(const char* field) {
  if (!take(2, field)) return 0;
  const auto v = load16(&bytes_[at_]);
  at_ += 2;
  return v;
}
std::uint32_t Reader::u32(const char* field) {
  if (!take(4, field)) return 0;
  const auto v = load32(&bytes_[at_]);
  at_ += 4;
  return v;
}
double Reader::f64(const char* field) {
  if (!take(8, field)) return 0;
  const std::uint64_t bits = load32(&bytes_[at_]) | std::uint64_t(load32(&bytes_[at_ + 4])) << 32;
  at_ += 8;
  return std::bit_cast<double>(bits);
}
std::string Reader::text(const char* field) {
  const std::size_t n = u16(field);
  if (n > kMaxText) {
    refuse(formatText("field '%s' is %zu bytes long, more than the limit of %zu", field, n,
                      kMaxText));
    return {};
  }
  if (!take(n, field)) return {};
  std::string s(reinterpret_cast<const char*>(&bytes_[at_]), n);
  at_ += n;
  return s;
}
void Reader::refuse(std::string problem) {
  if (!error_) error_ = "a " + message_ + " message is malformed: " + problem;
}
Status Reader::finish() const {
  if (error_) return fail(ErrorCode::FormatError, *error_);
  const bool padding = bytes_.size() - at_ <= kMaxPadding &&
                       std::all_of(bytes_.begin() + static_cast<std::ptrdiff_t>(at_), bytes_.end(),
                                   [](std::uint8_t b) { return b == 0; });
  if (!padding)
    return fail(ErrorCode::FormatError,
                formatText("a %s message carries %zu bytes after its last field", message_.c_str(),
                           bytes_.size() - at_));
  return {};
}

}  // namespace pdk::robot_link
