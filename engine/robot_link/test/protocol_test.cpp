// The robot link protocol: every message survives a round trip, and truncated, oversized,
// unknown-type, unknown-version and random input is refused with an error naming what is wrong.

#include <gtest/gtest.h>

#include <random>

#include "engine/robot_link/messages.hpp"

using namespace pdk;
using namespace pdk::robot_link;

namespace {

Message roundTrip(const Message& m, std::uint32_t request = 7) {
  auto bytes = encode(m, request);
  EXPECT_TRUE(bytes) << bytes.error().describe();
  Framer framer;
  framer.append(*bytes);
  auto frame = framer.next();
  EXPECT_TRUE(frame && *frame);
  EXPECT_EQ((*frame)->header.request, request);
  EXPECT_EQ((*frame)->header.type, typeOf(m));
  EXPECT_EQ(framer.buffered(), 0u);
  auto decoded = decode(**frame);
  EXPECT_TRUE(decoded) << decoded.error().describe();
  return *decoded;
}

Move sampleMove(std::size_t count, std::size_t joints = 6) {
  Move m{42, 3, kLastChunk, {}};
  for (std::size_t k = 0; k < count; ++k) {
    Waypoint p{0.01 * k, {}};
    for (std::size_t j = 0; j < joints; ++j) p.positions.push_back(0.1 * j - 0.001 * k);
    m.waypoints.push_back(p);
  }
  return m;
}

std::vector<std::uint8_t> header(std::uint16_t version, std::uint16_t type, std::uint32_t length) {
  std::vector<std::uint8_t> b = {'P', 'D', 'K', 'R'};
  auto put = [&](std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  put(version, 2);
  put(type, 2);
  put(9, 4);
  put(length, 4);
  return b;
}

}  // namespace

TEST(RobotLinkProtocol, HeaderIsLittleEndianWithMagicVersionTypeRequestAndLength) {
  auto bytes = encode(SetSpeed{50}, 0x01020304);
  ASSERT_TRUE(bytes);
  ASSERT_EQ(bytes->size(), kHeaderSize + 8);
  const std::vector<std::uint8_t> head(bytes->begin(), bytes->begin() + 16);
  EXPECT_EQ(head, (std::vector<std::uint8_t>{'P', 'D', 'K', 'R', 1, 0, 13, 0, 4, 3, 2, 1, 8, 0, 0,
                                             0}));
}

TEST(RobotLinkProtocol, EveryMessageSurvivesARoundTrip) {
  auto hello = std::get<Hello>(roundTrip(Hello{"PickingDK test"}));
  EXPECT_EQ(hello.client, "PickingDK test");

  auto reply = std::get<HelloReply>(roundTrip(HelloReply{"sim", {"a", "b", "c"}, 0.004}));
  EXPECT_EQ(reply.controller, "sim");
  EXPECT_EQ(reply.jointNames, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(reply.statePeriod, 0.004);

  State s;
  s.time = 12.5;
  s.flags = kMoving | kTcpValid;
  s.motion = 9;
  s.faultCode = 0;
  s.positions = {0.1, -0.2, 0.3};
  s.velocities = {1, 2, -3};
  s.tcp = {0.5, 0.1, 0.3, 0, 0, 0.7071, 0.7071};
  auto state = std::get<State>(roundTrip(s));
  EXPECT_EQ(state.time, s.time);
  EXPECT_EQ(state.flags, s.flags);
  EXPECT_EQ(state.motion, 9u);
  EXPECT_EQ(state.positions, s.positions);
  EXPECT_EQ(state.velocities, s.velocities);
  EXPECT_EQ(state.tcp, s.tcp);

  const Move m = sampleMove(100);
  auto move = std::get<Move>(roundTrip(m));
  EXPECT_EQ(move.motion, 42u);
  EXPECT_EQ(move.chunk, 3u);
  EXPECT_EQ(move.flags, kLastChunk);
  ASSERT_EQ(move.waypoints.size(), 100u);
  EXPECT_EQ(move.waypoints[57].time, m.waypoints[57].time);
  EXPECT_EQ(move.waypoints[57].positions, m.waypoints[57].positions);

  EXPECT_TRUE(std::holds_alternative<Ack>(roundTrip(Ack{})));
  EXPECT_TRUE(std::holds_alternative<GetState>(roundTrip(GetState{})));
  EXPECT_TRUE(std::holds_alternative<Stop>(roundTrip(Stop{})));
  auto out = std::get<SetOutput>(roundTrip(SetOutput{"bin_vibrator", true}));
  EXPECT_EQ(out.name, "bin_vibrator");
  EXPECT_TRUE(out.on);
  EXPECT_EQ(std::get<ReadInput>(roundTrip(ReadInput{"door"})).name, "door");
  auto in = std::get<InputValue>(roundTrip(InputValue{"door", false}));
  EXPECT_EQ(in.name, "door");
  EXPECT_FALSE(in.on);
  auto fault = std::get<Fault>(roundTrip(Fault{kFaultController, "drive over-current"}));
  EXPECT_EQ(fault.code, kFaultController);
  EXPECT_EQ(fault.text, "drive over-current");
  auto done = std::get<MotionDone>(roundTrip(MotionDone{5, 1.25, {1, 2}}));
  EXPECT_EQ(done.motion, 5u);
  EXPECT_EQ(done.duration, 1.25);
  EXPECT_EQ(done.positions, (std::vector<double>{1, 2}));
  EXPECT_EQ(std::get<SetSpeed>(roundTrip(SetSpeed{35})).percent, 35);
}

TEST(RobotLinkProtocol, FramesArriveInPiecesAndBackToBack) {
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 3; ++i) {
    auto bytes = encode(sampleMove(10 + i), static_cast<std::uint32_t>(i));
    stream.insert(stream.end(), bytes->begin(), bytes->end());
  }
  Framer framer;
  std::vector<Frame> frames;
  for (const auto byte : stream) {
    framer.append(std::span(&byte, 1));
    auto frame = framer.next();
    ASSERT_TRUE(frame) << frame.error().describe();
    if (*frame) frames.push_back(std::move(**frame));
  }
  ASSERT_EQ(frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(frames[i].header.request, static_cast<std::uint32_t>(i));
    EXPECT_EQ(std::get<Move>(*decode(frames[i])).waypoints.size(), 10u + i);
  }
}

TEST(RobotLinkProtocol, ATruncatedPayloadNamesTheMessageAndField) {
  auto bytes = encode(MotionDone{5, 1.25, {1, 2, 3}}, 1);
  ASSERT_TRUE(bytes);
  for (std::size_t cut = 1; cut < bytes->size() - kHeaderSize; ++cut) {
    Frame frame;
    frame.header = {kProtocolVersion, MessageType::MotionDone, 1, 0};
    frame.payload.assign(bytes->begin() + kHeaderSize, bytes->end() - static_cast<long>(cut));
    auto decoded = decode(frame);
    ASSERT_FALSE(decoded) << "cut " << cut;
    EXPECT_EQ(decoded.error().code, ErrorCode::FormatError);
    EXPECT_NE(decoded.error().message.find("motion done"), std::string::npos)
        << decoded.error().message;
  }
}

TEST(RobotLinkProtocol, TrailingBytesAndInconsistentCountsAreRefused) {
  auto payload = *encodePayload(sampleMove(4));
  payload.push_back(1);
  auto decoded = decode(Frame{{kProtocolVersion, MessageType::Move, 1, 0}, payload});
  ASSERT_FALSE(decoded);
  EXPECT_EQ(decoded.error().code, ErrorCode::FormatError);
  EXPECT_NE(decoded.error().message.find("after its last field"), std::string::npos)
      << decoded.error().message;

  // A count that promises more waypoints than the message carries allocates nothing.
  auto big = *encodePayload(sampleMove(2));
  big[11] = 0xff;
  big[12] = 0xff;
  big[13] = 0xff;
  big[14] = 0x7f;
  decoded = decode(Frame{{kProtocolVersion, MessageType::Move, 1, 0}, big});
  ASSERT_FALSE(decoded);
  EXPECT_EQ(decoded.error().code, ErrorCode::FormatError);

  // More joints than the link carries.
  Writer w;
  w.f64(0);
  w.u32(0);
  w.u32(0);
  w.u32(0);
  w.u16(1000);
  decoded = decode(Frame{{kProtocolVersion, MessageType::State, 1, 0}, w.bytes()});
  ASSERT_FALSE(decoded);
  EXPECT_NE(decoded.error().message.find("joints"), std::string::npos) << decoded.error().message;
}

TEST(RobotLinkProtocol, PaddingTo16ByteRecordsIsAcceptedAndNothingElseAfterTheLastField) {
  for (const Message& m : std::vector<Message>{sampleMove(3), Hello{"abc"}, MotionDone{1, 2, {3}},
                                               Ack{}, State{}}) {
    auto padded = encode(m, 5, kProtocolVersion, 16);
    ASSERT_TRUE(padded);
    EXPECT_EQ(padded->size() % 16, 0u) << toString(typeOf(m));
    Framer framer;
    framer.append(*padded);
    auto frame = framer.next();
    ASSERT_TRUE(frame && *frame);
    auto decoded = decode(**frame);
    ASSERT_TRUE(decoded) << decoded.error().describe();
    EXPECT_EQ(typeOf(*decoded), typeOf(m));
  }
  EXPECT_EQ(std::get<Move>(*decode(Frame{{kProtocolVersion, MessageType::Move, 1, 0},
                                          [] {
                                            auto p = *encodePayload(sampleMove(3));
                                            p.resize(p.size() + kMaxPadding, 0);
                                            return p;
                                          }()}))
                .waypoints.size(),
            3u);
  // More zeros than padding can be, or a byte that is not zero, is refused.
  auto payload = *encodePayload(Hello{"abc"});
  payload.resize(payload.size() + kMaxPadding + 1, 0);
  auto decoded = decode(Frame{{kProtocolVersion, MessageType::Hello, 1, 0}, payload});
  ASSERT_FALSE(decoded);
  EXPECT_NE(decoded.error().message.find("after its last field"), std::string::npos)
      << decoded.error().message;
  payload = *encodePayload(Hello{"abc"});
  payload.insert(payload.end(), {0, 0, 7});
  EXPECT_FALSE(decode(Frame{{kProtocolVersion, MessageType::Hello, 1, 0}, payload}));
}

TEST(RobotLinkProtocol, OversizedMessagesAreRefusedOnBothSides) {
  // Encoding: a chunk beyond the limit.
  auto tooMany = encode(sampleMove(maxWaypointsPerChunk(6) + 1), 1);
  ASSERT_FALSE(tooMany);
  EXPECT_EQ(tooMany.error().code, ErrorCode::LimitExceeded);
  EXPECT_TRUE(encode(sampleMove(maxWaypointsPerChunk(6)), 1));
  // Decoding: a header announcing more than the limit fails at once, before the payload.
  Framer framer;
  framer.append(header(kProtocolVersion, 4, kMaxPayload + 1));
  auto frame = framer.next();
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::LimitExceeded);
  EXPECT_NE(frame.error().message.find("state"), std::string::npos) << frame.error().message;
  // And the framer stays failed.
  framer.append(*encode(Ack{}, 1));
  EXPECT_FALSE(framer.next());
}

