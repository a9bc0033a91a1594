// The pickingdk Python module: the engine's registry, services, frames, archives, runner and
// studies in the Python process (docs/architecture.md, "Python module").

#include "engine/core/heap.hpp"
#include "engine/version.hpp"
#include "python/src/convert.hpp"
#include "python/src/handles.hpp"
#include "python/src/script_cell.hpp"

PYBIND11_MODULE(pickingdk, m) {
  m.doc() = "PickingDK from Python: plugins, services, frames as numpy arrays, archives, the "
            "pipeline runner and the studies, in one process with the C++ engine.";
  m.attr("__version__") = PDK_VERSION_STRING;
  // The module hosts the engine as pdk does: frames of tens of MB (and their copies for Python
  // services) reuse heap memory instead of being page-faulted in anew every cycle.
  pdk::keepLargeAllocationsInHeap();
  pdk::python::bindErrors(m);
  pdk::python::bindRegistry(m);
  pdk::python::bindFrames(m);
  pdk::python::bindArchive(m);
  pdk::python::bindServices(m);
  pdk::python::bindMotionServices(m);
  pdk::python::bindRunner(m);
  pdk::python::bindStudies(m);
  pdk::python::bindPythonServices(m);
  pdk::python::bindScriptCell(m);
  pdk::python::bindScript(m);
}
