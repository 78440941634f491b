// The engine's folders have one order, from definitions up to the writers
// (docs/dem-engine.md, "Layers"): a file may include its own folder and the folders
// below it, never one above. The kernel folders share a layer; among them the includes
// must not run in a circle. A new folder must be given its layer here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::map<std::string, int>& layers() {
  static const std::map<std::string, int> kLayer = {
      {"def", 0},                                                                 // input types, errors, value types
      {"model", 1},                                                               // laws and geometry, no state
      {"store", 2},                                                               // structure-of-arrays stores
      {"core", 3},                                                                // the state, stage list, fused sphere stage
      {"contacts", 4}, {"walls", 4},     {"neighbors", 4}, {"integrate", 4},     // kernels
      {"clusters", 4}, {"diagnostics", 4}, {"sheet", 4},   {"coupling", 4}, {"support", 4},
      {"checkpoint", 5},                                                          // state <-> bytes
      {"scene", 6},                                                               // assembly and the public API
      {"io", 7},                                                                  // writers over the public API
      {"strain", 8},                                                              // post-processing: Delaunay strain (qhull)
  };
  return kLayer;
}

struct Include {
  std::string file, target;
};

// The folder named by `#include "dem_fem/<folder>/..."` on one line, or "" (a line scan:
// std::regex trips GCC 12's -Wmaybe-uninitialized inside libstdc++ under -Werror).
std::string included_folder(const std::string& line) {
  std::size_t p = line.find_first_not_of(" \t");
  if (p == std::string::npos || line.compare(p, 8, "#include") != 0) return "";
  p = line.find_first_not_of(" \t", p + 8);
  const std::string prefix = "\"dem_fem/";
  if (p == std::string::npos || line.compare(p, prefix.size(), prefix) != 0) return "";
  const std::size_t b = p + prefix.size(), e = line.find('/', b);
  if (e == std::string::npos || e == b) return "";
  const std::string folder = line.substr(b, e - b);
  for (char c : folder)
    if (!((c >= 'a' && c <= 'z') || c == '_')) return "";
  return folder;
}

std::vector<Include> engine_includes() {
  const fs::path root = fs::path(VOIDSPAN_SOURCE_DIR) / "dem_fem";
  std::vector<Include> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const auto ext = e.path().extension();
    if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    std::ifstream in(e.path());
    const std::string rel = fs::relative(e.path(), root).generic_string();
    for (std::string line; std::getline(in, line);)
      if (std::string f = included_folder(line); !f.empty()) out.push_back({rel, f});
  }
  return out;
}

std::string folder_of(const std::string& rel) { return rel.substr(0, rel.find('/')); }

TEST(Layering, EveryEngineFolderHasALayer) {
  const fs::path root = fs::path(VOIDSPAN_SOURCE_DIR) / "dem_fem";
  for (const auto& e : fs::directory_iterator(root)) {
    if (!e.is_directory()) continue;
    EXPECT_TRUE(layers().count(e.path().filename().string()))
          << "dem_fem/" << e.path().filename().string()
          << "/ has no layer: add it to layers() in tests/unit/dem/layering_test.cpp and to docs/dem-engine.md";
  }
}

TEST(Layering, NoIncludeRunsUpTheLayers) {
  const auto incs = engine_includes();
  ASSERT_GT(incs.size(), 50u) << "the scan found too few includes: wrong source dir?";
  for (const Include& i : incs) {
    const std::string from = folder_of(i.file);
    const auto a = layers().find(from), b = layers().find(i.target);
    if (a == layers().end() || b == layers().end()) continue;  // reported by the test above
    EXPECT_LE(b->second, a->second) << "dem_fem/" << i.file << " (layer " << a->second << ", " << from
                                    << ") includes dem_fem/" << i.target << "/ (layer " << b->second
                                    << "): move the shared part down, or the including file up";
  }
}

TEST(Layering, KernelFoldersIncludeEachOtherWithoutACircle) {
  std::map<std::string, std::set<std::string>> edges;
  for (const Include& i : engine_includes()) {
    const std::string from = folder_of(i.file);
    if (from != i.target && layers().count(from) && layers().count(i.target) &&
        layers().at(from) == layers().at(i.target))
      edges[from].insert(i.target);
  }
  std::map<std::string, int> mark;  // 0 unseen, 1 on the path, 2 done
  std::vector<std::string> path;
  std::function<void(const std::string&)> visit = [&](const std::string& f) {
    mark[f] = 1;
    path.push_back(f);
    for (const auto& t : edges[f]) {
      if (mark[t] == 1) {
        std::string cycle;
        for (const auto& p : path) cycle += p + " -> ";
        ADD_FAILURE() << "include circle between kernel folders: " << cycle << t;
      } else if (mark[t] == 0) {
        visit(t);
      }
    }
    path.pop_back();
    mark[f] = 2;
  };
  for (const auto& [f, _] : edges)
    if (mark[f] == 0) visit(f);
}

}  // namespace
