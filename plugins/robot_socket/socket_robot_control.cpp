#include "plugins/robot_socket/socket_robot_control.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/core/text.hpp"

namespace pdk::plugins {

using namespace robot_link;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

params::Schema SocketRobotControl::schema() {
  using namespace params;
  return {
      text("host")
          .withLabel("Address")
          .defaults("127.0.0.1")
          .inGroup("Link")
          .withDoc("IP address or host name of the robot controller that runs the PickingDK "
                   "robot program (or of `pdk robot-sim`)."),
      integer("port")
          .withLabel("Port")
          .range(1, 65535)
          .defaults(kDefaultPort)
          .inGroup("Link")
          .withDoc("TCP port the robot program listens on (with connection 'listen': the port "
                   "PickingDK listens on)."),
      choice("connection", {"connect", "listen"})
          .withLabel("Connection")
          .defaults("connect")
          .inGroup("Link")
          .withDoc("'connect': PickingDK connects to the robot program at host:port (KUKA "
                   "EthernetKRL, robot-sim). 'listen': PickingDK listens at host:port, loopback "
                   "by default, and the robot program connects to it (URScript, whose sockets "
                   "only connect out); give host this machine's address on the robot's network."),
      boolean("pad_to_16")
          .withLabel("Pad to 16 bytes")
          .defaults(false)
          .inGroup("Link")
          .isAdvanced()
          .withDoc("Pad every message to a multiple of 16 bytes, for robot programs whose "
                   "sockets carry fixed 16-byte records (the KUKA EthernetKRL program)."),
      real("connect_timeout")
          .withLabel("Connect time-out")
          .withUnit("ms")
          .range(10, 30000)
          .defaults(1000.0)
          .inGroup("Link")
          .isAdvanced(),
      real("response_timeout")
          .withLabel("Response time-out")
          .withUnit("ms")
          .range(10, 10000)
          .defaults(500.0)
          .inGroup("Link")
          .isAdvanced()
          .withDoc("How long one request (hello, state, a move chunk, an output) may wait for "
                   "the robot's answer."),
      real("state_timeout")
          .withLabel("State time-out")
          .withUnit("ms")
          .range(10, 10000)
          .defaults(500.0)
          .inGroup("Motion")
          .withDoc("During a motion the robot streams its state; a gap longer than this halts "
                   "the motion as a stalled link."),
      real("motion_timeout_margin")
          .withLabel("Motion time-out margin")
          .withUnit("s")
          .range(0, 600)
          .defaults(2.0)
          .inGroup("Motion")
          .withDoc("How much longer than planned (at the override) a motion may take before it "
                   "is halted as stuck."),
  };
}

Status SocketRobotControl::configure(const nlohmann::json& p, const ServiceContext& context) {
  disconnect();
  model_ = context.robot;
  log_ = context.log;
  host_ = p.at("host").get<std::string>();
  port_ = p.at("port").get<int>();
  listen_ = p.at("connection").get<std::string>() == "listen";
  padTo_ = p.at("pad_to_16").get<bool>() ? 16 : 1;
  connectTimeout_ = p.at("connect_timeout").get<double>() * 1e-3;
  responseTimeout_ = p.at("response_timeout").get<double>() * 1e-3;
  stateTimeout_ = p.at("state_timeout").get<double>() * 1e-3;
  motionMargin_ = p.at("motion_timeout_margin").get<double>();
  return {};
}

std::string SocketRobotControl::where() const {
  return "SocketRobotControl at " + host_ + ":" + std::to_string(port_);
}

Status SocketRobotControl::connect(std::stop_token stop) {
  disconnect();
  auto opened = RobotLinkClient::open({host_, port_, listen_, padTo_}, connectTimeout_,
                                      responseTimeout_, stop, where());
  if (!opened) return std::unexpected(opened.error());
  std::shared_ptr<RobotLinkClient> client = std::move(*opened);
  const auto& joints = client->hello().jointNames;
  if (model_ && joints != model_->jointNames())
    return fail(ErrorCode::InvalidParameter,
                where() + ": the robot reports the joints [" + joinNames(joints) +
                    "], the cell's robot has [" + joinNames(model_->jointNames()) +
                    "]; fit the robot program's joint list or the cell's URDF");
  auto speed = client->request(SetSpeed{override_.load()}, responseTimeout_);
  if (!speed) return std::unexpected(speed.error());
  if (const auto* fault = std::get_if<Fault>(&*speed))
    return std::unexpected(faultError(*fault, " setting the speed override"));
  halted_ = false;
  std::lock_guard lock(mutex_);
  client_ = std::move(client);
  return {};
}

void SocketRobotControl::disconnect() {
  std::shared_ptr<RobotLinkClient> client;
  {
    std::lock_guard lock(mutex_);
    client = client_;
  }
  if (!client) return;
  halt();
  std::lock_guard oneMotion(executeMutex_);
  std::lock_guard lock(mutex_);
  client_->close();
  client_.reset();
}

Result<std::shared_ptr<RobotLinkClient>> SocketRobotControl::client() const {
  std::lock_guard lock(mutex_);
  if (!client_) return fail(ErrorCode::NotConnected, where() + " is not connected");
  if (auto error = client_->linkError())
    return fail(ErrorCode::NotConnected,
                error->message + "; the link is gone, connect again");
  return client_;
}

Error SocketRobotControl::faultError(const Fault& fault, const std::string& during) const {
  ErrorCode code = ErrorCode::HardwareFault;
  std::string advice = "; the robot stands. Clear the cause on the controller, then reset";
  switch (fault.code) {
    case kFaultRefused:
      code = ErrorCode::InvalidInput;
      advice = "; nothing moved";
      break;
    case kFaultNoSuchIo:
      code = ErrorCode::InvalidInput;
      advice = "";
      break;
    case kFaultHalted:
      code = ErrorCode::Aborted;
      advice = "; the robot stands";
      break;
    case kFaultProtocol:
      code = ErrorCode::FormatError;
      advice = "; install the robot program of protocol version " +
               std::to_string(kProtocolVersion);
      break;
    case kFaultBusy: advice = "; wait for the motion to end or stop it"; break;
    default: break;
  }
  return Error{code, where() + ": robot fault " + std::to_string(fault.code) + " (" + fault.text +
                         ")" + during + advice};
}

Error SocketRobotControl::abandon(RobotLinkClient& client, const Error& cause,
                                  const std::string& during) {
  (void)client.post(Stop{}, client.nextRequest(), 0.1, false);  // best effort: the link may be gone
  client.close();
  if (log_) log_(LogLevel::Error, cause.message + during);
  return Error{cause.code,
               cause.message + during +
                   "; a stop was sent and the link closed, and the robot program halts the robot "
                   "when its link ends. Check the network and the robot program, then connect "
                   "again"};
}

Result<JointState> SocketRobotControl::jointState() {
  auto state = robotState();
  if (!state) return std::unexpected(state.error());
  return JointState{state->positions, state->velocities};
}

Result<State> SocketRobotControl::robotState() {
  auto c = client();
  if (!c) return std::unexpected(c.error());
  if (moving_) {  // the motion streams the state; asking would only add to the link's load
    auto [state, count] = (*c)->latestState();
    if (state) return *state;
  }
  auto reply = (*c)->request(GetState{}, responseTimeout_);
  if (!reply) return std::unexpected(reply.error());
  if (const auto* fault = std::get_if<Fault>(&*reply))
    return std::unexpected(faultError(*fault, " reading the state"));
  const auto* state = std::get_if<State>(&*reply);
  if (!state)
    return fail(ErrorCode::FormatError, where() + ": the robot answered a state request with a " +
                                            std::string(toString(typeOf(*reply))) + " message");
  return *state;
}

void SocketRobotControl::halt() {
  halted_ = true;
  std::shared_ptr<RobotLinkClient> c;
  {
    std::lock_guard lock(mutex_);
    c = client_;
  }
  if (c && !c->linkError()) (void)c->post(Stop{}, c->nextRequest(), responseTimeout_, false);
}

Status SocketRobotControl::setSpeedOverride(double percent) {
  if (!std::isfinite(percent) || percent < 1 || percent > 100)
    return fail(ErrorCode::InvalidInput,
                formatText("speed override %g %% is outside 1..100 %%", percent));
  override_ = percent;
  {
    std::lock_guard lock(mutex_);
    if (!client_) return {};
  }
  auto c = client();
  if (!c) return std::unexpected(c.error());
  auto reply = (*c)->request(SetSpeed{percent}, responseTimeout_);
  if (!reply) return std::unexpected(reply.error());
  if (const auto* fault = std::get_if<Fault>(&*reply))
    return std::unexpected(faultError(*fault, " setting the speed override"));
  return {};
}

Status SocketRobotControl::setOutput(const std::string& name, bool on) {
  auto c = client();
  if (!c) return std::unexpected(c.error());
  auto reply = (*c)->request(SetOutput{name, on}, responseTimeout_);
  if (!reply) return std::unexpected(reply.error());
  if (const auto* fault = std::get_if<Fault>(&*reply))
    return std::unexpected(faultError(*fault, " switching output '" + name + "'"));
  return {};
}

Result<bool> SocketRobotControl::readInput(const std::string& name) {
  auto c = client();
  if (!c) return std::unexpected(c.error());
  auto reply = (*c)->request(ReadInput{name}, responseTimeout_);
  if (!reply) return std::unexpected(reply.error());
  if (const auto* fault = std::get_if<Fault>(&*reply))
    return std::unexpected(faultError(*fault, " reading input '" + name + "'"));
  const auto* value = std::get_if<InputValue>(&*reply);
  if (!value || value->name != name)
    return fail(ErrorCode::FormatError,
                where() + ": the robot did not answer the read of input '" + name + "'");
  return value->on;
}

Result<ExecutionResult> SocketRobotControl::execute(const JointTrajectory& trajectory,
                                                    std::stop_token stop) {
  std::lock_guard oneMotion(executeMutex_);
  auto c = client();
  if (!c) return std::unexpected(c.error());
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "motion cancelled before it began");
  if (trajectory.points.empty())
    return fail(ErrorCode::InvalidInput, "the trajectory has no points");
  const auto& joints = (*c)->hello().jointNames;
  if (trajectory.jointNames != joints)
    return fail(ErrorCode::InvalidInput, "the trajectory's joints [" +
                                             joinNames(trajectory.jointNames) +
                                             "] are not the robot's [" + joinNames(joints) + "]");
  for (const auto& p : trajectory.points)
    if (p.positions.size() != joints.size() ||
        !std::all_of(p.positions.begin(), p.positions.end(),
                     [](double v) { return std::isfinite(v); }) ||
        !std::isfinite(p.timeFromStart))
      return fail(ErrorCode::InvalidInput,
                  "a trajectory point has the wrong number of joints or a value that is not "
                  "finite");
  halted_ = false;
  moving_ = true;
  auto result = stream(**c, trajectory, stop);
  moving_ = false;
  return result;
}

