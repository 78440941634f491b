// voidspan_golden: compares the --json output of one example run with its golden file
// tests/regression/golden/<example>.json, or rewrites that file (--regenerate). Run by
// tests/cli/run_case.cmake for the golden_<example> tests (tests/cli/examples.cmake).
//
//   voidspan_golden --golden FILE --actual FILE --kind design|scene|compare --example NAME [--regenerate]
//   voidspan_golden --same-as FILE --actual FILE --kind KIND [--skip KEY ...]
//
// --same-as: the output against another run's output (e.g. a restarted run against the
// straight one), every compared leaf exactly equal, the kind's skipped keys and the
// --skip keys left out on both sides.
//
// A golden file holds named tolerance classes, each with its reason, and one entry per
// quantity (a JSON pointer into the output) with its value and its class. A quantity
// passes when |new - golden| <= max(absolute, relative * |golden|); strings, booleans,
// nulls and the "exact" class must be equal. Regenerating keeps the header, the classes
// and the class of every quantity already there, so a tolerance edited by hand stays.
// Exit 0 when every quantity passes (or after regenerating), 1 otherwise.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::ordered_json;

/// What a fresh golden file of each kind pins and how closely. A quantity's class is
/// chosen once, when it first enters the file; after that the file is the reference.
struct KindRules {
  std::set<std::string> skipped_keys;  ///< never compared, wherever they occur
  std::string float_class;             ///< class of a non-integer number
  Json classes;                        ///< the tolerance classes a fresh file starts with
};

KindRules rules_for(const std::string& kind) {
  const Json exact = {{"reason", "counts, names, states and flags: any change is a change of behaviour"}};
  if (kind == "design") {
    return {{"inputs", "assumptions", "formula", "voidspan_version"},
            "analytical",
            {{"analytical",
              {{"relative", 1e-9},
               {"absolute", 1e-12},
               {"reason", "closed forms and root finding converged far below this: only round-off (another compiler or "
                          "libm) may move them; the absolute floor is for quantities that are 0"}}},
             {"exact", exact}}};
  }
  if (kind == "scene") {
    return {{"wall_time_s", "particle_steps_per_s", "stages", "output_dir", "memory"},
            "dem",
            {{"dem",
              {{"relative", 1e-12},
               {"absolute", 0.0},
               {"reason", "a DEM run is bitwise deterministic for a fixed thread count (the forces are summed in a "
                          "fixed order): this leaves room for round-off in a compiler or libm change only, and catches "
                          "any change of the physics or of the order of the sums"}}},
             {"dem_residual",
              {{"relative", 1e-9},
               {"absolute", 0.0},
               {"reason", "the energy residual is a difference of the ledger's sums: the cancellation amplifies the "
                          "round-off of its terms by about 1/residual"}}},
             {"exact", exact}}};
  }
  if (kind == "triaxial") {
    return {{"wall_time_s", "config", "preparation_trials"},
            "dem",
            {{"dem",
              {{"relative", 1e-10},
               {"absolute", 0.0},
               {"reason", "the triaxial is a DEM run, bitwise deterministic for a fixed thread count; its fitted "
                          "quantities (E50, dilatancy, residual window) are sums over the history, so this leaves "
                          "room for round-off in a compiler or libm change only"}}},
             {"exact", exact}}};
  }
  if (kind == "compare") {
    // The analytical side is pinned as tightly as the DEM side: both are deterministic.
    return {{"inputs", "assumptions", "formula", "voidspan_version", "preparation_wall_time_s", "collapse_wall_time_s",
             "wall_time_s", "source", "warnings", "expansion_coefficient_note", "vtu", "output_dir"},
            "dem",
            {{"dem",
              {{"relative", 1e-12},
               {"absolute", 0.0},
               {"reason", "the staged FEM-DEM run is bitwise deterministic for a fixed thread count and the design is "
                          "closed forms and roots: this leaves room for round-off in a compiler or libm change only"}}},
             {"exact", exact}}};
  }
  return {};
}

