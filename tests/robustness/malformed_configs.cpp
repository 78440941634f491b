// The malformed-config test (issue 15, "Keep it so"; docs/robustness.md).
//
// A seeded generator derives configs from every bundled data/examples/*.json (keys
// removed, renamed, retyped; numbers pushed to 0, negative, 1e300 and beyond; NaN and
// Infinity text; huge arrays and strings; truncated, garbled and deeply nested files;
// odd paths) and runs each through the real executable, `voidspan check` and the
// example's own command (`design`, `simulate --steps 5` for a scene, `triaxial`,
// `calibrate`), under a time and a memory limit. A run fails the test when it
//   - ends other than with an exit code its command documents (0, 1, 2; calibrate 3),
//     or on a signal,
//   - exceeds its time limit (except a triaxial or calibration run that `check`
//     accepts: those commands have no step limit, see kCommands),
//   - runs out of its memory limit (std::bad_alloc, or ASan's RSS limit),
//   - prints a sanitizer report (ASan, UBSan, LeakSanitizer).
// The failing configs are kept in WORK/failures with the command and its stderr.
//
// Usage: voidspan_malformed_configs --exe PATH --examples DIR --work DIR
//          [--seed N] [--total N | --per-example N] [--jobs N] [--timeout S]
//          [--memory-mb M] [--outrun S] [--sanitized] [--known FILE]
// It is a separate program rather than a GoogleTest because it only spawns processes
// and reads their exit status; it links nothing of voidspan but nlohmann_json.
#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <list>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string exe, examples, work;
  std::uint64_t seed = 15;
  long total = 1000;       // configs over all examples, spread evenly (at least this many)
  long per_example = 0;    // overrides total when > 0
  int jobs = 2;
  double timeout_s = 10.0;
  double outrun_s = 1.0;   // the limit of a command that may outrun any limit (kCommands)
  long memory_mb = 1024;
  bool sanitized = false;  // ASan build: no address-space limit (ASan reserves terabytes), an RSS limit
  std::string known;       // known-failures file (see read_known)
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "voidspan_malformed_configs: " << why << "\n"
            << "usage: voidspan_malformed_configs --exe PATH --examples DIR --work DIR [--seed N]\n"
            << "         [--total N | --per-example N] [--jobs N] [--timeout S] [--memory-mb M] [--outrun S]\n"
            << "         [--sanitized]\n"
            << "         [--known FILE]\n";
  std::exit(2);
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--exe") o.exe = value();
    else if (a == "--examples") o.examples = value();
    else if (a == "--work") o.work = value();
    else if (a == "--seed") o.seed = std::stoull(value());
    else if (a == "--total") o.total = std::stol(value());
    else if (a == "--per-example") o.per_example = std::stol(value());
    else if (a == "--jobs") o.jobs = std::max(1, std::stoi(value()));
    else if (a == "--timeout") o.timeout_s = std::stod(value());
    else if (a == "--memory-mb") o.memory_mb = std::stol(value());
    else if (a == "--outrun") o.outrun_s = std::stod(value());
    else if (a == "--sanitized") o.sanitized = true;
    else if (a == "--known") o.known = value();
    else usage("unknown option " + a);
  }
  if (o.exe.empty() || o.examples.empty() || o.work.empty()) usage("--exe, --examples and --work are required");
  return o;
}

// ---------------------------------------------------------------------------------
// Mutations. A mutant is the example's DOM with one to three structural changes, then
// perhaps one change of its text. Each change is named, for the failure report.

class Mutator {
 public:
  Mutator(std::uint64_t seed, std::string example_path) : rng_(seed), example_path_(std::move(example_path)) {}

  /// Returns the mutant's text; `what` lists the changes made.
  std::string mutate(Json doc, std::vector<std::string>& what) {
    const int structural = pick(1, 3);
    big_ = false;
    for (int k = 0; k < structural; ++k) structural_change(doc, what);
    // Indented, a 5000-level nest would take 25 MB of spaces.
    std::string text = doc.dump(!big_ && chance(0.5) ? 2 : -1);
    if (chance(0.3)) text_change(text, what);
    return text;
  }

