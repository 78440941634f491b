#include "scene_memory.h"

#include <sys/resource.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "config_reader.h"
#include "dem_fem/scene/memory_estimate.h"

namespace voidspan::cli {

double available_memory_bytes() {
  double avail = std::numeric_limits<double>::infinity();
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string key;
    double kb = 0;
    if (ls >> key >> kb && key == "MemAvailable:") {
      avail = kb * 1024;
      break;
    }
  }
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
    avail = std::min(avail, static_cast<double>(as.rlim_cur));
  return avail;
}

double check_scene_memory(const dem::SceneDef& def, const std::string& source, int copies) {
  const dem::SceneMemoryEstimate e = dem::estimate_scene_memory(def);
  const double need = e.bytes * copies;
  const double avail = available_memory_bytes();
  if (need > avail) {
    const std::string what = dem::describe(e);
    throw InputError(source + ": the scene needs about " + dem::format_bytes(need) + " (" +
                     (copies > 1 ? std::to_string(copies) + " built side by side, each " + what : what) +
                     "), more than the " + dem::format_bytes(avail) +
                     " this machine has available (MemAvailable in /proc/meminfo, or ulimit -v); lower the particle "
                     "count or the Verlet skin (neighbors.skin_m), or run it on a larger machine "
                     "(docs/config-scene.md, \"Memory\")");
  }
  return e.spheres;
}

double peak_rss_bytes() {
  rusage ru{};
  return getrusage(RUSAGE_SELF, &ru) == 0 ? static_cast<double>(ru.ru_maxrss) * 1024 : 0;  // ru_maxrss is in KiB
}

}  // namespace voidspan::cli