TEST(RobotLinkProtocol, UnknownVersionTypeAndMagicAreRefused) {
  Framer a;
  a.append(header(2, 4, 0));
  auto frame = a.next();
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Unsupported);
  EXPECT_NE(frame.error().message.find("version 2"), std::string::npos) << frame.error().message;

  Framer b;
  b.append(header(kProtocolVersion, 99, 0));
  frame = b.next();
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::FormatError);
  EXPECT_NE(frame.error().message.find("type 99"), std::string::npos) << frame.error().message;

  Framer c;
  const std::string http = "GET / HTTP/1.1\r\n\r\n";
  c.append(std::span(reinterpret_cast<const std::uint8_t*>(http.data()), http.size()));
  frame = c.next();
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::FormatError);
  EXPECT_NE(frame.error().message.find("magic"), std::string::npos) << frame.error().message;
}

TEST(RobotLinkProtocol, AnEncoderRefusesWhatTheProtocolCannotCarry) {
  Move mixed = sampleMove(3);
  mixed.waypoints[1].positions.pop_back();
  EXPECT_EQ(encode(mixed, 1).error().code, ErrorCode::InvalidInput);
  State s;
  s.positions = {1, 2};
  s.velocities = {1};
  EXPECT_EQ(encode(s, 1).error().code, ErrorCode::InvalidInput);
  EXPECT_EQ(encode(Hello{std::string(kMaxText + 1, 'x')}, 1).error().code,
            ErrorCode::InvalidInput);
}