 private:
  struct Slot {
    Json* parent;       // object or array holding the value (null for the root)
    std::string key;    // member name when the parent is an object
    std::size_t index;  // element index when the parent is an array
    Json* value;
  };

  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  template <class T>
  const T& one_of(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(pick(0, static_cast<int>(v.size()) - 1))];
  }

  void collect(Json& node, Json* parent, const std::string& key, std::size_t index, std::vector<Slot>& out) {
    out.push_back({parent, key, index, &node});
    if (node.is_object()) {
      for (auto it = node.begin(); it != node.end(); ++it) collect(it.value(), &node, it.key(), 0, out);
    } else if (node.is_array()) {
      // A long array (a particle list) is sampled, not walked: its elements are alike.
      const std::size_t n = std::min<std::size_t>(node.size(), 8);
      for (std::size_t i = 0; i < n; ++i) collect(node[i], &node, "", i, out);
    }
  }

  Slot random_slot(Json& doc, bool members_only) {
    std::vector<Slot> slots;
    collect(doc, nullptr, "", 0, slots);
    if (members_only)
      std::erase_if(slots, [](const Slot& s) { return !s.parent || !s.parent->is_object(); });
    if (slots.empty()) return {nullptr, "", 0, &doc};
    return one_of(slots);
  }

  /// A value of another type than `v`.
  Json other_type(const Json& v) {
    const std::vector<Json> pool = {Json("text"), Json(""), Json(true), Json(false), Json(nullptr), Json::array(),
                                    Json::object(), Json::array({1, 2, 3}), Json{{"a", 1}}, Json(0), Json(1.5),
                                    Json(-7), Json("1e3"), Json("null")};
    for (int tries = 0; tries < 20; ++tries) {
      const Json& c = one_of(pool);
      if (c.type() != v.type()) return c;
    }
    return Json("text");
  }

  /// A number a user might mistype, or one at the edge of what doubles and integers hold.
  Json odd_number(const Json& v) {
    const double x = v.is_number() ? v.get<double>() : 1.0;
    switch (pick(0, 17)) {
      case 0: return 0;
      case 1: return -0.0;
      case 2: return -1;
      case 3: return -x;
      case 4: return x * 1e3;
      case 5: return x * 1e6;
      case 6: return 1e300;
      case 7: return -1e300;
      case 8: return 1e-300;
      case 9: return 5e-324;
      case 10: return 9.2e18;
      case 11: return 1e19;
      case 12: return std::numeric_limits<std::int64_t>::min();
      case 13: return std::numeric_limits<std::uint64_t>::max();
      case 14: return 9007199254740993LL;  // 2^53 + 1
      case 15: return x + 0.5;             // not a whole number
      case 16: return 1e7;
      default: return 1e12;
    }
  }

  /// Paths that are not particle files or checkpoints: devices, folders, the config.
  Json odd_path() {
    return Json(one_of(std::vector<std::string>{"/dev/zero", "/dev/null", "/dev/urandom", "/", ".", "",
                                                "/nonexistent/file.txt", example_path_, "/proc/self/status"}));
  }

  static bool is_path_key(const std::string& k) {
    return k == "path" || k == "restart_from" || k == "directory";
  }

  void structural_change(Json& doc, std::vector<std::string>& what) {
    switch (pick(0, 7)) {
      case 0: {  // remove a key
        Slot s = random_slot(doc, true);
        if (!s.parent) return;
        what.push_back("remove " + s.key);
        s.parent->erase(s.key);
        return;
      }
      case 1: {  // rename a key (a typo, a case change, an empty or a very long name)
        Slot s = random_slot(doc, true);
        if (!s.parent) return;
        std::string k = s.key;
        switch (pick(0, 5)) {
          case 0: if (!k.empty()) k.erase(static_cast<std::size_t>(pick(0, static_cast<int>(k.size()) - 1)), 1); break;
          case 1: if (k.size() > 1) std::swap(k[0], k[1]); break;
          case 2: k += "_x"; break;
          case 3: std::transform(k.begin(), k.end(), k.begin(), ::toupper); break;
          case 4: k = ""; break;
          default: k = std::string(10000, 'k'); break;
        }
        if (s.parent->contains(k)) return;
        what.push_back("rename " + s.key + " -> " + k.substr(0, 40));
        Json v = *s.value;
        s.parent->erase(s.key);
        (*s.parent)[k] = std::move(v);
        return;
      }
      case 2: {  // retype
        Slot s = random_slot(doc, false);
        what.push_back("retype " + s.key);
        *s.value = other_type(*s.value);
        return;
      }
      case 3:
      case 4: {  // a number pushed to an edge (the most common kind of mistake)
        std::vector<Slot> slots;
        collect(doc, nullptr, "", 0, slots);
        std::erase_if(slots, [](const Slot& s) { return !s.value->is_number(); });
        if (slots.empty()) return;
        Slot s = one_of(slots);
        *s.value = odd_number(*s.value);
        what.push_back("number " + s.key + " = " + s.value->dump());
        return;
      }
      case 5: {  // a huge array, or a huge string
        Slot s = random_slot(doc, false);
        const std::size_t n = static_cast<std::size_t>(one_of(std::vector<int>{1000, 20000, 100000}));
        if (chance(0.2)) {
          *s.value = std::string(n * 4, 'x');
          what.push_back("huge string at " + s.key);
          return;
        }
        Json a = Json::array();
        // Copies of an array's first element (more sources, materials, items), or numbers.
        const Json element = s.value->is_array() && !s.value->empty() && n <= 1000 ? (*s.value)[0] : Json(1.0);
        for (std::size_t i = 0; i < n; ++i) a.push_back(element);
        *s.value = std::move(a);
        big_ = true;
        what.push_back("huge array (" + std::to_string(n) + ") at " + s.key);
        return;
      }
      case 6: {  // deep nesting
        Slot s = random_slot(doc, false);
        const int depth = one_of(std::vector<int>{20, 31, 32, 33, 100, 5000});
        Json v = std::move(*s.value);
        for (int d = 0; d < depth; ++d) {  // moved, not copied: a copy per level is quadratic
          Json outer = chance(0.5) ? Json::array() : Json::object();
          if (outer.is_array()) outer.push_back(std::move(v));
          else outer["a"] = std::move(v);
          v = std::move(outer);
        }
        *s.value = std::move(v);
        big_ = true;
        what.push_back("nest " + std::to_string(depth) + " at " + s.key);
        return;
      }
      default: {  // an odd path (devices, folders) where a path is read, or anywhere
        std::vector<Slot> slots;
        collect(doc, nullptr, "", 0, slots);
        std::erase_if(slots, [](const Slot& s) { return !is_path_key(s.key); });
        Slot s = slots.empty() ? random_slot(doc, false) : one_of(slots);
        *s.value = odd_path();
        what.push_back("path " + s.key + " = " + s.value->dump());
        return;
      }
    }
  }

  void text_change(std::string& text, std::vector<std::string>& what) {
    switch (pick(0, 6)) {
      case 0: {
        const std::size_t at = static_cast<std::size_t>(pick(0, static_cast<int>(text.size())));
        text.resize(at);
        what.push_back("truncate at " + std::to_string(at));
        return;
      }
      case 1: {  // a number token becomes NaN, Infinity, 1e999 or a JSON-invalid form
        const std::string token = one_of(std::vector<std::string>{"NaN", "nan", "Infinity", "-Infinity", "1e999",
                                                                  "-1e999", "0x10", ".5", "01", "+1", "1e"});
        std::vector<std::size_t> starts;
        for (std::size_t i = 1; i < text.size(); ++i)
          if (std::isdigit(static_cast<unsigned char>(text[i])) && (text[i - 1] == ' ' || text[i - 1] == ':' ||
                                                                    text[i - 1] == '[' || text[i - 1] == ','))
            starts.push_back(i);
        if (starts.empty()) return;
        const std::size_t b = one_of(starts);
        std::size_t e = b;
        while (e < text.size() && (std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == '.' ||
                                   text[e] == '-' || text[e] == '+'))
          ++e;
        text.replace(b, e - b, token);
        what.push_back("token " + token);
        return;
      }
      case 2: {  // a garbled byte: NUL, invalid UTF-8, a quote, a brace
        if (text.empty()) return;
        const char bytes[] = {'\0', '\xff', '\xc3', '"', '{', '}', ']', ',', '\\'};
        text[static_cast<std::size_t>(pick(0, static_cast<int>(text.size()) - 1))] =
            bytes[static_cast<std::size_t>(pick(0, static_cast<int>(sizeof bytes) - 1))];
        what.push_back("garble a byte");
        return;
      }
      case 3:
        text.insert(std::min<std::size_t>(1, text.size()), "\"kind\": \"scene\", \"kind\": \"design\", ");
        what.push_back("duplicate keys");
        return;
      case 4:
        text = one_of(std::vector<std::string>{"", " \n\t", "\xEF\xBB\xBF" + text, text + " trailing", text + text,
                                               "// comment\n" + text, "[" + text + "]", "null", "\"design\""});
        what.push_back("document form");
        return;
      case 5: {  // a very long number literal
        const std::size_t at = text.find(": 1");
        if (at == std::string::npos) return;
        text.insert(at + 2, std::string(100000, '9'));
        what.push_back("long number literal");
        return;
      }
      default:
        text.insert(std::min<std::size_t>(text.size(), static_cast<std::size_t>(pick(0, 40))), "\xe2\x80\x8b");
        what.push_back("zero-width space");
        return;
    }
  }

  std::mt19937_64 rng_;
  std::string example_path_;
  bool big_ = false;  // a huge array or a deep nest: written without indentation
};

