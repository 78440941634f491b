#include "dem_fem/sheet/sheet_mesh_io.h"

#include <charconv>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

namespace {

/// Reads significant lines (comments and blanks dropped) and splits them into words.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  /// False at the end of the input.
  bool next(std::vector<std::string>& words) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      std::istringstream s(line);
      words.clear();
      for (std::string w; s >> w;) words.push_back(w);
      if (!words.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& rule) const {
    throw SheetError(source_ + " line " + std::to_string(line_no_), rule);
  }
  [[noreturn]] void fail_at_end(const std::string& rule) const { throw SheetError(source_ + " at end of file", rule); }

 private:
  std::istream& in_;
  std::string source_;
  long line_no_ = 0;
};

/// The whole word must be a number (from_chars, locale-free; a leading '+' allowed).
template <class T>
bool parse(const std::string& w, T& v) {
  const char* b = w.data() + (w.size() > 1 && w[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(b, w.data() + w.size(), v);
  return r.ec == std::errc() && r.ptr == w.data() + w.size();
}

std::size_t section(LineReader& r, const std::string& keyword) {
  std::vector<std::string> w;
  if (!r.next(w)) r.fail_at_end("expected '" + keyword + " <count>'");
  long long n = -1;
  if (w.size() != 2 || w[0] != keyword || !parse(w[1], n) || n < 0)
    r.fail("expected '" + keyword + " <count>' (count >= 0)");
  return static_cast<std::size_t>(n);
}

}  // namespace

SheetMesh read_sheet_mesh(std::istream& in, const std::string& source) {
  LineReader r(in, source);
  SheetMesh m;
  std::vector<std::string> w;
  const std::size_t nn = section(r, "nodes");
  m.nodes.reserve(nn);
  for (std::size_t i = 0; i < nn; ++i) {
    if (!r.next(w)) r.fail_at_end("expected " + std::to_string(nn) + " nodes, found " + std::to_string(i));
    SheetVec3 x{};
    if (w.size() != 3 || !parse(w[0], x[0]) || !parse(w[1], x[1]) || !parse(w[2], x[2]))
      r.fail("node " + std::to_string(i) + ": expected 3 numbers 'x y z'");
    m.nodes.push_back(x);
  }
  const std::size_t nt = section(r, "triangles");
  m.triangles.reserve(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!r.next(w)) r.fail_at_end("expected " + std::to_string(nt) + " triangles, found " + std::to_string(t));
    std::array<std::int32_t, 3> tr{};
    if (w.size() != 3 || !parse(w[0], tr[0]) || !parse(w[1], tr[1]) || !parse(w[2], tr[2]))
      r.fail("triangle " + std::to_string(t) + ": expected 3 integer node indices 'i j k'");
    m.triangles.push_back(tr);
  }
  if (r.next(w)) r.fail("unexpected content after the last triangle");
  return m;
}

SheetMesh read_sheet_mesh_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SheetError("mesh file '" + path + "'", "cannot be opened");
  return read_sheet_mesh(f, "mesh file '" + path + "'");
}

void write_sheet_mesh(std::ostream& out, const SheetMesh& mesh) {
  out << "# voidspan sheet mesh v1\nnodes " << mesh.nodes.size() << '\n';
  const auto old = out.precision(std::numeric_limits<double>::max_digits10);
  for (const SheetVec3& x : mesh.nodes) out << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
  out << "triangles " << mesh.triangles.size() << '\n';
  for (const auto& t : mesh.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out.precision(old);
}

}  // namespace voidspan::dem
