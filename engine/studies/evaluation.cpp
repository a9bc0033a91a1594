#include "engine/studies/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "engine/geometry/pose_error.hpp"

namespace pdk::studies::evaluation {

double mssd(const Pose& estimate, const Pose& truth, const BopModel& model) {
  return geometry::mssd(estimate, truth, model.vertices, model.symmetries);
}

FrameResult scoreFrame(const std::vector<ObjectPose>& detections,
                       const std::vector<ObjectPose>& groundTruth, const BopModel& model,
                       const EvalOptions& options) {
  FrameResult r;
  r.parts = static_cast<int>(groundTruth.size());
  std::vector<char> detectable(groundTruth.size(), 0);
  for (std::size_t g = 0; g < groundTruth.size(); ++g) {
    // Unknown visibility (-1) counts as fully visible.
    const double v = groundTruth[g].visibleFraction;
    detectable[g] = (v < 0 || v >= options.minVisibleFraction) ? 1 : 0;
    r.detectable += detectable[g];
  }
  std::vector<std::size_t> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return detections[a].score > detections[b].score;
  });
  const double threshold = options.mssdFactor * model.diameter;
  std::vector<char> matched(groundTruth.size(), 0);
  for (std::size_t k : order) {
    DetectionResult d;
    d.pose = detections[k];
    double bestError = std::numeric_limits<double>::infinity();
    int best = -1;
    for (std::size_t g = 0; g < groundTruth.size(); ++g) {
      if (matched[g]) continue;
      const double e = mssd(detections[k].pose, groundTruth[g].pose, model);
      if (e < bestError) {
        bestError = e;
        best = static_cast<int>(g);
      }
    }
    if (best >= 0) d.mssd = bestError;
    if (best >= 0 && bestError < threshold) {
      matched[static_cast<std::size_t>(best)] = 1;
      d.groundTruth = best;
      if (detectable[static_cast<std::size_t>(best)]) {
        d.kind = DetectionResult::Kind::TruePositive;
        ++r.tp;
      } else {
        d.kind = DetectionResult::Kind::Ignored;
        ++r.ignored;
      }
    } else {
      d.kind = DetectionResult::Kind::FalsePositive;
      ++r.fp;
    }
    r.detections.push_back(d);
  }
  r.fn = r.detectable - r.tp;
  return r;
}

Result<EvalReport> evaluate(Localization& localizer, const BopDataset& dataset,
                            const EvalOptions& options, std::stop_token stop,
                            const std::string& localizerName) {
  EvalReport report;
  report.localizer = localizerName;
  report.options = options;
  report.diameter = dataset.model.diameter;
  const std::size_t symmetries = dataset.model.symmetries.size();
  report.symmetry = dataset.model.continuousSymmetry ? "continuous"
                    : symmetries > 1 ? "discrete (" + std::to_string(symmetries) + ")"
                                     : "none";
  std::size_t n = dataset.images.size();
  if (options.maxFrames > 0) n = std::min(n, options.maxFrames);
  for (std::size_t i = 0; i < n; ++i) {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "evaluation stopped");
    auto frame = loadBopFrame(dataset, i);
    if (!frame) return std::unexpected(frame.error());
    const auto start = std::chrono::steady_clock::now();
    auto poses = localizer.localize(*frame, stop);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!poses)
      return fail(poses.error().code, "image " + frame->source + ": " + poses.error().message);
    FrameResult r = scoreFrame(*poses, frame->groundTruth->objects, dataset.model, options);
    r.scene = dataset.images[i].sceneDir.filename().string();
    r.imageId = dataset.images[i].imageId;
    r.seconds = seconds;
    report.frames.push_back(std::move(r));
    if (options.progress) options.progress(i + 1, n);
  }
  return report;
}

namespace {
template <class F>
int sum(const EvalReport& r, F f) {
  int s = 0;
  for (const auto& x : r.frames) s += f(x);
  return s;
}
std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}
}  // namespace

int EvalReport::detectable() const { return sum(*this, [](auto& f) { return f.detectable; }); }
int EvalReport::tp() const { return sum(*this, [](auto& f) { return f.tp; }); }
int EvalReport::fp() const { return sum(*this, [](auto& f) { return f.fp; }); }
int EvalReport::fn() const { return sum(*this, [](auto& f) { return f.fn; }); }
int EvalReport::ignored() const { return sum(*this, [](auto& f) { return f.ignored; }); }
double EvalReport::precision() const { return tp() + fp() > 0 ? double(tp()) / (tp() + fp()) : 1.0; }
double EvalReport::recall() const { return detectable() > 0 ? double(tp()) / detectable() : 1.0; }
double EvalReport::medianSeconds() const {
  if (frames.empty()) return 0;
  std::vector<double> t;
  for (const auto& f : frames) t.push_back(f.seconds);
  std::sort(t.begin(), t.end());
  const std::size_t n = t.size();
  return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}
