// The robot link against `pdk robot-sim` (bench/README.md): the state round trip (GetState to
// State, idle robot), the streaming rate of a trajectory upload (Move chunks, each acknowledged)
// and the state stream during the motion that follows.
//
//   build/bin/pdk robot-sim --cell resources/cells/demo --port 30010 &
//   build/bin/robot_link_bench --port 30010 [--host 127.0.0.1] [--states 2000] [--waypoints 50000]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "plugins/robot_socket/link_client.hpp"

using namespace pdk;
using namespace pdk::robot_link;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::string host = "127.0.0.1";
  int port = kDefaultPort;
  int states = 2000;
  int waypoints = 50000;
};

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr,
               "%s\nusage: robot_link_bench [--host 127.0.0.1] [--port 30010] [--states 2000] "
               "[--waypoints 50000]\n",
               problem.c_str());
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) usage("missing value after " + flag);
    const std::string value = argv[++i];
    if (flag == "--host") o.host = value;
    else if (flag == "--port") o.port = std::atoi(value.c_str());
    else if (flag == "--states") o.states = std::atoi(value.c_str());
    else if (flag == "--waypoints") o.waypoints = std::atoi(value.c_str());
    else usage("unknown option " + flag);
  }
  if (o.states < 1 || o.waypoints < 2) usage("--states and --waypoints must be positive");
  return o;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, p * v.size()))];
}

[[noreturn]] void die(const Error& e) {
  std::fprintf(stderr, "robot_link_bench: %s\n", e.describe().c_str());
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  const auto o = parse(argc, argv);
  auto opened = plugins::RobotLinkClient::open({o.host, o.port}, 2.0, 1.0, {}, "robot link bench");
  if (!opened) die(opened.error());
  auto& client = **opened;
  std::printf("connected to %s (%zu joints, state period %.1f ms)\n",
              client.hello().controller.c_str(), client.hello().jointNames.size(),
              client.hello().statePeriod * 1e3);

  // 1. State round trip on an idle robot.
  std::vector<double> rtt;
  State start;
  for (int i = 0; i < o.states; ++i) {
    const auto t0 = Clock::now();
    auto reply = client.request(GetState{}, 1.0);
    if (!reply) die(reply.error());
    rtt.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    start = std::get<State>(*reply);
  }
  double sum = 0;
  for (const double v : rtt) sum += v;
  std::printf("state round trip: %d requests, mean %.0f us, median %.0f us, p99 %.0f us, max %.0f "
              "us\n",
              o.states, sum / rtt.size(), percentile(rtt, 0.5), percentile(rtt, 0.99),
              percentile(rtt, 1.0));

  // 2. Streaming: a slow, small motion from where the robot stands, one waypoint per ms.
  const std::size_t joints = start.positions.size();
  const std::size_t perChunk = maxWaypointsPerChunk(joints);
  const std::size_t count = static_cast<std::size_t>(o.waypoints);
  const double duration = 1e-3 * (count - 1);
  std::vector<Waypoint> all;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = 1e-3 * k;
    Waypoint w{t, start.positions};
    w.positions[0] += 0.01 * 0.5 * (1 - std::cos(2 * M_PI * t / duration));
    all.push_back(std::move(w));
  }
  const std::uint32_t motion = 1000;
  std::size_t bytes = 0;
  const auto upload = Clock::now();
  std::uint32_t last = 0;
  for (std::size_t first = 0, chunk = 0; first < count; first += perChunk, ++chunk) {
    Move move{motion, static_cast<std::uint32_t>(chunk),
              static_cast<std::uint8_t>(first + perChunk >= count ? kLastChunk : 0),
              {all.begin() + static_cast<long>(first),
               all.begin() + static_cast<long>(std::min(count, first + perChunk))}};
    bytes += kHeaderSize + encodePayload(move)->size();
    last = client.nextRequest();
    if (auto sent = client.post(move, last, 2.0); !sent) die(sent.error());
    auto ack = client.await(last, 2.0);
    if (!ack) die(ack.error());
    if (const auto* fault = std::get_if<Fault>(&*ack))
      die({ErrorCode::HardwareFault, "the robot refused the motion: " + fault->text});
    if (move.flags != kLastChunk) client.forget(last);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - upload).count();
  std::printf("streaming: %zu waypoints of %zu joints in %zu chunks (%.2f MB) in %.3f s: %.0f "
              "waypoints/s, %.1f MB/s\n",
              count, joints, (count + perChunk - 1) / perChunk, bytes / 1e6, seconds,
              count / seconds, bytes / 1e6 / seconds);

  // 3. The state stream while the robot moves, for 2 s, then stop.
  auto [state, seen] = client.latestState();
  const auto watch = Clock::now();
  std::vector<double> gaps;
  auto previous = Clock::now();
  while (Clock::now() - watch < std::chrono::seconds(2)) {
    if (!client.awaitState(seen, 1.0)) die({ErrorCode::Timeout, "the state stream stalled"});
    seen = client.latestState().second;
    const auto now = Clock::now();
    gaps.push_back(std::chrono::duration<double, std::milli>(now - previous).count());
    previous = now;
  }
  gaps.erase(gaps.begin());
  std::printf("state stream during the motion: %zu states in 2 s (%.0f Hz), gap median %.1f ms, "
              "p99 %.1f ms, max %.1f ms\n",
              gaps.size(), gaps.size() / 2.0, percentile(gaps, 0.5), percentile(gaps, 0.99),
              percentile(gaps, 1.0));
  (void)client.post(Stop{}, client.nextRequest(), 1.0, false);
  auto ended = client.await(last, 2.0);
  if (ended && std::holds_alternative<Fault>(*ended))
    std::printf("stopped: %s\n", std::get<Fault>(*ended).text.c_str());
  return 0;
}