// Paths written in an example are relative to its folder: make them absolute so that a
// mutant written elsewhere still means the same.
void absolutise_paths(Json& node, const fs::path& base) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if ((it.key() == "path" || it.key() == "restart_from" || it.key() == "directory") && it->is_string() &&
          !it->get<std::string>().empty() && fs::path(it->get<std::string>()).is_relative())
        *it = (base / it->get<std::string>()).lexically_normal().string();
      else
        absolutise_paths(*it, base);
    }
  } else if (node.is_array()) {
    for (auto& e : node) absolutise_paths(e, base);
  }
}

// ---------------------------------------------------------------------------------
// Running: a pool of child processes, each in its own process group with its limits.

struct Run {
  std::string example, config, label;  // label: the mutations, for the report
  std::vector<std::string> args;       // after the executable
  std::string out_dir;                 // removed after the run (simulate outputs)
  std::vector<int> exits;              // the exit codes its command documents
  double limit_s = 0;                  // wall time
  bool may_outrun = false;             // reaching limit_s is not a failure (kCommands)
  pid_t pid = -1;
  Clock::time_point start;
  std::string stdout_path, stderr_path;
};

struct Outcome {
  bool failed = false;
  std::string why;
  int exit_code = -1;
};

std::string read_head(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string s(max_bytes, '\0');
  in.read(s.data(), static_cast<std::streamsize>(max_bytes));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

pid_t spawn(const Options& o, Run& r) {
  std::vector<std::string> argv_s = {o.exe};
  argv_s.insert(argv_s.end(), r.args.begin(), r.args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const char* out_path = r.stdout_path.c_str();
  const char* err_path = r.stderr_path.c_str();
  const rlim_t mem = static_cast<rlim_t>(o.memory_mb) << 20;
  const rlimit as{mem, mem};
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(r.limit_s)) * 4 + 1;  // threads add up: wall time decides
  const rlimit c{cpu, cpu};
  const rlimit f{rlim_t(256) << 20, rlim_t(256) << 20};
  const bool limit_as = !o.sanitized;
  // vfork, not fork: fork copies the page tables of this process for every one of the
  // thousands of runs, which on a loaded machine cost more than the runs themselves.
  // The child only makes system calls on data prepared above, then execs.
  const pid_t pid = vfork();
  if (pid != 0) return pid;
  // Child: its own process group (the time limit kills it with every thread and child),
  // stdin from /dev/null, outputs to files, limits on memory, CPU time and file size.
  setpgid(0, 0);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);  // the parent blocks SIGCHLD to wait for it
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || err < 0) _exit(125);
  dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  if (limit_as) setrlimit(RLIMIT_AS, &as);
  setrlimit(RLIMIT_CPU, &c);
  setrlimit(RLIMIT_FSIZE, &f);
  execv(argv[0], argv.data());
  _exit(127);
}

