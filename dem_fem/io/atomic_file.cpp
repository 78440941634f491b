#include "dem_fem/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace voidspan::dem::io {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp + " (check the output directory)");
    fill(out);
    out.flush();
    if (!out) throw std::runtime_error("writing " + tmp + " failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

}  // namespace voidspan::dem::io
