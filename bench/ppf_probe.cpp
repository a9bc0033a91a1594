// Diagnostics of PPFLocalization on one image of a BOP dataset: what each stage kept, how long
// it took, and how far every refined hypothesis is from the nearest ground-truth part. For
// tuning; not a pass/fail test.
//
//   build/bin/bench_ppf_probe DATASET IMAGE [PARAMS_JSON]
//
// The cell is the demo cell (its bin is the ROI), the part the dataset's model.

#include <cstdio>
#include <fstream>
#include <iostream>

#include "engine/io/bop_reader.hpp"
#include "engine/studies/evaluation.hpp"
#include "bench/demo_cell.hpp"
#include "engine/core/heap.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_ppf/ppf_localization.hpp"

using namespace pdk;

int main(int argc, char** argv) {
  keepLargeAllocationsInHeap();  // as the pdk tool does
  if (argc < 3) {
    std::cerr << "usage: bench_ppf_probe DATASET IMAGE [PARAMS_JSON]\n";
    return 2;
  }
  auto dataset = io::openBopDataset(argv[1]);
  if (!dataset) {
    std::cerr << dataset.error().describe() << "\n";
    return 1;
  }
  auto frame = io::loadBopFrame(*dataset, std::stoul(argv[2]));
  if (!frame) {
    std::cerr << frame.error().describe() << "\n";
    return 1;
  }
  cell::Cell cell = bench::demoCellWithPartOf(*dataset);
  ServiceContext context;
  context.cell = &cell;
  context.log = [](LogLevel, const std::string& line) { std::cerr << line << "\n"; };
  plugins::localization_ppf::PpfLocalization ppf;
  const nlohmann::json params = argc > 3 ? nlohmann::json::parse(argv[3]) : nlohmann::json::object();
  if (auto s = ppf.configure(params::withDefaults(ppf.schema(), params), context); !s) {
    std::cerr << s.error().describe() << "\n";
    return 1;
  }
  plugins::localization_ppf::PpfLocalization::Stats st;
  auto detections = ppf.detect(*frame, {}, &st);
  if (!detections) {
    std::cerr << detections.error().describe() << "\n";
    return 1;
  }
  std::printf("points: roi %zu fine %zu coarse %zu | hypotheses %zu screened %zu distinct %zu "
              "(skipped %zu) full %zu (twins tried %zu) accepted %zu\n",
              st.roiPoints, st.finePoints, st.coarsePoints, st.hypotheses, st.passedQuick,
              st.passedDistinct, st.skipped, st.passedFull, st.twinsTried, st.accepted);
  std::printf("floor: %s offset %.2f mm sigma %.2f mm -> cut %.2f mm above the nominal floor\n",
              st.floorMeasured ? "measured" : "not measured", st.floorOffset * 1000,
              st.floorSigma * 1000, st.floorCut * 1000);
  std::printf("seconds: prepare %.3f voting %.3f screen %.3f refine %.3f polish %.3f accept %.3f\n",
              st.prepareSeconds, st.votingSeconds, st.screenSeconds, st.refineSeconds,
              st.polishSeconds, st.acceptSeconds);
  const auto& truth = frame->groundTruth->objects;
  int detectable = 0;
  for (const auto& t : truth) detectable += t.visibleFraction >= 0.5;
  std::printf("ground truth: %zu parts, %d at least 50%% visible\n", truth.size(), detectable);
  const Pose cameraFromWorld = frame->worldFromCamera.inverse();
  // MSSD of a camera-frame pose to ground-truth part g.
  auto errorTo = [&](const Pose& cameraFromModel, std::size_t g) {
    return studies::evaluation::mssd(frame->worldFromCamera * cameraFromModel, truth[g].pose,
                                 dataset->model);
  };
  auto nearest = [&](const Pose& cameraFromModel, double& mssd, double& visible) {
    mssd = 1e9;
    int best = -1;
    for (std::size_t g = 0; g < truth.size(); ++g) {
      const double e = errorTo(cameraFromModel, g);
      if (e < mssd) mssd = e, best = static_cast<int>(g), visible = truth[g].visibleFraction;
    }
    return best;
  };
  std::printf("hypothesis  votes stage screened support violation | nearest gt  mssd mm  visible\n");
  for (std::size_t i = 0; i < st.traces.size(); ++i) {
    const auto& t = st.traces[i];
    double mssd = 0, visible = 0;
    const int g = nearest(t.cameraFromModel, mssd, visible);
    std::printf("%10zu %6d %5d %8.3f %7.3f %9.3f | %10d %8.1f %8.2f\n", i, t.votes, t.stage,
                t.screenSupport, t.support, t.violation, g, mssd * 1000, visible);
  }
  const double threshold = 0.2 * ppf.model().diameter;
  std::printf("accepted:\n");
  for (const auto& d : *detections) {
    double mssd = 0, visible = 0;
    const int g = nearest(d.cameraFromModel, mssd, visible);
    const auto [angle, offset] = plugins::localization_common::symmetricPoseDistance(
        d.cameraFromModel, cameraFromWorld * truth[static_cast<std::size_t>(g)].pose,
        ppf.model().symmetries);
    std::printf("  score %.3f violation %.3f occluded %.3f unknown %.3f votes %d -> gt %d "
                "mssd %.1f mm (%.1f deg, %.1f mm) visible %.2f",
                d.score, d.violation, d.occluded, d.unknown, d.votes, g, mssd * 1000, angle * 180 / 3.14159265,
                offset * 1000, visible);
    if (mssd >= threshold) {
      const Eigen::Vector3d inModel =
          ((cameraFromWorld * truth[static_cast<std::size_t>(g)].pose).inverse() *
           d.cameraFromModel).translation() * 1000;
      std::printf(" FALSE, offset in the part's frame (%.1f, %.1f, %.1f) mm", inModel.x(),
                  inModel.y(), inModel.z());
    }
    std::printf("\n");
  }
  // Per detectable part: found or not, and how close voting and refinement came to it.
  std::printf("detectable parts (threshold %.1f mm): gt visible found | best voted mm (within) | "
              "best refined mm stage support\n", threshold * 1000);
  for (std::size_t g = 0; g < truth.size(); ++g) {
    if (truth[g].visibleFraction < 0.5) continue;
    auto error = [&](const Pose& cameraFromModel) { return errorTo(cameraFromModel, g); };
    bool found = false;
    for (const auto& d : *detections) found = found || error(d.cameraFromModel) < threshold;
    double bestVoted = 1e9, bestRefined = 1e9;
    int within = 0;
    const plugins::localization_ppf::PpfLocalization::Stats::Trace* best = nullptr;
    const plugins::localization_ppf::PpfLocalization::Stats::Trace* closest = nullptr;
    for (const auto& t : st.traces) {
      const double v = error(t.voted), r = error(t.cameraFromModel);
      within += v < threshold;
      if (v < bestVoted) bestVoted = v, closest = &t;
      if (r < bestRefined) bestRefined = r, best = &t;
    }
    std::printf("  %3zu %5.2f %5s | %7.1f (%2d) | %7.1f %d %.3f", g, truth[g].visibleFraction,
                found ? "yes" : "NO", bestVoted * 1000, within, bestRefined * 1000,
                best ? best->stage : -1, best ? best->support : 0.0);
    // The closest voted hypothesis through the stages: coarse ICP, fine ICP, final.
    if (!found && closest)
      std::printf(" | closest vote -> %.1f -> %.1f -> %.1f mm, stage %d support %.3f",
                  error(closest->coarseFit) * 1000, error(closest->fineFit) * 1000,
                  error(closest->cameraFromModel) * 1000, closest->stage, closest->support);
    std::printf("\n");
  }
  return 0;
}
