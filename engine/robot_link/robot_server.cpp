#include "engine/robot_link/robot_server.hpp"

#include <chrono>
#include <cmath>
#include <future>
#include <iostream>

#include "engine/core/text.hpp"

namespace pdk::robot_link {

namespace {

using Clock = std::chrono::steady_clock;

std::uint32_t faultCodeOf(ErrorCode code) {
  switch (code) {
    case ErrorCode::Aborted: return kFaultHalted;
    case ErrorCode::HardwareFault: return kFaultController;
    case ErrorCode::InvalidInput:
    case ErrorCode::InvalidParameter: return kFaultRefused;
    default: return kFaultController;
  }
}

}  // namespace

struct RobotServer::Session {
  std::unique_ptr<TcpLink> link;
  std::atomic<Clock::rep> muteUntil{0};  ///< stall hook: nothing is sent before this time
  std::atomic<bool> ended{false};
  // The motion being collected from Move chunks.
  std::uint32_t collecting = 0;
  std::uint32_t nextChunk = 0;
  JointTrajectory pending;
  std::jthread thread;
};

RobotServer::RobotServer(std::shared_ptr<RobotControl> robot,
                         std::shared_ptr<const robot::RobotModel> model,
                         std::vector<std::string> jointNames, ServerOptions options)
    : robot_(std::move(robot)),
      model_(std::move(model)),
      jointNames_(std::move(jointNames)),
      options_(std::move(options)) {}

RobotServer::~RobotServer() {
  robot_->halt();
  std::vector<std::shared_ptr<Session>> sessions;
  {
    std::lock_guard lock(mutex_);
    sessions = sessions_;
  }
  for (auto& s : sessions) {
    s->thread.request_stop();
    s->link->shutdown();
    if (s->thread.joinable()) s->thread.join();
  }
  if (motionThread_.joinable()) motionThread_.join();
}

Status RobotServer::listen(const std::string& host, int port) {
  auto listener = TcpListener::listen(host, port);
  if (!listener) return std::unexpected(listener.error());
  listener_ = std::move(*listener);
  return {};
}

int RobotServer::port() const { return listener_ ? listener_->port() : 0; }

void RobotServer::log(const std::string& line) const {
  std::cerr << options_.controller << ": " << line << std::endl;
}

void RobotServer::serve(std::stop_token stop) {
  while (!stop.stop_requested()) {
    auto link = listener_->accept(0.1);
    {
      // Sessions that ended are joined and dropped.
      std::lock_guard lock(mutex_);
      std::erase_if(sessions_, [](const std::shared_ptr<Session>& s) {
        if (!s->ended) return false;
        if (s->thread.joinable()) s->thread.join();
        return true;
      });
    }
    if (!link) continue;
    auto session = std::make_shared<Session>();
    session->link = std::move(*link);
    log(session->link->device() + " connected");
    std::lock_guard lock(mutex_);
    sessions_.push_back(session);
    session->thread =
        std::jthread([this, session](std::stop_token s) { runSession(session, s); });
  }
  robot_->halt();
}

void RobotServer::serveOutgoing(const std::string& host, int port, std::stop_token stop) {
  while (!stop.stop_requested()) {
    auto link = TcpLink::connect(host, port, 1.0, stop, "PickingDK at " + host + ":" +
                                                            std::to_string(port));
    if (!link) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    auto session = std::make_shared<Session>();
    session->link = std::move(*link);
    log("connected to " + session->link->device());
    {
      std::lock_guard lock(mutex_);
      sessions_.push_back(session);
    }
    runSession(session, stop);
    std::lock_guard lock(mutex_);
    std::erase(sessions_, session);
  }
  robot_->halt();
}

Status RobotServer::send(Session& session, const Message& message, std::uint32_t request) {
  if (Clock::now().time_since_epoch().count() < session.muteUntil.load()) return {};
  auto bytes = encode(message, request, options_.version, options_.padTo);
  if (!bytes) return std::unexpected(bytes.error());
  return session.link->sendRaw(*bytes, options_.sendTimeout);
}

State RobotServer::state() const {
  State s;
  s.time = std::chrono::duration<double>(Clock::now() - started_).count();
  if (auto joints = robot_->jointState()) {
    s.positions = joints->positions;
    s.velocities = joints->velocities;
  }
  s.velocities.resize(s.positions.size(), 0.0);
  if (model_ && s.positions.size() == model_->dof())
    if (auto world = model_->tcpPose(s.positions)) {
      const Pose tcp = model_->worldFromBase().inverse() * *world;  // a controller's base frame
      const Eigen::Quaterniond q(tcp.rotation());
      s.tcp = {tcp.translation().x(), tcp.translation().y(), tcp.translation().z(),
               q.x(), q.y(), q.z(), q.w()};
      s.flags |= kTcpValid;
    }
  std::lock_guard lock(mutex_);
  if (moving_) s.flags |= kMoving;
  if (halted_) s.flags |= kHalted;
  if (faultCode_ != 0) s.flags |= kFaulted;
  s.motion = motion_;
  s.faultCode = faultCode_;
  return s;
}

void RobotServer::runSession(std::shared_ptr<Session> session, std::stop_token stop) {
  auto& link = *session->link;
  while (!stop.stop_requested()) {
    auto received = link.receiveMessage(0.2, [&] { return stop.stop_requested(); });
    if (!received) {
      const auto code = received.error().code;
      if (code == ErrorCode::Timeout) continue;
      if (code == ErrorCode::Aborted) break;
      if (code != ErrorCode::NotConnected) {
        // The client sent what is no message of this version: say so, then end the link.
        (void)send(*session, Fault{kFaultProtocol, received.error().message}, 0);
        log(received.error().message);
      }
      break;
    }
    if (auto handled = handle(*session, received->first, received->second); !handled) {
      log(handled.error().message);
      break;
    }
  }
  link.shutdown();
  bool owned = false;
  {
    std::lock_guard lock(mutex_);
    owned = moving_ && owner_.lock() == session;
  }
  if (owned) {
    robot_->halt();
    log(link.device() + ": the link ended during a motion; the robot was halted");
  } else {
    log(link.device() + " disconnected");
  }
  session->ended = true;
}

Status RobotServer::handle(Session& session, const Header& header, const Message& message) {
  const auto request = header.request;
  auto refuse = [&](std::uint32_t code, const std::string& text) {
    return send(session, Fault{code, text}, request);
  };
  if (const auto* move = std::get_if<Move>(&message)) return collect(session, request, *move);
  if (std::holds_alternative<Hello>(message))
    return send(session, HelloReply{options_.controller, jointNames_, options_.statePeriod},
                request);
  if (std::holds_alternative<GetState>(message)) return send(session, state(), request);
  if (std::holds_alternative<Stop>(message)) {
    robot_->halt();
    return send(session, Ack{}, request);
  }
  if (const auto* out = std::get_if<SetOutput>(&message)) {
    auto set = robot_->setOutput(out->name, out->on);
    if (!set)
      return refuse(set.error().code == ErrorCode::InvalidInput ||
                            set.error().code == ErrorCode::Unsupported
                        ? kFaultNoSuchIo
                        : kFaultController,
                    set.error().message);
    return send(session, Ack{}, request);
  }
  if (const auto* in = std::get_if<ReadInput>(&message)) {
    const auto it = options_.inputs.find(in->name);
    if (it == options_.inputs.end()) {
      std::string names;
      for (const auto& [n, v] : options_.inputs) names += (names.empty() ? "" : ", ") + n;
      return refuse(kFaultNoSuchIo, "the robot has no input '" + in->name + "'; its inputs: " +
                                        (names.empty() ? "none" : names));
    }
    return send(session, InputValue{it->first, it->second}, request);
  }
  if (const auto* speed = std::get_if<SetSpeed>(&message)) {
    if (auto set = robot_->setSpeedOverride(speed->percent); !set)
      return refuse(kFaultRefused, set.error().message);
    return send(session, Ack{}, request);
  }
  return refuse(kFaultProtocol, "a client does not send " +
                                    std::string(toString(header.type)) + " messages");
}

Status RobotServer::collect(Session& session, std::uint32_t request, const Move& move) {
  auto refuse = [&](const std::string& text) {
    session.pending = {};
    session.nextChunk = 0;
    return send(session, Fault{kFaultRefused, text}, request);
  };
  if (move.chunk == 0) {
    session.collecting = move.motion;
    session.nextChunk = 0;
    session.pending = JointTrajectory{jointNames_, {}};
  }
  if (move.motion != session.collecting || move.chunk != session.nextChunk)
    return refuse(formatText("move chunk %u of motion %u came out of order (expected chunk %u "
                             "of motion %u)",
                             move.chunk, move.motion, session.nextChunk, session.collecting));
  if (session.pending.points.size() + move.waypoints.size() > options_.maxWaypoints)
    return refuse(formatText("the trajectory has more than %zu waypoints",
                             options_.maxWaypoints));
  for (const auto& w : move.waypoints)
    session.pending.points.push_back(TrajectoryPoint{w.positions, {}, w.time});
  ++session.nextChunk;
  if (!(move.flags & kLastChunk)) return send(session, Ack{}, request);
  JointTrajectory trajectory = std::move(session.pending);
  session.pending = {};
  std::shared_ptr<Session> self;
  int ordinal = 0;
  {
    // The motion is claimed before the ack goes out, so no other client's can start meanwhile.
    std::lock_guard lock(mutex_);
    if (!moving_)
      for (auto& s : sessions_)
        if (s.get() == &session) self = s;
    if (self) {
      if (motionThread_.joinable()) motionThread_.join();  // it has ended: moving_ is false
      moving_ = true;
      halted_ = false;
      faultCode_ = 0;
      motion_ = session.collecting;
      owner_ = self;
      ordinal = ++motions_;
    }
  }
  if (!self) {
    std::uint32_t running = 0;
    {
      std::lock_guard lock(mutex_);
      running = motion_;
    }
    return send(session,
                Fault{kFaultBusy,
                      formatText("motion %u still runs; stop it or wait for its end", running)},
                request);
  }
  auto acked = send(session, Ack{}, request);
  std::lock_guard lock(mutex_);
  if (!acked) {
    moving_ = false;
    return acked;
  }
  motionThread_ = std::thread([this, self, request, id = motion_, ordinal,
                               t = std::move(trajectory)]() mutable {
    runMotion(self, request, id, ordinal, std::move(t));
  });
  return {};
}

void RobotServer::runMotion(std::shared_ptr<Session> session, std::uint32_t request,
                            std::uint32_t id, int ordinal, JointTrajectory trajectory) {
  const double planned = trajectory.duration();
  auto running = std::async(std::launch::async,
                            [this, t = std::move(trajectory)] { return robot_->execute(t, {}); });
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(options_.statePeriod);
  bool injected = false;
  auto next = start;
  while (running.wait_until(next) != std::future_status::ready) {
    next += std::chrono::duration_cast<Clock::duration>(period);
    if (!session->ended) (void)send(*session, state(), 0);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (injected || elapsed < 0.3 * planned) continue;
    // The test hooks act once, a third into the motion.
    injected = true;
    if (options_.dropLinkAtMotion == ordinal) {
      log("test hook: dropping the link during motion " + std::to_string(ordinal));
      robot_->halt();
      session->link->shutdown();
    } else if (options_.garbageAtMotion == ordinal) {
      log("test hook: sending garbage during motion " + std::to_string(ordinal));
      const std::string junk = "this is no robot link message\r\n";
      (void)session->link->sendRaw(
          std::span(reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size()), 1.0);
    } else if (options_.oversizedAtMotion == ordinal) {
      log("test hook: announcing an oversized message during motion " + std::to_string(ordinal));
      std::vector<std::uint8_t> header = {'P', 'D', 'K', 'R'};
      for (const std::uint32_t v :
           {std::uint32_t(options_.version) | std::uint32_t(MessageType::State) << 16,
            std::uint32_t{0}, kMaxPayload * 16})
        for (int i = 0; i < 4; ++i) header.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
      (void)session->link->sendRaw(header, 1.0);
    } else if (options_.stallAtMotion == ordinal) {
      log("test hook: silent for " + formatText("%.1f", options_.stallSeconds) +
          " s during motion " + std::to_string(ordinal));
      session->muteUntil = (Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(
                                                   options_.stallSeconds)))
                               .time_since_epoch()
                               .count();
    }
  }
  auto result = running.get();
  {
    std::lock_guard lock(mutex_);
    moving_ = false;
    halted_ = !result && result.error().code == ErrorCode::Aborted;
    faultCode_ = !result && result.error().code == ErrorCode::HardwareFault
                     ? static_cast<std::uint32_t>(kFaultController)
                     : 0u;
  }
  if (session->ended) return;
  if (result) {
    (void)send(*session, MotionDone{id, result->durationSeconds, result->finalState.positions},
               request);
  } else {
    (void)send(*session, Fault{faultCodeOf(result.error().code), result.error().message},
               request);
  }
}

}  // namespace pdk::robot_link
