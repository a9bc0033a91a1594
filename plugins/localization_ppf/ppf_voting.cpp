#include "plugins/localization_ppf/ppf_voting.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "plugins/localization_common/point_grid.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pdk::plugins::localization_ppf {

namespace lc = localization_common;

namespace {

/// One accumulator peak turned into a pose.
struct Candidate {
  Pose pose;
  Eigen::Vector3d centre;  // model centroid in the camera frame
  int votes;
  std::uint64_t order;     // reference index and peak rank: ties sort the same in every run
};

Pose poseOf(const PairFrame& scene, const PairFrame& model, float alpha) {
  // camera_from_model = Ts^-1 * Rx(alpha) * Tm
  Pose tm = Pose::Identity();
  tm.linear() = model.rotation.cast<double>();
  tm.translation() = model.translation.cast<double>();
  Pose ts = Pose::Identity();
  ts.linear() = scene.rotation.cast<double>();
  ts.translation() = scene.translation.cast<double>();
  Pose rx = Pose::Identity();
  rx.linear() = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return ts.inverse() * rx * tm;
}

}  // namespace

Result<std::vector<Hypothesis>> voteAndCluster(const PpfModel& ppf, const lc::ModelCloud& model,
                                               const lc::OrientedPoints& scene,
                                               const VotingOptions& o, std::stop_token stop) {
  const auto& q = ppf.quantisation();
  const int nAlpha = q.alphaBins;
  const std::size_t nModel = ppf.pointCount();
  const float radius = q.maxDistance;
  const lc::PointGrid grid(scene.points, radius * 0.5f);
  const std::size_t stride =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(1.0 / o.referenceFraction)));
  std::vector<std::size_t> refs;
  for (std::size_t i = 0; i < scene.size(); i += stride) refs.push_back(i);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const auto& p : model.points) centroid += p;
  centroid /= static_cast<float>(std::max<std::size_t>(1, model.points.size()));

  const float alphaScale = static_cast<float>(nAlpha) / (2 * std::numbers::pi_v<float>);
  std::vector<std::vector<Candidate>> perThread(static_cast<std::size_t>(std::max(1, o.threads)));
  std::atomic<bool> aborted{false};
#pragma omp parallel num_threads(std::max(1, o.threads))
  {
#ifdef _OPENMP
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    auto& mine = perThread[static_cast<std::size_t>(tid)];
    std::vector<std::uint16_t> acc(nModel * static_cast<std::size_t>(nAlpha));
    std::vector<std::uint32_t> near;
#pragma omp for schedule(dynamic, 8)
    for (std::size_t ri = 0; ri < refs.size(); ++ri) {
      if (aborted.load(std::memory_order_relaxed)) continue;
      if (stop.stop_requested()) {
        aborted = true;
        continue;
      }
      const std::size_t r = refs[ri];
      const Eigen::Vector3f& pr = scene.points[r];
      const Eigen::Vector3f& nr = scene.normals[r];
      const PairFrame frame = PairFrame::of(pr, nr);
      grid.radius(pr, radius, near);
      std::fill(acc.begin(), acc.end(), 0);
      for (const auto i : near) {
        if (i == r) continue;
        const auto key = ppf.key(pr, nr, scene.points[i], scene.normals[i]);
        if (key < 0) continue;
        const auto [begin, end] = ppf.entries(key);
        if (begin == end) continue;
        const float alphaS = frame.alpha(scene.points[i]);
        for (const PpfEntry* e = begin; e != end; ++e) {
          float a = e->alpha - alphaS;
          if (a < -std::numbers::pi_v<float>) a += 2 * std::numbers::pi_v<float>;
          if (a >= std::numbers::pi_v<float>) a -= 2 * std::numbers::pi_v<float>;
          int bin = static_cast<int>((a + std::numbers::pi_v<float>) * alphaScale);
          bin = std::clamp(bin, 0, nAlpha - 1);
          auto& cell = acc[e->reference * static_cast<std::size_t>(nAlpha) +
                           static_cast<std::size_t>(bin)];
          if (cell < 65535) ++cell;
        }
      }
      // The best cells of this reference.
      // Blocks whose maximum cannot enter the list are skipped whole (the maximum vectorises).
      std::vector<std::pair<int, std::size_t>> best;  // (votes, cell)
      constexpr std::size_t kBlock = 64;
      for (std::size_t b0 = 0; b0 < acc.size(); b0 += kBlock) {
        const std::size_t b1 = std::min(acc.size(), b0 + kBlock);
        std::uint16_t blockMax = 0;
        for (std::size_t c = b0; c < b1; ++c) blockMax = std::max(blockMax, acc[c]);
        const int bar =
            static_cast<int>(best.size()) < o.peaksPerReference ? 0 : best.back().first;
        if (blockMax <= bar) continue;
        for (std::size_t c = b0; c < b1; ++c) {
          const int v = acc[c];
          if (v == 0) continue;
          if (static_cast<int>(best.size()) < o.peaksPerReference) {
            best.emplace_back(v, c);
            std::sort(best.begin(), best.end(), std::greater<>());
          } else if (v > best.back().first) {
            best.back() = {v, c};
            std::sort(best.begin(), best.end(), std::greater<>());
          }
        }
      }
      for (std::size_t k = 0; k < best.size(); ++k) {
        const auto [votes, c] = best[k];
        const std::size_t m = c / static_cast<std::size_t>(nAlpha);
        const int bin = static_cast<int>(c % static_cast<std::size_t>(nAlpha));
        const float alpha = -std::numbers::pi_v<float> + (bin + 0.5f) / alphaScale;
        Candidate cand;
        cand.pose = poseOf(frame, ppf.frames()[m], alpha);
        cand.centre = cand.pose * centroid.cast<double>();
        cand.votes = votes;
        cand.order = ri * static_cast<std::size_t>(o.peaksPerReference) + k;
        mine.push_back(cand);
      }
    }
  }
  if (aborted || stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");

  std::vector<Candidate> all;
  for (auto& v : perThread) all.insert(all.end(), v.begin(), v.end());
  // Whatever thread found a candidate, the clusters come out the same.
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
    return a.votes != b.votes ? a.votes > b.votes : a.order < b.order;
  });

  // Greedy clustering: each candidate joins the first cluster whose representative is close.
  struct Cluster {
    Candidate rep;
    int votes;
  };
  std::vector<Cluster> clusters;
  const double d2 = o.clusterDistance * o.clusterDistance;
  for (const auto& c : all) {
    bool joined = false;
    for (auto& cl : clusters) {
      if ((cl.rep.centre - c.centre).squaredNorm() > d2) continue;
      const auto [angle, dist] = lc::symmetricPoseDistance(cl.rep.pose, c.pose, model.symmetries);
      (void)dist;
      if (angle > o.clusterAngle) continue;
      cl.votes += c.votes;
      joined = true;
      break;
    }
    if (!joined) clusters.push_back({c, c.votes});
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.votes > b.votes; });
  std::vector<Hypothesis> out;
  for (const auto& cl : clusters) {
    if (static_cast<int>(out.size()) >= o.maxClusters) break;
    out.push_back({cl.rep.pose, cl.votes});
  }
  return out;
}

}  // namespace pdk::plugins::localization_ppf