/// Class of a quantity entering the file for the first time.
std::string default_class(const KindRules& rules, const std::string& pointer, const Json& v) {
  if (!v.is_number_float()) return "exact";
  if (pointer.size() >= 25 && pointer.compare(pointer.size() - 25, 25, "/energy_relative_residual") == 0)
    return "dem_residual";
  return rules.float_class;
}

/// Every compared leaf of `node`, keyed by its JSON pointer (timings, echoes of the
/// inputs and wording are left out: they are not results).
void leaves(const Json& node, const std::string& pointer, const KindRules& rules, Json& out) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      if (!rules.skipped_keys.count(it.key())) leaves(*it, pointer + "/" + it.key(), rules, out);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) leaves(node[i], pointer + "/" + std::to_string(i), rules, out);
  } else {
    out[pointer] = node;
  }
}

Json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return Json::parse(in);
}

std::string show(const Json& v) { return v.dump(); }

std::string describe(const std::string& name, const Json& c) {
  if (!c.contains("relative") && !c.contains("absolute")) return name == "exact" ? name : name + ": exact";
  std::ostringstream os;
  os << name << ": relative " << c.value("relative", 0.0) << ", absolute " << c.value("absolute", 0.0);
  return os.str();
}

/// "" when `got` matches `want` under class `c`, else what differs.
std::string compare(const Json& want, const Json& got, const std::string& class_name, const Json& c) {
  const bool numeric_class = c.contains("relative") || c.contains("absolute");
  if (want.is_number() && got.is_number() && numeric_class) {
    const double a = want.get<double>(), b = got.get<double>();
    const double tol = std::max(c.value("absolute", 0.0), c.value("relative", 0.0) * std::abs(a));
    const double diff = std::abs(b - a);
    if (diff <= tol) return {};
    std::ostringstream os;
    os.precision(3);
    os << "|difference| " << diff << " > tolerance " << tol << " (" << describe(class_name, c) << ")";
    return os.str();
  }
  if (want == got) return {};
  return "not equal (" + describe(class_name, c) + ")";
}

/// The golden file as text: one line per quantity, so that a diff shows what moved.
std::string file_text(const Json& golden) {
  Json head = golden;
  head.erase("quantities");
  std::string text = head.dump(2);
  text.erase(text.size() - 2);  // the closing "\n}"
  text += ",\n  \"quantities\": {";
  const Json& q = golden["quantities"];
  std::size_t k = 0;
  for (auto it = q.begin(); it != q.end(); ++it, ++k)
    text += std::string(k ? "," : "") + "\n    " + Json(it.key()).dump() + ": " + it->dump();
  return text + "\n  }\n}\n";
}

/// Every leaf of `actual` equal to the same leaf of `reference` and none missing on
/// either side: 0, else 1 with what differs on stderr.
int same_as(const Json& reference, const Json& actual, const KindRules& rules, const std::string& reference_path) {
  Json want = Json::object(), got = Json::object();
  leaves(reference, "", rules, want);
  leaves(actual, "", rules, got);
  int failed = 0;
  for (auto it = want.begin(); it != want.end(); ++it) {
    if (!got.contains(it.key())) {
      std::cerr << it.key() << ": " << show(*it) << " in the reference, absent here\n";
      ++failed;
    } else if (got[it.key()] != *it) {
      std::cerr << it.key() << ": " << show(*it) << " in the reference, " << show(got[it.key()]) << " here\n";
      ++failed;
    }
  }
  for (auto it = got.begin(); it != got.end(); ++it)
    if (!want.contains(it.key())) {
      std::cerr << it.key() << ": " << show(*it) << " here, absent in the reference\n";
      ++failed;
    }
  if (failed) {
    std::cerr << failed << " quantities differ from " << reference_path << '\n';
    return 1;
  }
  std::cout << want.size() << " quantities equal those of " << reference_path << '\n';
  return 0;
}