double EvalReport::meanSeconds() const {
  if (frames.empty()) return 0;
  double s = 0;
  for (const auto& f : frames) s += f.seconds;
  return s / frames.size();
}

std::string reportTable(const EvalReport& r) {
  std::ostringstream out;
  out << "localizer " << (r.localizer.empty() ? "?" : r.localizer) << "; correct: MSSD < "
      << fixed(r.options.mssdFactor, 2) << " x diameter (" << fixed(r.diameter * 1000, 1)
      << " mm), symmetry-aware (" << r.symmetry << "); detectable: visible fraction >= "
      << fixed(r.options.minVisibleFraction, 2) << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-8s %6s %6s %10s %5s %5s %5s %8s %9s %5s %8s\n", "scene",
                "image", "parts", "detectable", "TP", "FP", "FN", "prec.%", "recall%", "ign.",
                "time s");
  out << line;
  for (const auto& f : r.frames) {
    std::snprintf(line, sizeof line, "%-8s %6d %6d %10d %5d %5d %5d %8.1f %9.1f %5d %8.3f\n",
                  f.scene.c_str(), f.imageId, f.parts, f.detectable, f.tp, f.fp, f.fn,
                  100 * f.precision(), 100 * f.recall(), f.ignored, f.seconds);
    out << line;
  }
  int parts = sum(r, [](auto& f) { return f.parts; });
  std::snprintf(line, sizeof line, "%-8s %6zu %6d %10d %5d %5d %5d %8.1f %9.1f %5d %8.3f\n",
                "total", r.frames.size(), parts, r.detectable(), r.tp(), r.fp(), r.fn(),
                100 * r.precision(), 100 * r.recall(), r.ignored(), r.meanSeconds());
  out << line;
  out << "median time per frame " << fixed(r.medianSeconds(), 3) << " s, mean "
      << fixed(r.meanSeconds(), 3) << " s; ign. = correct poses of parts below the visibility "
      << "threshold (neither TP nor FP)\n";
  return out.str();
}

std::string reportCsv(const EvalReport& r) {
  std::ostringstream out;
  out << "scene,image,parts,detectable,tp,fp,fn,ignored,precision,recall,seconds\n";
  for (const auto& f : r.frames)
    out << f.scene << "," << f.imageId << "," << f.parts << "," << f.detectable << "," << f.tp
        << "," << f.fp << "," << f.fn << "," << f.ignored << "," << fixed(f.precision(), 4) << ","
        << fixed(f.recall(), 4) << "," << fixed(f.seconds, 4) << "\n";
  out << "total," << r.frames.size() << "," << sum(r, [](auto& f) { return f.parts; }) << ","
      << r.detectable() << "," << r.tp() << "," << r.fp() << "," << r.fn() << "," << r.ignored()
      << "," << fixed(r.precision(), 4) << "," << fixed(r.recall(), 4) << ","
      << fixed(r.medianSeconds(), 4) << "\n";
  return out.str();
}

nlohmann::ordered_json reportJson(const EvalReport& r) {
  using OJson = nlohmann::ordered_json;
  OJson frames = OJson::array();
  for (const auto& f : r.frames) {
    OJson dets = OJson::array();
    for (const auto& d : f.detections)
      dets.push_back({{"score", d.pose.score},
                      {"ground_truth", d.groundTruth},
                      {"mssd_mm", d.mssd >= 0 ? d.mssd * 1000 : -1.0},
                      {"result", d.kind == DetectionResult::Kind::TruePositive   ? "tp"
                                 : d.kind == DetectionResult::Kind::FalsePositive ? "fp"
                                                                                  : "ignored"}});
    frames.push_back({{"scene", f.scene},
                      {"image", f.imageId},
                      {"parts", f.parts},
                      {"detectable", f.detectable},
                      {"tp", f.tp},
                      {"fp", f.fp},
                      {"fn", f.fn},
                      {"ignored", f.ignored},
                      {"precision", f.precision()},
                      {"recall", f.recall()},
                      {"seconds", f.seconds},
                      {"detections", dets}});
  }
  return OJson{
      {"localizer", r.localizer},
      {"criterion",
       {{"error", "MSSD (BOP 2019), symmetry-aware"},
        {"symmetry", r.symmetry},
        {"threshold_factor", r.options.mssdFactor},
        {"diameter_mm", r.diameter * 1000},
        {"threshold_mm", r.options.mssdFactor * r.diameter * 1000},
        {"min_visible_fraction", r.options.minVisibleFraction}}},
      {"frames", frames},
      {"totals",
       {{"frames", r.frames.size()},
        {"detectable", r.detectable()},
        {"tp", r.tp()},
        {"fp", r.fp()},
        {"fn", r.fn()},
        {"ignored", r.ignored()},
        {"precision", r.precision()},
        {"recall", r.recall()},
        {"median_seconds", r.medianSeconds()},
        {"mean_seconds", r.meanSeconds()}}}};
}

}  // namespace pdk::studies::evaluation
