#pragma once
// Serves a RobotControl over the robot link (messages.hpp) on TCP: the robot side of
// SocketRobotControl. `pdk robot-sim` puts VirtualRobotControl behind it, so a test or a monitor
// talks to the virtual robot exactly as to a robot program on a real controller.
//
// Several clients may connect; each may read the state, one motion runs at a time. A motion's
// Move chunks are collected and executed when the last one arrives, while the server streams the
// state every state period; it ends with MotionDone or Fault. A client whose link closes or
// breaks during its motion halts the robot, as the robot programs do. Test hooks inject what a
// real link does wrong (ServerOptions).

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

#include "engine/robot/robot_model.hpp"
#include "engine/robot_link/tcp_link.hpp"
#include "engine/services/robot_control.hpp"

namespace pdk::robot_link {

struct ServerOptions {
  std::string controller = "pdk robot-sim";
  double statePeriod = 0.008;         ///< seconds between streamed states during a motion
  double sendTimeout = 1.0;           ///< a client that takes no data this long is dropped
  std::size_t maxWaypoints = 200000;  ///< the longest trajectory accepted
  std::map<std::string, bool> inputs; ///< digital inputs ReadInput answers

  // Test hooks: each acts once, half-way through the n-th motion (1 = the first), 0 = never.
  int dropLinkAtMotion = 0;   ///< closes the client's link (and halts, as on any link loss)
  int garbageAtMotion = 0;    ///< sends bytes that are no robot link message
  int oversizedAtMotion = 0;  ///< sends a header announcing more than kMaxPayload bytes
  int stallAtMotion = 0;      ///< sends nothing for stallSeconds (still reads and obeys Stop)
  double stallSeconds = 3.0;
  std::uint16_t version = kProtocolVersion;  ///< the version written in every header sent
  std::size_t padTo = 1;  ///< 16: pad every message sent to a multiple of 16 bytes
};

class RobotServer {
 public:
  /// `robot` connected; `model` gives the TCP (may be null: no TCP in the state).
  RobotServer(std::shared_ptr<RobotControl> robot, std::shared_ptr<const robot::RobotModel> model,
              std::vector<std::string> jointNames, ServerOptions options);
  ~RobotServer();

  Status listen(const std::string& host, int port);
  int port() const;
  /// Accepts and serves clients until `stop`; then halts the robot and ends every session.
  void serve(std::stop_token stop);
  /// The robot program's side of a reverse connection (a URScript program, whose sockets only
  /// connect out): connects to PickingDK at host:port, serves that one client, and connects
  /// again whenever the link ends (every 200 ms while nothing listens), until `stop`.
  void serveOutgoing(const std::string& host, int port, std::stop_token stop);

 private:
  struct Session;
  struct Motion;
  void runSession(std::shared_ptr<Session> session, std::stop_token stop);
  Status handle(Session& session, const Header& header, const Message& message);
  Status collect(Session& session, std::uint32_t request, const Move& move);
  void runMotion(std::shared_ptr<Session> session, std::uint32_t request, std::uint32_t id,
                 int ordinal, JointTrajectory trajectory);
  State state() const;
  Status send(Session& session, const Message& message, std::uint32_t request);
  void log(const std::string& line) const;

  std::shared_ptr<RobotControl> robot_;
  std::shared_ptr<const robot::RobotModel> model_;
  std::vector<std::string> jointNames_;
  ServerOptions options_;
  std::unique_ptr<TcpListener> listener_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();

  mutable std::mutex mutex_;  // guards what follows
  bool moving_ = false;
  bool halted_ = false;
  std::uint32_t motion_ = 0;
  std::uint32_t faultCode_ = 0;
  int motions_ = 0;
  std::weak_ptr<Session> owner_;
  std::thread motionThread_;
  std::vector<std::shared_ptr<Session>> sessions_;
};

}  // namespace pdk::robot_link