/// exit_code: what the run returned; kOutran for a run stopped at its limit that may be.
constexpr int kOutran = -2;

Outcome judge(const Run& r, int status, bool timed_out) {
  Outcome o;
  const std::string err = read_head(r.stderr_path, 1 << 16);
  for (const char* report : {"AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer", "runtime error:",
                             "MemorySanitizer", "ThreadSanitizer"}) {
    if (err.find(report) != std::string::npos) {
      o.failed = true;
      o.why = std::string("sanitizer report (") + report + ")";
      return o;
    }
  }
  if (timed_out && r.may_outrun) {
    o.exit_code = kOutran;
    return o;
  }
  if (timed_out) {
    o.failed = true;
    o.why = "exceeded the time limit of " + std::to_string(r.limit_s) + " s";
    return o;
  }
  if (WIFSIGNALED(status)) {
    o.failed = true;
    o.why = std::string("killed by signal ") + strsignal(WTERMSIG(status));
    return o;
  }
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (std::find(r.exits.begin(), r.exits.end(), o.exit_code) == r.exits.end()) {
    std::string documented;
    for (int e : r.exits) documented += (documented.empty() ? "" : ", ") + std::to_string(e);
    o.failed = true;
    o.why = "exit code " + std::to_string(o.exit_code) + " (documented: " + documented + ")";
  } else if (err.find("bad_alloc") != std::string::npos) {
    o.failed = true;
    o.why = "ran out of the memory limit (std::bad_alloc)";
  }
  return o;
}

