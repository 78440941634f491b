#include "dem_fem/io/vtu_grid.h"

#include <charconv>

#include "dem_fem/io/atomic_file.h"

namespace voidspan::dem::io::vtu {

void put(std::ostream& os, double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  os.write(buf, res.ptr - buf);
}
void put(std::ostream& os, std::int64_t v) { os << v; }

namespace {

void put_array(std::ostream& os, const Array& a, std::size_t tuples) {
  os << "        <DataArray type=\"" << a.type << "\"";
  if (!a.name.empty()) os << " Name=\"" << a.name << "\"";
  os << " NumberOfComponents=\"" << a.components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < tuples; ++i) {
    for (int c = 0; c < a.components; ++c) {
      os << (c ? " " : "");
      a.value(os, i, c);
    }
    os << '\n';
  }
  os << "        </DataArray>\n";
}

}  // namespace

void write_grid(const std::string& path, const Grid& g) {
  write_file_atomically(path, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
       << "    <Piece NumberOfPoints=\"" << g.points << "\" NumberOfCells=\"" << g.cell_sizes.size()
       << "\">\n";
    os << "      <PointData>\n";
    for (const auto& a : g.point_data) put_array(os, a, g.points);
    os << "      </PointData>\n      <CellData>\n";
    for (const auto& a : g.cell_data) put_array(os, a, g.cell_sizes.size());
    os << "      </CellData>\n      <Points>\n";
    put_array(os, {"", "Float64", 3, [&](std::ostream& o, std::size_t i, int c) { put(o, g.point(i)[c]); }},
              g.points);
    os << "      </Points>\n      <Cells>\n";
    std::vector<std::int64_t> offsets(g.cell_sizes.size());
    std::int64_t end = 0;
    for (std::size_t i = 0; i < offsets.size(); ++i) offsets[i] = end += g.cell_sizes[i];
    put_array(os, {"connectivity", "Int64", 1,
                   [&](std::ostream& o, std::size_t i, int) {
                     put(o, g.connectivity.empty() ? static_cast<std::int64_t>(i) : g.connectivity[i]);
                   }},
              static_cast<std::size_t>(end));
    put_array(os, {"offsets", "Int64", 1, [&](std::ostream& o, std::size_t i, int) { put(o, offsets[i]); }},
              offsets.size());
    put_array(os, {"types", "UInt8", 1,
                   [&](std::ostream& o, std::size_t, int) { put(o, static_cast<std::int64_t>(g.cell_type)); }},
              offsets.size());
    os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  });
}

}  // namespace voidspan::dem::io::vtu
