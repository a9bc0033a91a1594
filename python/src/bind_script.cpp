// Pipeline scripts: run_script() runs an archive's pipeline.py, once the caller trusts that very
// script (its SHA-256), with a ScriptCell of the archive's services; Archive.script and
// script_sha256 show it; pack() makes an archive from a pipeline folder (with or without one).

#include <fstream>
#include <sstream>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "engine/archive/archive.hpp"
#include "engine/archive/script_trust.hpp"
#include "python/src/convert.hpp"
#include "python/src/handles.hpp"
#include "python/src/script_cell.hpp"

namespace pdk::python {

namespace {

std::optional<std::string> scriptText(const ArchiveHandle& a) {
  if (!archive::scriptSha256(a.loaded.manifest)) return std::nullopt;
  std::ifstream in(a.loaded.dataDir / archive::kScriptEntry, std::ios::binary);
  if (!in)
    raise({ErrorCode::NotFound, "the unpacked " + std::string(archive::kScriptEntry) + " of '" +
                                    a.file.string() + "' cannot be read"});
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

py::dict runScript(const std::filesystem::path& file, const std::optional<std::string>& trusted,
                   int cycles, std::optional<std::uint64_t> seed, const py::object& onEvent) {
  if (cycles < 0)
    raise({ErrorCode::InvalidParameter, "cycles must be 0 (until the script ends) or more"});
  auto handle = std::make_shared<ArchiveHandle>();
  handle->file = file;
  handle->loaded = unwrap(withoutGil([&] { return archive::openArchive(file); }));
  unwrap(archive::checkScriptTrusted(handle->loaded.manifest, file.string(), trusted,
                                     "pass trusted_sha256="));
  const std::string source = *scriptText(*handle);
  const std::string label = file.string() + ":" + std::string(archive::kScriptEntry);

  // Tracebacks show the script's lines although it is no file of its own.
  py::module_::import("linecache").attr("cache")[py::str(label)] = py::make_tuple(
      source.size(), py::none(), py::str(source).attr("splitlines")(true), label);
  py::dict scope;
  scope["__builtins__"] = py::module_::import("builtins");
  scope["__name__"] = "pipeline";
  scope["__file__"] = label;
  const auto builtins = py::module_::import("builtins");
  builtins.attr("exec")(builtins.attr("compile")(source, label, "exec"), scope);
  if (!scope.contains("run") || !PyCallable_Check(py::object(scope["run"]).ptr()))
    raise({ErrorCode::InvalidInput,
           label + " defines no run(cell, cycles) function: a pipeline script defines "
                   "def run(cell, cycles): ... and drives the cell's steps there"});

  auto cell = std::make_shared<ScriptCell>(handle, seed, onEvent);
  try {
    scope["run"](cell, cycles);
  } catch (py::error_already_set&) {
    // Whatever the script left moving stops; then the error goes to the caller.
    cell->halt();
    cell->close();
    throw;
  }
  cell->close();
  return cell->report();
}

}  // namespace

void bindScript(py::module_& m) {
  auto archive = py::reinterpret_borrow<py::class_<ArchiveHandle, std::shared_ptr<ArchiveHandle>>>(
      m.attr("Archive"));
  archive.def_property_readonly(
      "script_sha256",
      [](const ArchiveHandle& a) { return archive::scriptSha256(a.loaded.manifest); },
      "The SHA-256 of the archive's pipeline script (pipeline.py), or None when it holds none.");
  archive.def_property_readonly("script", &scriptText,
                                "The text of the archive's pipeline.py, or None.");
  m.def("run_script", &runScript, py::arg("archive"), py::arg("trusted_sha256"),
        py::arg("cycles") = 0, py::arg("seed") = py::none(), py::arg("on_event") = py::none(),
        "Runs the archive's pipeline.py when `trusted_sha256` is its SHA-256 (else refuses, "
        "naming the hash): calls its run(cell, cycles) with a ScriptCell of the archive's "
        "services and returns cell.report(). If the script raises, robot and tool are halted "
        "and the exception is raised.");
  m.def(
      "pack",
      [](const std::filesystem::path& folder, const std::filesystem::path& file) {
        unwrap(withoutGil([&] { return archive::packDirectory(folder, file, registry().get()); }));
      },
      py::arg("folder"), py::arg("file"),
      "Packs a pipeline folder (cell.json, pipeline.json, optional pipeline.py, models/, "
      "frames/) into an archive, as `pdk pack` does.");
}

}  // namespace pdk::python