struct Tally {
  long configs = 0, runs = 0, failures = 0, known = 0;
  double cpu_s = 0;  // user + system time of the runs
  std::map<int, long> exits;
};

double cpu_seconds(const rusage& ru) {
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}


/// A failure that comes from code this test cannot change yet, listed in the known-
/// failures file with the issue that tracks it: reported, not failing the test.
struct Known {
  std::string example_glob;
  std::string mutation;  ///< text the mutations' label contains
  std::string why;
};

std::vector<Known> read_known(const std::string& path) {
  std::vector<Known> out;
  if (path.empty()) return out;
  std::ifstream in(path);
  if (!in) usage("cannot read " + path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
    if (f.size() != 3) usage(path + ": each line is EXAMPLE-GLOB<TAB>MUTATION-TEXT<TAB>WHY, got: " + line);
    out.push_back({f[0], f[1], f[2]});
  }
  return out;
}

const Known* known_failure(const std::vector<Known>& known, const Run& r) {
  for (const Known& k : known)
    if (fnmatch(k.example_glob.c_str(), r.example.c_str(), 0) == 0 && r.label.find(k.mutation) != std::string::npos)
      return &k;
  return nullptr;
}

/// The first line of a run's stderr after "voidspan: ", with the work folder's paths cut.
std::string first_message(const Run& r) {
  std::string err = read_head(r.stderr_path, 2000);
  std::string line;
  for (std::stringstream ss(err); std::getline(ss, line);)
    if (line.find("invalid input") == std::string::npos && !line.empty()) break;
  if (line.rfind("voidspan: ", 0) == 0) line = line.substr(10);
  if (const auto slash = line.find('/'); slash != std::string::npos) line = line.substr(0, slash) + "...";
  return line.substr(0, 100);
}

