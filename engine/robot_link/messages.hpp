#pragma once
// The robot link's messages (protocol version 1) and their payloads; docs/devices.md has the
// table. Every field is little-endian; f64 is IEEE 754 binary64, text is a u16 length and UTF-8.
//
// A client opens with Hello; the robot answers HelloReply. GetState, Move, Stop, SetOutput,
// ReadInput and SetSpeed are answered with State, Ack, InputValue or Fault carrying the request's
// id. A trajectory goes as Move chunks of at most kMaxWaypointsPerChunk waypoints; the robot
// acknowledges each and starts the motion when the chunk flagged last arrives. While it moves it
// streams State (request id 0) every state period and ends with MotionDone or Fault (request id
// of the last chunk).

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "engine/robot_link/wire.hpp"

namespace pdk::robot_link {

struct Hello {
  std::string client;  ///< who connects ("PickingDK 0.1.0")
};

struct HelloReply {
  std::string controller;               ///< the robot program and its controller
  std::vector<std::string> jointNames;  ///< the robot's joints, in order
  double statePeriod = 0.008;           ///< seconds between streamed states during a motion
};

/// Flags of a state.
enum StateFlags : std::uint32_t {
  kMoving = 1u << 0,    ///< a motion runs
  kHalted = 1u << 1,    ///< the last motion was halted (Stop, link lost) before its end
  kFaulted = 1u << 2,   ///< the controller stands in a fault (fault code set)
  kTcpValid = 1u << 3,  ///< tcp holds the controller's TCP pose
};

struct State {
  double time = 0;            ///< controller clock, seconds
  std::uint32_t flags = 0;    ///< StateFlags
  std::uint32_t motion = 0;   ///< id of the current or last motion
  std::uint32_t faultCode = 0;
  std::vector<double> positions;   ///< rad (m for linear axes)
  std::vector<double> velocities;  ///< rad/s
  /// The TCP in the robot's base frame: x y z (m), then the rotation as qx qy qz qw.
  std::array<double, 7> tcp{0, 0, 0, 0, 0, 0, 1};
};

inline constexpr std::uint8_t kLastChunk = 1;

struct Waypoint {
  double time = 0;  ///< seconds from the motion's start
  std::vector<double> positions;
};

struct Move {
  std::uint32_t motion = 0;  ///< the motion's id, the same in all its chunks
  std::uint32_t chunk = 0;   ///< 0, 1, ... in order
  std::uint8_t flags = 0;    ///< kLastChunk on the chunk that ends the trajectory
  std::vector<Waypoint> waypoints;
};

struct Ack {};
struct GetState {};
struct Stop {};

struct SetOutput {
  std::string name;
  bool on = false;
};

struct ReadInput {
  std::string name;
};

struct InputValue {
  std::string name;
  bool on = false;
};

/// Fault codes; the text says what happened and what to do.
enum FaultCode : std::uint32_t {
  kFaultController = 1,  ///< a drive or controller fault stopped the robot
  kFaultRefused = 2,     ///< the trajectory or request was refused (limits, start, joints)
  kFaultBusy = 3,        ///< a motion runs (or another client moves the robot)
  kFaultNoSuchIo = 4,    ///< no output or input of that name
  kFaultHalted = 5,      ///< the motion was halted before its end
  kFaultProtocol = 6,    ///< the robot could not decode a message
  kFaultEstop = 7,       ///< emergency stop
};

struct Fault {
  std::uint32_t code = 0;
  std::string text;
};

struct MotionDone {
  std::uint32_t motion = 0;
  double duration = 0;  ///< seconds the motion took on the controller's clock
  std::vector<double> positions;
};

struct SetSpeed {
  double percent = 100;
};

using Message = std::variant<Hello, HelloReply, GetState, State, Move, Ack, Stop, SetOutput,
                             ReadInput, InputValue, Fault, MotionDone, SetSpeed>;

MessageType typeOf(const Message& message);

/// The payload of a message; LimitExceeded when it would be larger than kMaxPayload, InvalidInput
/// when it breaks the protocol's bounds (joints, texts, waypoints of different lengths).
Result<std::vector<std::uint8_t>> encodePayload(const Message& message);
/// Header and payload, padded to a multiple of `padTo` bytes when that is 16.
Result<std::vector<std::uint8_t>> encode(const Message& message, std::uint32_t request,
                                         std::uint16_t version = kProtocolVersion,
                                         std::size_t padTo = 1);
/// The message of a frame; FormatError naming the message and field when the payload is short,
/// long, or a count is out of bounds.
Result<Message> decode(const Frame& frame);

/// The most waypoints of `joints` joints that fit one Move chunk (with room for padding).
std::size_t maxWaypointsPerChunk(std::size_t joints);

}  // namespace pdk::robot_link
