// The malformed-config test (issue 15, "Keep it so"; docs/robustness.md).
//
// A seeded generator derives configs from every bundled data/examples/*.json (keys
// removed, renamed, retyped; numbers pushed to 0, negative, 1e300 and beyond; NaN and
// Infinity text; huge arrays and strings; truncated, garbled and deeply nested files;
// odd paths) and runs each through the real executable, `voidspan check` and the
// example's own command (`design`, or `simulate --steps 5` for a scene), under a time
// and a memory limit. A run fails the test when it
//   - ends other than with exit 0, 1 or 2 (a signal included),
//   - exceeds its time limit,
//   - runs out of its memory limit (std::bad_alloc, or ASan's RSS limit),
//   - prints a sanitizer report (ASan, UBSan, LeakSanitizer).
// The failing configs are kept in WORK/failures with the command and its stderr.
//
// Usage: voidspan_malformed_configs --exe PATH --examples DIR --work DIR
//          [--seed N] [--total N | --per-example N] [--jobs N] [--timeout S]
//          [--memory-mb M] [--sanitized]
// It is a separate program rather than a GoogleTest because it only spawns processes
// and reads their exit status; it links nothing of voidspan but nlohmann_json.
#include <fcntl.h>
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
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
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
  long memory_mb = 1024;
  bool sanitized = false;  // ASan build: no address-space limit (ASan reserves terabytes), an RSS limit
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "voidspan_malformed_configs: " << why << "\n"
            << "usage: voidspan_malformed_configs --exe PATH --examples DIR --work DIR [--seed N]\n"
            << "         [--total N | --per-example N] [--jobs N] [--timeout S] [--memory-mb M] [--sanitized]\n";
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
    else if (a == "--sanitized") o.sanitized = true;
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
    for (int k = 0; k < structural; ++k) structural_change(doc, what);
    std::string text = doc.dump(chance(0.5) ? 2 : -1);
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
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: its own process group (the time limit kills it with every thread and child),
  // stdin closed, outputs to files, limits on memory, CPU time and file size.
  setpgid(0, 0);
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(r.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = open(r.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || err < 0) _exit(125);
  dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  const rlim_t mem = static_cast<rlim_t>(o.memory_mb) << 20;
  if (!o.sanitized) {
    const rlimit as{mem, mem};
    setrlimit(RLIMIT_AS, &as);
  }
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(o.timeout_s)) * 4 + 1;  // threads add up: wall time decides
  const rlimit c{cpu, cpu};
  setrlimit(RLIMIT_CPU, &c);
  const rlimit f{rlim_t(256) << 20, rlim_t(256) << 20};
  setrlimit(RLIMIT_FSIZE, &f);
  execv(argv[0], argv.data());
  _exit(127);
}

Outcome judge(const Run& r, int status, bool timed_out, double timeout_s) {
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
  if (timed_out) {
    o.failed = true;
    o.why = "exceeded the time limit of " + std::to_string(timeout_s) + " s";
    return o;
  }
  if (WIFSIGNALED(status)) {
    o.failed = true;
    o.why = std::string("killed by signal ") + strsignal(WTERMSIG(status));
    return o;
  }
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (o.exit_code < 0 || o.exit_code > 2) {
    o.failed = true;
    o.why = "exit code " + std::to_string(o.exit_code) + " (documented: 0, 1, 2)";
  } else if (err.find("bad_alloc") != std::string::npos) {
    o.failed = true;
    o.why = "ran out of the memory limit (std::bad_alloc)";
  }
  return o;
}

struct Tally {
  long configs = 0, runs = 0, failures = 0;
  double cpu_s = 0;  // user + system time of the runs
  std::map<int, long> exits;
};

