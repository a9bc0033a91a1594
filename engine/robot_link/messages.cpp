#include "engine/robot_link/messages.hpp"

#include <cmath>

#include "engine/core/text.hpp"

namespace pdk::robot_link {

namespace {

template <class... F>
struct Overload : F... {
  using F::operator()...;
};

constexpr std::size_t kMoveHead = 4 + 4 + 1 + 2 + 4;

Status checkJoints(std::size_t n, const char* what) {
  if (n > kMaxJoints)
    return fail(ErrorCode::InvalidInput,
                formatText("%s has %zu joints; the robot link carries at most %zu", what, n,
                           kMaxJoints));
  return {};
}

Status checkText(const std::string& s, const char* what) {
  if (s.size() > kMaxText)
    return fail(ErrorCode::InvalidInput,
                formatText("%s is %zu bytes long; the robot link carries at most %zu", what,
                           s.size(), kMaxText));
  return {};
}

void putJoints(Writer& w, const std::vector<double>& q) {
  for (const double v : q) w.f64(v);
}

std::size_t readCount(Reader& r, const char* field, std::size_t limit) {
  const std::size_t n = r.u16(field);
  if (n > limit) r.refuse(formatText("'%s' is %zu, the limit is %zu", field, n, limit));
  return r.ok() ? n : 0;
}

std::vector<double> readJoints(Reader& r, std::size_t n, const char* field) {
  std::vector<double> q;
  if (!r.ok()) return q;
  if (r.remaining() < 8 * n) {
    r.refuse(formatText("it ends inside its field '%s' (%zu of %zu bytes there)", field,
                        r.remaining(), 8 * n));
    return q;
  }
  q.reserve(n);
  for (std::size_t i = 0; i < n; ++i) q.push_back(r.f64(field));
  return q;
}

}  // namespace

MessageType typeOf(const Message& m) {
  return std::visit(
      Overload{[](const Hello&) { return MessageType::Hello; },
               [](const HelloReply&) { return MessageType::HelloReply; },
               [](const GetState&) { return MessageType::GetState; },
               [](const State&) { return MessageType::State; },
               [](const Move&) { return MessageType::Move; },
               [](const Ack&) { return MessageType::Ack; },
               [](const Stop&) { return MessageType::Stop; },
               [](const SetOutput&) { return MessageType::SetOutput; },
               [](const ReadInput&) { return MessageType::ReadInput; },
               [](const InputValue&) { return MessageType::InputValue; },
               [](const Fault&) { return MessageType::Fault; },
               [](const MotionDone&) { return MessageType::MotionDone; },
               [](const SetSpeed&) { return MessageType::SetSpeed; }},
      m);
}

std::size_t maxWaypointsPerChunk(std::size_t joints) {
  return (kMaxPayload - kMoveHead - kMaxPadding) / (8 * (joints + 1));
}

Result<std::vector<std::uint8_t>> encodePayload(const Message& message) {
  Writer w;
  Status ok = std::visit(
      Overload{
          [&](const Hello& m) -> Status {
            if (auto s = checkText(m.client, "the client name"); !s) return s;
            w.text(m.client);
            return {};
          },
          [&](const HelloReply& m) -> Status {
            if (auto s = checkText(m.controller, "the controller name"); !s) return s;
            if (auto s = checkJoints(m.jointNames.size(), "the robot"); !s) return s;
            w.text(m.controller);
            w.f64(m.statePeriod);
            w.u16(static_cast<std::uint16_t>(m.jointNames.size()));
            for (const auto& n : m.jointNames) {
              if (auto s = checkText(n, "a joint name"); !s) return s;
              w.text(n);
            }
            return {};
          },
          [&](const State& m) -> Status {
            if (auto s = checkJoints(m.positions.size(), "a state"); !s) return s;
            if (m.velocities.size() != m.positions.size())
              return fail(ErrorCode::InvalidInput, "a state has velocities for " +
                                                       std::to_string(m.velocities.size()) +
                                                       " joints and positions for " +
                                                       std::to_string(m.positions.size()));
            w.f64(m.time);
            w.u32(m.flags);
            w.u32(m.motion);
            w.u32(m.faultCode);
            w.u16(static_cast<std::uint16_t>(m.positions.size()));
            putJoints(w, m.positions);
            putJoints(w, m.velocities);
            for (const double v : m.tcp) w.f64(v);
            return {};
          },
          [&](const Move& m) -> Status {
            const std::size_t joints = m.waypoints.empty() ? 0 : m.waypoints[0].positions.size();
            if (auto s = checkJoints(joints, "a waypoint"); !s) return s;
            for (const auto& p : m.waypoints)
              if (p.positions.size() != joints)
                return fail(ErrorCode::InvalidInput,
                            "the waypoints of a move chunk have different numbers of joints");
            if (m.waypoints.size() > maxWaypointsPerChunk(joints))
              return fail(ErrorCode::LimitExceeded,
                          formatText("a move chunk of %zu waypoints is larger than the robot "
                                     "link's limit of %zu for %zu joints",
                                     m.waypoints.size(), maxWaypointsPerChunk(joints), joints));
            w.u32(m.motion);
            w.u32(m.chunk);
            w.u8(m.flags);
            w.u16(static_cast<std::uint16_t>(joints));
            w.u32(static_cast<std::uint32_t>(m.waypoints.size()));
            for (const auto& p : m.waypoints) {
              w.f64(p.time);
              putJoints(w, p.positions);
            }
            return {};
          },
          [&](const Ack&) -> Status { return {}; },
          [&](const GetState&) -> Status { return {}; },
          [&](const Stop&) -> Status { return {}; },
          [&](const SetOutput& m) -> Status {
            if (auto s = checkText(m.name, "an output name"); !s) return s;
            w.text(m.name);
            w.u8(m.on ? 1 : 0);
            return {};
          },
          [&](const ReadInput& m) -> Status {
            if (auto s = checkText(m.name, "an input name"); !s) return s;
            w.text(m.name);
            return {};
          },
          [&](const InputValue& m) -> Status {
            if (auto s = checkText(m.name, "an input name"); !s) return s;
            w.text(m.name);
            w.u8(m.on ? 1 : 0);
            return {};
          },
          [&](const Fault& m) -> Status {
            w.u32(m.code);
            w.text(m.text);  // a longer text is cut, not refused: the fault must get through
            return {};
          },
          [&](const MotionDone& m) -> Status {
            if (auto s = checkJoints(m.positions.size(), "a motion's end"); !s) return s;
            w.u32(m.motion);
            w.f64(m.duration);
            w.u16(static_cast<std::uint16_t>(m.positions.size()));
            putJoints(w, m.positions);
            return {};
          },
          [&](const SetSpeed& m) -> Status {
            w.f64(m.percent);
            return {};
          }},
      message);
  if (!ok) return std::unexpected(ok.error());
  if (w.bytes().size() > kMaxPayload)
    return fail(ErrorCode::LimitExceeded,
                formatText("a %s message of %zu bytes is larger than the robot link's limit of %u",
                           std::string(toString(typeOf(message))).c_str(), w.bytes().size(),
                           kMaxPayload));
  return std::move(w.bytes());
}

Result<std::vector<std::uint8_t>> encode(const Message& message, std::uint32_t request,
                                         std::uint16_t version, std::size_t padTo) {
  auto payload = encodePayload(message);
  if (!payload) return std::unexpected(payload.error());
  return encodeFrame(typeOf(message), request, *payload, version, padTo);
}

Result<Message> decode(const Frame& frame) {
  Reader r(frame.payload, toString(frame.header.type));
  Message out;
  switch (frame.header.type) {
    case MessageType::Hello: out = Hello{r.text("client")}; break;
    case MessageType::HelloReply: {
      HelloReply m;
      m.controller = r.text("controller");
      m.statePeriod = r.f64("state period");
      const std::size_t n = readCount(r, "joints", kMaxJoints);
      for (std::size_t i = 0; i < n && r.ok(); ++i) m.jointNames.push_back(r.text("joint name"));
      if (r.ok() && !(m.statePeriod > 0 && m.statePeriod < 10))
        r.refuse(formatText("state period %g s is outside (0, 10) s", m.statePeriod));
      out = std::move(m);
      break;
    }
    case MessageType::GetState: out = GetState{}; break;
    case MessageType::State: {
      State m;
      m.time = r.f64("time");
      m.flags = r.u32("flags");
      m.motion = r.u32("motion");
      m.faultCode = r.u32("fault code");
      const std::size_t n = readCount(r, "joints", kMaxJoints);
      m.positions = readJoints(r, n, "positions");
      m.velocities = readJoints(r, n, "velocities");
      for (auto& v : m.tcp) v = r.f64("tcp");
      out = std::move(m);
      break;
    }
    case MessageType::Move: {
      Move m;
      m.motion = r.u32("motion");
      m.chunk = r.u32("chunk");
      m.flags = r.u8("flags");
      const std::size_t joints = readCount(r, "joints", kMaxJoints);
      const std::size_t count = r.u32("waypoint count");
      // The count must match the bytes that follow before anything is allocated for it.
      if (r.ok() && (count * 8 * (joints + 1) > r.remaining() ||
                     r.remaining() - count * 8 * (joints + 1) > kMaxPadding))
        r.refuse(formatText("%zu waypoints of %zu joints need %zu bytes, the message has %zu",
                            count, joints, count * 8 * (joints + 1), r.remaining()));
      if (r.ok()) m.waypoints.reserve(count);
      for (std::size_t k = 0; k < count && r.ok(); ++k) {
        Waypoint p;
        p.time = r.f64("waypoint time");
        p.positions = readJoints(r, joints, "waypoint positions");
        m.waypoints.push_back(std::move(p));
      }
      out = std::move(m);
      break;
    }
    case MessageType::Ack: out = Ack{}; break;
    case MessageType::Stop: out = Stop{}; break;
    case MessageType::SetOutput: {
      SetOutput m;
      m.name = r.text("name");
      m.on = r.u8("value") != 0;
      out = std::move(m);
      break;
    }
    case MessageType::ReadInput: out = ReadInput{r.text("name")}; break;
    case MessageType::InputValue: {
      InputValue m;
      m.name = r.text("name");
      m.on = r.u8("value") != 0;
      out = std::move(m);
      break;
    }
    case MessageType::Fault: {
      Fault m;
      m.code = r.u32("code");
      m.text = r.text("text");
      out = std::move(m);
      break;
    }
    case MessageType::MotionDone: {
      MotionDone m;
      m.motion = r.u32("motion");
      m.duration = r.f64("duration");
      const std::size_t n = readCount(r, "joints", kMaxJoints);
      m.positions = readJoints(r, n, "positions");
      out = std::move(m);
      break;
    }
    case MessageType::SetSpeed: out = SetSpeed{r.f64("percent")}; break;
  }
  if (auto finished = r.finish(); !finished) return std::unexpected(finished.error());
  return out;
}

}  // namespace pdk::robot_link