/// The command each kind of config is run through besides `voidspan check`, with
/// {config} and {out} (an output folder, removed afterwards). A new command's example
/// kind joins here (docs/robustness.md); an example of an unlisted kind stops the test.
struct Command {
  std::vector<std::string> args;
  std::vector<int> exits;  ///< the exit codes the command documents
  /// Its examples' share of mutants. `triaxial` and `calibrate` have no step limit (a
  /// valid config runs its whole test, tens of seconds), so they run under --outrun and
  /// reaching it is no failure: what they must do at once is refuse (the reader, the
  /// protocol checks, the scene build) or start; each accepted mutant costs the limit,
  /// hence the smaller share.
  double share = 1.0;
  bool may_outrun = false;
};
const std::map<std::string, Command> kCommands = {
    {"design", {{"design", "{config}", "--json"}, {0, 1, 2}}},
    {"scene", {{"simulate", "{config}", "--steps", "5", "--out", "{out}"}, {0, 1, 2}}},
    {"triaxial", {{"triaxial", "{config}", "--json", "--out", "{out}"}, {0, 1, 2}, 0.4, true}},
    {"calibration", {{"calibrate", "{config}", "--json", "--out", "{out}"}, {0, 1, 2, 3}, 0.4, true}},
    // compare: no step limit either (a design and a staged scene).
    {"compare", {{"compare", "{config}", "--json", "--out", "{out}"}, {0, 1, 2}, 0.4, true}},
};

/// An example and the mutants to derive from it.
struct Example {
  fs::path path;
  const Command* command = nullptr;
  long mutants = 0;
};

/// Lazily: the mutants of every example, one after the other (their runs are queued as
/// slots free up, so that writing the next mutant overlaps the runs of the last).
class Generator {
 public:
  Generator(const Options& o, std::vector<Example> examples) : o_(o), examples_(std::move(examples)) {}

  bool done() const { return example_ >= examples_.size(); }

  /// The two runs of the next mutant: `voidspan check` and the example's command.
  std::vector<Run> next() {
    if (index_ == 0) start_example();
    std::vector<std::string> what;
    const std::string text = mutator_->mutate(doc_, what);
    const std::string base = (fs::path(o_.work) / (stem_ + "_" + std::to_string(index_))).string();
    std::ofstream(base + ".json", std::ios::binary) << text;
    std::string label;
    for (const auto& w : what) label += (label.empty() ? "" : "; ") + w;
    const Example& ex = examples_[example_];
    Run check{stem_, base + ".json", label, {"check", base + ".json"}, "", {0, 1, 2}, o_.timeout_s, false,
              -1, {}, base + ".check.out", base + ".check.err"};
    Run cmd{stem_,         base + ".json",
            label,         {},
            base + "_out", ex.command->exits,
            ex.command->may_outrun ? o_.outrun_s : o_.timeout_s,
            ex.command->may_outrun,
            -1,            {},
            base + ".cmd.out", base + ".cmd.err"};
    for (const std::string& a : ex.command->args)
      cmd.args.push_back(a == "{config}" ? cmd.config : a == "{out}" ? cmd.out_dir : a);
    if (++index_ == ex.mutants) {
      index_ = 0;
      ++example_;
    }
    return {std::move(check), std::move(cmd)};
  }

 private:
  void start_example() {
    const fs::path& ex = examples_[example_].path;
    std::ifstream in(ex);
    doc_ = Json::parse(in);
    absolutise_paths(doc_, fs::absolute(ex).parent_path());
    stem_ = ex.stem().string();
    // One stream per example, so that adding an example changes no other's mutants.
    mutator_.emplace(o_.seed * 0x9E3779B97F4A7C15ull + std::hash<std::string>{}(stem_), fs::absolute(ex).string());
  }

