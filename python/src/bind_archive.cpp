// Archives: open, the cell and the pipeline as dicts (checked when set), validation with dotted
// paths, atomic save (archive::writeArchive).

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "engine/archive/requirements.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/pipeline/validation.hpp"
#include "engine/version.hpp"
#include "python/src/convert.hpp"
#include "python/src/handles.hpp"

namespace pdk::python {

namespace {

std::shared_ptr<ArchiveHandle> openArchive(const std::filesystem::path& file) {
  auto handle = std::make_shared<ArchiveHandle>();
  handle->file = file;
  handle->loaded = unwrap(withoutGil([&] { return archive::openArchive(file); }));
  return handle;
}

py::list validate(const ArchiveHandle& a) {
  auto issues = pipeline::validatePipeline(a.loaded.pipeline, *registry(), a.loaded.cell);
  for (auto& issue : archive::checkRequiredPlugins(a.loaded.manifest, a.loaded.pipeline, *registry()))
    issues.push_back(std::move(issue));
  return issueList(issues);
}

/// Writes the archive's cell, pipeline and data files to `target` (atomic: a temporary file in
/// the same folder, verified, then renamed into place).
void save(ArchiveHandle& a, const std::optional<std::filesystem::path>& target) {
  const auto file = target.value_or(a.file);
  archive::ArchiveContents contents;
  contents.creator = "PickingDK " PDK_VERSION_STRING " (pickingdk)";
  contents.cell = a.loaded.cell;
  contents.pipeline = a.loaded.pipeline;
  auto required = archive::requiredPlugins(a.loaded.pipeline, registry().get());
  contents.requiredPlugins = required ? *required : a.loaded.manifest.requiredPlugins;
  if (!required) {
    // An implementation that is not loaded here: keep what the archive required.
    auto any = archive::requiredPlugins(a.loaded.pipeline, nullptr);
    if (any) contents.requiredPlugins = *any;
  }
  for (const auto& [entry, hash] : a.loaded.manifest.entries)
    if (entry != "cell.json" && entry != "pipeline.json")
      contents.files[entry] = a.loaded.dataDir / entry;
  unwrap(withoutGil([&] { return archive::writeArchive(file, contents); }));
  a.file = file;
}

}  // namespace

void bindArchive(py::module_& m) {
  py::class_<ArchiveHandle, std::shared_ptr<ArchiveHandle>>(m, "Archive",
      "A pipeline archive (.pdk), validated and unpacked. `cell` and `pipeline` are dicts in the "
      "form of cell.json and pipeline.json: read, change, assign back (checked on assignment), "
      "then save().")
      .def_property_readonly("file", [](const ArchiveHandle& a) { return a.file; })
      .def_property_readonly("data_dir", [](const ArchiveHandle& a) { return a.loaded.dataDir; })
      .def_property(
          "cell", [](const ArchiveHandle& a) { return toPython(cell::toJson(a.loaded.cell)); },
          [](ArchiveHandle& a, const py::object& value) {
            a.loaded.cell = unwrap(cell::cellFromJson(fromPython(value, "cell")));
          })
      .def_property(
          "pipeline",
          [](const ArchiveHandle& a) { return toPython(pipeline::toJson(a.loaded.pipeline)); },
          [](ArchiveHandle& a, const py::object& value) {
            a.loaded.pipeline = unwrap(pipeline::pipelineFromJson(fromPython(value, "pipeline")));
          })
      .def_property_readonly("manifest", [](const ArchiveHandle& a) {
        py::dict d;
        d["format"] = a.loaded.manifest.format;
        d["creator"] = a.loaded.manifest.creator;
        py::list plugins;
        for (const auto& p : a.loaded.manifest.requiredPlugins) {
          py::dict r;
          r["service"] = std::string(toKey(p.service));
          r["implementation"] = p.implementation;
          r["version"] = p.version;
          plugins.append(r);
        }
        d["required_plugins"] = plugins;
        d["entries"] = a.loaded.manifest.entries;
        return d;
      })
      .def("validate", &validate,
           "Every problem of the pipeline against the loaded plugins and the cell, as "
           "[(dotted path, message)]; [] when it would load.")
      .def("save", &save, py::arg("file") = py::none(),
           "Writes the archive (to `file`, else where it was opened) atomically: an existing "
           "file is replaced only by a complete, verified archive.")
      .def("__repr__", [](const ArchiveHandle& a) {
        return "<pickingdk.Archive " + a.file.string() + " cell '" + a.loaded.cell.name + "'>";
      });
  m.def("open_archive", &openArchive, py::arg("file"),
        "Opens and validates an archive (layout, checksums, cell, pipeline) and unpacks it.");
}

}  // namespace pdk::python