// Random bytes, and valid messages with random bytes flipped, never crash the decoder; whatever
// it accepts encodes again.
TEST(RobotLinkProtocol, RandomInputNeverCrashesTheDecoder) {
  std::mt19937 rng(1234);
  std::vector<std::vector<std::uint8_t>> seeds;
  for (const Message& m : std::vector<Message>{
           Hello{"x"}, HelloReply{"c", {"j1", "j2"}, 0.01}, sampleMove(5), MotionDone{1, 2, {3}},
           Fault{1, "t"}, SetOutput{"o", true}, InputValue{"i", true}})
    seeds.push_back(*encode(m, 1));
  int accepted = 0;
  for (int round = 0; round < 20000; ++round) {
    std::vector<std::uint8_t> bytes;
    if (round % 2 == 0) {
      bytes = seeds[rng() % seeds.size()];
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int f = 0; f < flips; ++f) bytes[rng() % bytes.size()] = static_cast<std::uint8_t>(rng());
      if (rng() % 4 == 0) bytes.resize(rng() % bytes.size());
    } else {
      bytes = header(kProtocolVersion, static_cast<std::uint16_t>(1 + rng() % 14), rng() % 64);
      const std::size_t n = rng() % 64;
      for (std::size_t i = 0; i < n; ++i) bytes.push_back(static_cast<std::uint8_t>(rng()));
    }
    Framer framer;
    framer.append(bytes);
    while (true) {
      auto frame = framer.next();
      if (!frame || !*frame) break;
      auto message = decode(**frame);
      if (message) {
        ++accepted;
        EXPECT_TRUE(encode(*message, 1)) << "decoded " << toString(typeOf(*message));
      } else {
        EXPECT_FALSE(message.error().message.empty());
      }
    }
  }
  EXPECT_GT(accepted, 0);  // the mutations reach the decoders, not only the header checks
}