double cpu_seconds(const rusage& ru) {
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  const auto t0 = Clock::now();
  std::vector<fs::path> examples;
  for (const auto& e : fs::directory_iterator(o.examples))
    if (e.path().extension() == ".json") examples.push_back(e.path());
  std::sort(examples.begin(), examples.end());
  if (examples.empty()) usage("no *.json in " + o.examples);
  const long per_example =
      o.per_example > 0 ? o.per_example : (o.total + static_cast<long>(examples.size()) - 1) / static_cast<long>(examples.size());

  fs::remove_all(o.work);
  fs::create_directories(fs::path(o.work) / "failures");
  const std::string exe = fs::absolute(o.exe).string();
  Options opt = o;
  opt.exe = exe;
  // Sanitizer reports must not be lost or turned into exit codes that look documented;
  // leaks are not what this test looks for. No plots: gnuplot is not under test.
  setenv("ASAN_OPTIONS", ("detect_leaks=0:exitcode=86:hard_rss_limit_mb=" + std::to_string(o.memory_mb)).c_str(), 1);
  setenv("UBSAN_OPTIONS", "print_stacktrace=1:exitcode=87:halt_on_error=1", 1);
  setenv("VOIDSPAN_GNUPLOT", "/nonexistent/gnuplot", 1);

  const auto t_generate = Clock::now();
  std::vector<Run> queue;
  std::map<std::string, Tally> tally;
  for (std::size_t ei = 0; ei < examples.size(); ++ei) {
    const fs::path& ex = examples[ei];
    std::ifstream in(ex);
    Json doc = Json::parse(in);
    absolutise_paths(doc, fs::absolute(ex).parent_path());
    const bool scene = doc.value("kind", "") == "scene";
    const std::string stem = ex.stem().string();
    // One stream per example, so that adding an example changes no other's mutants.
    Mutator m(o.seed * 0x9E3779B97F4A7C15ull + std::hash<std::string>{}(stem), fs::absolute(ex).string());
    for (long i = 0; i < per_example; ++i) {
      std::vector<std::string> what;
      const std::string text = m.mutate(doc, what);
      const std::string base = (fs::path(o.work) / (stem + "_" + std::to_string(i))).string();
      std::ofstream(base + ".json", std::ios::binary) << text;
      std::string label;
      for (const auto& w : what) label += (label.empty() ? "" : "; ") + w;
      ++tally[stem].configs;
      Run check{stem, base + ".json", label, {"check", base + ".json"}, "", -1, {}, base + ".check.out", base + ".check.err"};
      Run cmd{stem, base + ".json", label, {}, "", -1, {}, base + ".cmd.out", base + ".cmd.err"};
      if (scene) {
        cmd.out_dir = base + "_out";
        cmd.args = {"simulate", base + ".json", "--steps", "5", "--out", cmd.out_dir};
      } else {
        cmd.args = {"design", base + ".json", "--json"};
      }
      queue.push_back(std::move(check));
      queue.push_back(std::move(cmd));
    }
  }

  std::cout << "generated in " << std::chrono::duration<double>(Clock::now() - t_generate).count() << " s\n";
  // Run the queue, opt.jobs at a time. A config file is removed when both its runs
  // passed; a failing one is copied to WORK/failures with what happened.
  std::map<std::string, int> pending;  // config -> runs not finished
  std::map<std::string, bool> config_failed;
  for (const Run& r : queue) ++pending[r.config];
  std::vector<Run*> running;
  std::size_t next = 0;
  long failures = 0;
  std::ofstream report((fs::path(o.work) / "failures" / "report.txt").string());
  auto finish = [&](Run& r, int status, bool timed_out, const rusage& ru) {
    const Outcome out = judge(r, status, timed_out, opt.timeout_s);
    Tally& t = tally[r.example];
    ++t.runs;
    t.cpu_s += cpu_seconds(ru);
    if (!out.failed) ++t.exits[out.exit_code];
    if (out.failed) {
      ++t.failures;
      ++failures;
      config_failed[r.config] = true;
      std::string cmdline = "voidspan";
      for (const auto& a : r.args) cmdline += " " + a;
      const std::string err = read_head(r.stderr_path, 4000);
      std::ostringstream msg;
      msg << "FAIL " << r.example << ": " << out.why << "\n  mutations: " << r.label << "\n  command: " << cmdline
          << "\n  stderr: " << err.substr(0, 600) << "\n";
      std::cerr << msg.str();
      report << msg.str() << "\n";
      fs::copy_file(r.config, fs::path(o.work) / "failures" / fs::path(r.config).filename(),
                    fs::copy_options::overwrite_existing);
      fs::copy_file(r.stderr_path, fs::path(o.work) / "failures" / fs::path(r.stderr_path).filename(),
                    fs::copy_options::overwrite_existing);
    }
    std::error_code ec;
    fs::remove(r.stdout_path, ec);
    fs::remove(r.stderr_path, ec);
    if (!r.out_dir.empty()) fs::remove_all(r.out_dir, ec);
    if (--pending[r.config] == 0) fs::remove(r.config, ec);
  };
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && running.size() < static_cast<std::size_t>(opt.jobs)) {
      Run& r = queue[next++];
      r.start = Clock::now();
      r.pid = spawn(opt, r);
      if (r.pid < 0) {
        std::perror("fork");
        return 1;
      }
      running.push_back(&r);
    }
    int status = 0;
    rusage ru{};
    const pid_t done = wait4(-1, &status, WNOHANG, &ru);
    if (done > 0) {
      auto it = std::find_if(running.begin(), running.end(), [&](Run* r) { return r->pid == done; });
      if (it != running.end()) {
        killpg(done, SIGKILL);  // threads or children it may have left
        finish(**it, status, false, ru);
        running.erase(it);
      }
      continue;
    }
    for (auto it = running.begin(); it != running.end();) {
      if (std::chrono::duration<double>(Clock::now() - (*it)->start).count() > opt.timeout_s) {
        killpg((*it)->pid, SIGKILL);
        wait4((*it)->pid, &status, 0, &ru);
        finish(**it, status, true, ru);
        it = running.erase(it);
      } else {
        ++it;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  long configs = 0, runs = 0;
  std::cout << "malformed configs: seed " << o.seed << ", " << per_example << " per example, limits "
            << o.timeout_s << " s and " << o.memory_mb << " MiB per run" << (o.sanitized ? " (RSS, sanitized build)" : "")
            << "\n";
  for (const auto& [stem, t] : tally) {
    configs += t.configs;
    runs += t.runs;
    std::cout << "  " << stem << ": " << t.configs << " configs, " << t.runs << " runs, exits";
    for (const auto& [code, n] : t.exits) std::cout << " " << code << ":" << n;
    std::cout << ", failures " << t.failures << ", " << t.cpu_s << " s CPU\n";
  }
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cout << configs << " configs, " << runs << " runs, " << failures << " failures in " << secs << " s\n";
  if (failures) std::cout << "failing configs and their stderr: " << (fs::path(o.work) / "failures").string() << "\n";
  return failures ? 1 : 0;
}
