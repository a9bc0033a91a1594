#include "app/cli/script_run.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/cli/cli_common.hpp"

// Where the pickingdk module and its interpreter are (python/CMakeLists.txt writes this header
// when it builds the module).
#if __has_include("python/pickingdk_location.hpp")
#include "python/pickingdk_location.hpp"
#define PDK_HAVE_PYTHON_MODULE 1
#else
#define PDK_HAVE_PYTHON_MODULE 0
#endif

extern char** environ;

namespace pdk::cli {

namespace {

// The script's process: imports pickingdk, runs the script through pickingdk.run_script (which
// checks the trust again, on its own reading of the archive) and prints as `pdk run` does.
constexpr const char* kDriver = R"py(
import sys
try:
    import pickingdk
except ImportError as error:
    sys.exit(f"pdk: cannot import the pickingdk Python module ({error}): build the pickingdk "
             "target, or put the folder that holds it on PYTHONPATH")
archive, sha, cycles, seed, verbose = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5] == "1"

def on_event(event):
    kind = event["type"]
    if kind == "cycle_finished":
        print(f"cycle {event['cycle']}: {event['message']}", flush=True)
    elif kind == "log" and (verbose or event.get("level", "info") in ("warning", "error")
                            or "level" not in event):
        print("  " + event["message"], flush=True)

def from_script(error):
    if isinstance(error, SyntaxError) and str(error.filename).endswith(":pipeline.py"):
        return True
    tb = error.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename.endswith(":pipeline.py"):
            return True
        tb = tb.tb_next
    return False

try:
    report = pickingdk.run_script(archive, sha, cycles=cycles, seed=int(seed) if seed else None,
                                  on_event=on_event)
except KeyboardInterrupt:
    sys.exit("pdk: interrupted: the robot and the tool were halted")
except Exception as error:
    if from_script(error):
        import traceback
        traceback.print_exc()
        sys.exit(f"pdk: the pipeline script stopped on {type(error).__name__}: {error}; robot "
                 "and tool were halted. Fix pipeline.py and pack the archive again")
    sys.exit(f"pdk: {getattr(error, 'message', error)}")
print(f"summary: {report['picks']} picked, {report['cycles']} cycles (pipeline script)\n"
      f"         cell time {report['cell_seconds']:.2f} s, compute {report['compute_seconds']:.2f} s")
)py";

/// The folder of this executable.
std::filesystem::path executableDir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self.parent_path();
}

}  // namespace

int runPipelineScript(const ScriptRun& run) {
#if !PDK_HAVE_PYTHON_MODULE
  (void)run;
  throw CommandError{{ErrorCode::Unsupported,
                      "this pdk was built without the pickingdk Python module (pybind11-dev, "
                      "python3-dev, python3-numpy), so it cannot run a pipeline script"}};
#else
  std::string python = PDK_PYTHON_EXECUTABLE;
  if (const char* chosen = std::getenv("PDK_PYTHON"); chosen && *chosen) python = chosen;
  // The module beside this pdk: the build tree's, or the installed one.
  const auto binDir = executableDir();
  const std::filesystem::path moduleDir =
      binDir == std::filesystem::path(PDK_BUILD_BIN_DIR)
          ? std::filesystem::path(PDK_BUILD_PYTHON_DIR)
          : binDir.parent_path() / PDK_INSTALL_PYTHON_DIR;

  std::string pythonPath = moduleDir.string();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) pythonPath += std::string(":") + old;
  ::setenv("PYTHONPATH", pythonPath.c_str(), 1);
  if (!run.pluginDirs.empty()) {
    std::string dirs;
    for (const auto& dir : run.pluginDirs)
      dirs += (dirs.empty() ? "" : ":") + std::filesystem::absolute(dir).string();
    ::setenv("PDK_PLUGIN_PATH", dirs.c_str(), 1);
  }

  const std::string archive = std::filesystem::absolute(run.archive).string();
  const std::string cycles = std::to_string(run.cycles);
  const std::string seed = run.seed ? std::to_string(*run.seed) : std::string();
  std::vector<std::string> args = {python, "-c", kDriver, archive, run.trustedSha256, cycles,
                                   seed, run.verbose ? "1" : "0"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::cout.flush();
  // Ctrl-C goes to the script (same process group), which halts the cell and ends; pdk waits.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGINT, &ignore, &previous);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  posix_spawnattr_setsigdefault(&attributes, &defaults);  // the child handles Ctrl-C itself
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, python.c_str(), nullptr, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    ::sigaction(SIGINT, &previous, nullptr);
    throw CommandError{{ErrorCode::NotFound,
                        "cannot start the Python interpreter '" + python +
                            "' for the pipeline script: " + std::strerror(spawned) +
                            "; install python3 or name another one in $PDK_PYTHON"}};
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::sigaction(SIGINT, &previous, nullptr);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
#endif
}

}  // namespace pdk::cli