  const Options& o_;
  std::vector<Example> examples_;
  std::size_t example_ = 0;
  long index_ = 0;
  Json doc_;
  std::string stem_;
  std::optional<Mutator> mutator_;
};

}  // namespace

int main(int argc, char** argv) {
  Options opt = parse_options(argc, argv);
  const auto t0 = Clock::now();
  std::vector<Example> examples;
  for (const auto& e : fs::directory_iterator(opt.examples))
    if (e.path().extension() == ".json") examples.push_back({e.path()});
  std::sort(examples.begin(), examples.end(), [](const Example& a, const Example& b) { return a.path < b.path; });
  if (examples.empty()) usage("no *.json in " + opt.examples);
  double shares = 0;
  for (Example& ex : examples) {
    std::ifstream in(ex.path);
    const auto c = kCommands.find(Json::parse(in).value("kind", ""));
    if (c == kCommands.end()) usage(ex.path.string() + ": no command for its kind; add one to kCommands");
    ex.command = &c->second;
    shares += c->second.share;
  }
  // --total spread by share (rounded up, so at least that many in all).
  const long per_example = opt.per_example > 0 ? opt.per_example : static_cast<long>(std::ceil(opt.total / shares));
  for (Example& ex : examples) ex.mutants = std::max(1L, static_cast<long>(std::ceil(per_example * ex.command->share)));
  const std::vector<Known> known = read_known(opt.known);

  fs::remove_all(opt.work);
  const fs::path failures_dir = fs::path(opt.work) / "failures";
  fs::create_directories(failures_dir);
  opt.exe = fs::absolute(opt.exe).string();
  // Sanitizer reports must not be lost or turned into exit codes that look documented;
  // leaks are not what this test looks for. No plots: gnuplot is not under test.
  setenv("ASAN_OPTIONS", ("detect_leaks=0:exitcode=86:hard_rss_limit_mb=" + std::to_string(opt.memory_mb)).c_str(), 1);
  setenv("UBSAN_OPTIONS", "print_stacktrace=1:exitcode=87:halt_on_error=1", 1);
  setenv("VOIDSPAN_GNUPLOT", "/nonexistent/gnuplot", 1);

  // SIGCHLD is blocked and waited for (sigtimedwait): the loop sleeps until a run ends
  // or a time limit is due, instead of polling.
  sigset_t sigchld;
  sigemptyset(&sigchld);
  sigaddset(&sigchld, SIGCHLD);
  sigprocmask(SIG_BLOCK, &sigchld, nullptr);
  Generator gen(opt, examples);
  std::map<std::string, Tally> tally;
  std::map<std::string, long> runtime_messages;  // exit 1: what the program said, how often
  std::deque<Run> ready;
  std::list<Run> running;
  std::map<std::string, int> pending;  // config file -> its runs not finished
  long failures = 0, known_count = 0;
  std::ofstream report((failures_dir / "report.txt").string());

  // A config file is removed when both its runs are judged; a failing one is kept in
  // WORK/failures with the stderr of the run and a line in report.txt.
  auto finish = [&](Run& r, int status, bool timed_out, const rusage& ru) {
    const Outcome out = judge(r, status, timed_out);
    Tally& t = tally[r.example];
    ++t.runs;
    t.cpu_s += cpu_seconds(ru);
    if (!out.failed) {
      ++t.exits[out.exit_code];
      if (out.exit_code == 1) ++runtime_messages[first_message(r)];
    } else {
      std::string cmdline = "voidspan";
      for (const auto& a : r.args) cmdline += " " + a;
      const Known* k = known_failure(known, r);
      std::ostringstream msg;
      msg << (k ? "KNOWN " : "FAIL ") << r.example << ": " << out.why << "\n  mutations: " << r.label
          << "\n  command: " << cmdline << "\n";
      if (k) {
        ++known_count;
        ++t.known;
        msg << "  known: " << k->why << "\n";
      } else {
        ++failures;
        ++t.failures;
        msg << "  stderr: " << read_head(r.stderr_path, 600) << "\n";
      }
      std::cerr << msg.str();
      report << msg.str() << "\n";
      fs::copy_file(r.config, failures_dir / fs::path(r.config).filename(), fs::copy_options::overwrite_existing);
      fs::copy_file(r.stderr_path, failures_dir / fs::path(r.stderr_path).filename(),
                    fs::copy_options::overwrite_existing);
    }
    std::error_code ec;
    fs::remove(r.stdout_path, ec);
    fs::remove(r.stderr_path, ec);
    if (!r.out_dir.empty()) fs::remove_all(r.out_dir, ec);
    if (--pending[r.config] == 0) {
      fs::remove(r.config, ec);
      pending.erase(r.config);
    }
  };

  while (!gen.done() || !ready.empty() || !running.empty()) {
    while (running.size() < static_cast<std::size_t>(opt.jobs) && (!ready.empty() || !gen.done())) {
      if (ready.empty()) {
        for (Run& r : gen.next()) {
          ++pending[r.config];
          ready.push_back(std::move(r));
        }
        tally[ready.back().example].configs++;
      }
      running.push_back(std::move(ready.front()));
      ready.pop_front();
      Run& r = running.back();
      r.start = Clock::now();
      r.pid = spawn(opt, r);
      if (r.pid < 0) {
        std::perror("vfork");
        return 1;
      }
    }
    int status = 0;
    rusage ru{};
    const pid_t done = wait4(-1, &status, WNOHANG, &ru);
    if (done > 0) {
      const auto it = std::find_if(running.begin(), running.end(), [&](const Run& r) { return r.pid == done; });
      if (it != running.end()) {
        killpg(done, SIGKILL);  // threads or children it may have left
        finish(*it, status, false, ru);
        running.erase(it);
      }
      continue;
    }
    double wait_s = opt.timeout_s;
    for (auto it = running.begin(); it != running.end();) {
      const double left = it->limit_s - std::chrono::duration<double>(Clock::now() - it->start).count();
      if (left < 0) {
        killpg(it->pid, SIGKILL);
        wait4(it->pid, &status, 0, &ru);
        finish(*it, status, true, ru);
        it = running.erase(it);
      } else {
        wait_s = std::min(wait_s, left);
        ++it;
      }
    }
    if (running.empty()) continue;
    const timespec ts{static_cast<time_t>(wait_s), static_cast<long>((wait_s - std::floor(wait_s)) * 1e9) + 1000000};
    sigtimedwait(&sigchld, nullptr, &ts);
  }

  long configs = 0, runs = 0;
  double cpu = 0;
  std::cout << "malformed configs: seed " << opt.seed << ", " << per_example << " per example (times its share), limits "
            << opt.timeout_s << " s (" << opt.outrun_s << " s for triaxial and calibrate, exit -2 = reached) and "
            << opt.memory_mb << " MiB per run"
            << (opt.sanitized ? " (RSS, sanitized build)" : "") << "\n";
  for (const auto& [stem, t] : tally) {
    configs += t.configs;
    runs += t.runs;
    cpu += t.cpu_s;
    std::cout << "  " << stem << ": " << t.configs << " configs, " << t.runs << " runs, exits";
    for (const auto& [code, n] : t.exits) std::cout << " " << code << ":" << n;
    std::cout << ", failures " << t.failures << ", known " << t.known << ", " << t.cpu_s << " s CPU\n";
  }
  if (!runtime_messages.empty()) {
    std::cout << "exit 1 (runtime failures) said:\n";
    for (const auto& [m, n] : runtime_messages) std::cout << "  " << n << " x " << m << "\n";
  }
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cout << configs << " configs, " << runs << " runs (" << cpu << " s CPU), " << failures << " failures, "
            << known_count << " known, in " << secs << " s\n";
  if (failures || known_count) std::cout << "the configs and their stderr: " << failures_dir.string() << "\n";
  return failures ? 1 : 0;
}