int run(int argc, char** argv) {
  std::string golden_path, actual_path, kind, example, same_as_path;
  std::vector<std::string> skip;
  bool regenerate = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--golden") golden_path = next();
    else if (a == "--actual") actual_path = next();
    else if (a == "--kind") kind = next();
    else if (a == "--example") example = next();
    else if (a == "--regenerate") regenerate = true;
    else if (a == "--same-as") same_as_path = next();
    else if (a == "--skip") skip.push_back(next());
    else throw std::runtime_error("unknown argument " + a);
  }
  KindRules rules = rules_for(kind);
  if (rules.float_class.empty()) throw std::runtime_error("no golden rules for kind \"" + kind + "\"");
  if (!same_as_path.empty()) {
    rules.skipped_keys.insert(skip.begin(), skip.end());
    return same_as(read_json(same_as_path), read_json(actual_path), rules, same_as_path);
  }
  const std::string again = "VOIDSPAN_REGENERATE_GOLDEN=1 ctest --test-dir build -R '^golden_" + example + "$'";

  Json now = Json::object();
  leaves(read_json(actual_path), "", rules, now);

  std::ifstream probe(golden_path);
  Json golden;
  if (probe) golden = read_json(golden_path);
  if (!probe && !regenerate) {
    std::cerr << "no golden file " << golden_path << "\ncreate it with: " << again << "\nthen review and commit it\n";
    return 1;
  }

  if (regenerate) {
    Json out = Json::object();
    out["example"] = "data/examples/" + example + ".json";
    out["kind"] = kind;
    out["how_to_update"] = again + " (then review the diff)";
    out["tolerances"] = golden.contains("tolerances") ? golden["tolerances"] : rules.classes;
    Json& q = out["quantities"] = Json::object();
    int changed = 0, added = 0;
    for (auto it = now.begin(); it != now.end(); ++it) {
      const Json* old = golden.contains("quantities") && golden["quantities"].contains(it.key())
                            ? &golden["quantities"][it.key()]
                            : nullptr;
      const std::string c = old ? (*old)["tolerance"].get<std::string>() : default_class(rules, it.key(), *it);
      if (!out["tolerances"].contains(c)) out["tolerances"][c] = rules.classes[c];
      q[it.key()] = {{"value", *it}, {"tolerance", c}};
      if (!old) ++added;
      else if ((*old)["value"] != *it) ++changed;
    }
    int removed = 0;
    if (golden.contains("quantities"))
      for (auto it = golden["quantities"].begin(); it != golden["quantities"].end(); ++it) removed += !now.contains(it.key());
    std::ofstream(golden_path) << file_text(out);
    std::cout << "regenerated " << golden_path << ": " << q.size() << " quantities, " << changed << " changed, "
              << added << " new, " << removed << " removed\n";
    return 0;
  }

  int failed = 0;
  const Json& classes = golden["tolerances"];
  for (auto it = golden["quantities"].begin(); it != golden["quantities"].end(); ++it) {
    const std::string& pointer = it.key();
    const Json& want = (*it)["value"];
    const std::string class_name = (*it)["tolerance"].get<std::string>();
    if (!classes.contains(class_name)) {
      std::cerr << pointer << ": tolerance class \"" << class_name << "\" is not in \"tolerances\"\n";
      ++failed;
      continue;
    }
    if (!now.contains(pointer)) {
      std::cerr << pointer << ": golden " << show(want) << ", new: the output has no such quantity\n";
      ++failed;
      continue;
    }
    const std::string why = compare(want, now[pointer], class_name, classes[class_name]);
    if (why.empty()) continue;
    std::cerr << pointer << ": golden " << show(want) << ", new " << show(now[pointer]) << ", " << why << '\n';
    ++failed;
  }
  std::vector<std::string> fresh;  // new outputs are not a regression, but say so
  for (auto it = now.begin(); it != now.end(); ++it)
    if (!golden["quantities"].contains(it.key())) fresh.push_back(it.key());
  if (!fresh.empty())
    std::cout << "note: " << fresh.size() << " quantities of the output are not in the golden file (" << fresh.front()
              << (fresh.size() > 1 ? ", ..." : "") << "); regenerate to pin them\n";
  if (failed) {
    std::cerr << failed << " of " << golden["quantities"].size() << " quantities differ from " << golden_path
              << "\nif the change is intended: " << again << ", review the diff and commit it\n";
    return 1;
  }
  std::cout << golden["quantities"].size() << " quantities match " << golden_path << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "voidspan_golden: " << e.what() << '\n';
    return 1;
  }
}