Result<ExecutionResult> SocketRobotControl::stream(RobotLinkClient& client,
                                                   const JointTrajectory& trajectory,
                                                   const std::stop_token& stop) {
  const std::uint32_t motion = ++motion_;
  const std::string during = formatText(" during motion %u", motion);
  const std::size_t joints = trajectory.jointNames.size();
  const std::size_t perChunk = maxWaypointsPerChunk(joints);
  const std::size_t chunks = (trajectory.points.size() + perChunk - 1) / perChunk;
  std::uint32_t last = 0;
  for (std::size_t k = 0; k < chunks; ++k) {
    Move move{motion, static_cast<std::uint32_t>(k),
              static_cast<std::uint8_t>(k + 1 == chunks ? kLastChunk : 0),
              {}};
    const std::size_t end = std::min(trajectory.points.size(), (k + 1) * perChunk);
    for (std::size_t i = k * perChunk; i < end; ++i)
      move.waypoints.push_back({trajectory.points[i].timeFromStart, trajectory.points[i].positions});
    const auto id = client.nextRequest();
    if (auto sent = client.post(move, id, responseTimeout_); !sent) {
      client.forget(id);
      return std::unexpected(abandon(client, sent.error(), during));
    }
    auto reply = client.await(id, responseTimeout_);
    if (!reply) {
      client.forget(id);
      return std::unexpected(abandon(client, reply.error(), during));
    }
    if (const auto* fault = std::get_if<Fault>(&*reply)) {
      client.forget(id);
      return std::unexpected(faultError(*fault, during));
    }
    if (!std::holds_alternative<Ack>(*reply)) {
      client.forget(id);
      return std::unexpected(abandon(
          client,
          Error{ErrorCode::FormatError, where() + ": the robot answered a move chunk with a " +
                                            std::string(toString(typeOf(*reply))) + " message"},
          during));
    }
    if (k + 1 < chunks) client.forget(id);
    last = id;
  }

  // The robot moves: its states stream in; the motion ends with motion done or a fault.
  const auto start = Clock::now();
  const double budget = trajectory.duration() * 100.0 / override_.load() + motionMargin_;
  auto [state, seen] = client.latestState();
  auto lastState = Clock::now();
  while (true) {
    auto reply = client.await(last, 0.02, [&] { return halted_.load() || stop.stop_requested(); });
    if (reply) {
      client.forget(last);
      if (const auto* fault = std::get_if<Fault>(&*reply))
        return std::unexpected(faultError(*fault, during));
      if (const auto* done = std::get_if<MotionDone>(&*reply))
        return ExecutionResult{done->duration,
                               JointState{done->positions,
                                          std::vector<double>(done->positions.size(), 0.0)}};
      return std::unexpected(abandon(
          client,
          Error{ErrorCode::FormatError, where() + ": the robot ended a motion with a " +
                                            std::string(toString(typeOf(*reply))) + " message"},
          during));
    }
    if (reply.error().code == ErrorCode::Aborted) {
      (void)client.post(Stop{}, client.nextRequest(), responseTimeout_, false);
      // The robot answers the motion with a halted fault; wait for it briefly so the link stays
      // in step for the next motion.
      auto ended = client.await(last, responseTimeout_);
      client.forget(last);
      if (!ended && ended.error().code != ErrorCode::Timeout)
        return std::unexpected(abandon(client, ended.error(), during));
      return fail(ErrorCode::Aborted, std::string("motion ") +
                                          (halted_.load() ? "halted" : "stopped on request") +
                                          during + "; the robot stands");
    }
    if (reply.error().code != ErrorCode::Timeout) {
      client.forget(last);
      return std::unexpected(abandon(client, reply.error(), during));
    }
    const auto [now, count] = client.latestState();
    if (count != seen) {
      seen = count;
      lastState = Clock::now();
    } else if (since(lastState) > stateTimeout_) {
      client.forget(last);
      return std::unexpected(abandon(
          client,
          Error{ErrorCode::Timeout,
                formatText("%s: the robot sent no state for %.0f ms (state_timeout)",
                           where().c_str(), stateTimeout_ * 1e3)},
          during));
    }
    if (since(start) > budget) {
      client.forget(last);
      return std::unexpected(abandon(
          client,
          Error{ErrorCode::Timeout,
                formatText("%s: the motion did not end within %.1f s", where().c_str(), budget)},
          during));
    }
  }
}

}  // namespace pdk::plugins
