#include "engine/studies/evaluation_run.hpp"

#include "engine/archive/archive.hpp"
#include "engine/studies/localizer_factory.hpp"

namespace pdk::studies::evaluation {

namespace fs = std::filesystem;

cell::Cell datasetCell(const io::BopDataset& dataset) {
  cell::Cell cell;
  cell.name = dataset.dir.filename().string();
  cell.part.name = dataset.model.meshFile.stem().string();
  cell.part.mesh = fs::absolute(dataset.model.meshFile).string();
  cell.part.meshScale = 1e-3;
  if (dataset.model.continuousSymmetry)
    cell.part.symmetry.continuous = true;
  else
    cell.part.symmetry.discreteOrder = static_cast<int>(dataset.model.symmetries.size());
  cell.bin.innerSize = Eigen::Vector3d::Zero();
  return cell;
}

Result<LocalizerSetting> localizerSetting(const fs::path& archive, const io::BopDataset& dataset) {
  LocalizerSetting setting;
  if (archive.empty()) {
    setting.cell = datasetCell(dataset);
    setting.dataDir = dataset.dir;
    return setting;
  }
  auto loaded = archive::openArchive(archive);
  if (!loaded) return std::unexpected(loaded.error());
  setting.cell = loaded->cell;
  setting.dataDir = loaded->dataDir;
  setting.archiveFolder = loaded->folderOwner;
  const auto it = loaded->pipeline.services.find(ServiceType::Localization);
  if (it != loaded->pipeline.services.end()) setting.archiveLocalization = it->second;
  return setting;
}

Result<EvalReport> runEvaluation(const plugin::Registry& registry, const EvalRequest& request,
                                 std::stop_token stop,
                                 std::function<void(LogLevel, const std::string&)> log) {
  if (request.archive.empty() && request.plugin.empty())
    return fail(ErrorCode::InvalidInput,
                "give --archive (its cell and localization) or --plugin NAME");
  auto dataset = io::openBopDataset(request.dataset, request.split);
  if (!dataset) return std::unexpected(dataset.error());
  auto setting = localizerSetting(request.archive, *dataset);
  if (!setting) return std::unexpected(setting.error());

  std::string plugin = request.plugin;
  nlohmann::json params = request.params.value_or(nlohmann::json::object());
  if (plugin.empty()) {
    if (!setting->archiveLocalization)
      return fail(ErrorCode::InvalidInput,
                  "the archive's pipeline has no localization service: pass --plugin");
    plugin = setting->archiveLocalization->plugin;
    if (!request.params) params = setting->archiveLocalization->params;
  }
  ServiceContext context;
  context.cell = &setting->cell;
  context.dataDir = setting->dataDir;
  context.log = std::move(log);
  auto localizer = createLocalizer(registry, plugin, params, context);
  if (!localizer) return std::unexpected(localizer.error());
  auto report = evaluate(**localizer, *dataset, request.options, stop, plugin);
  (*localizer)->disconnect();
  return report;
}

}  // namespace pdk::studies::evaluation
