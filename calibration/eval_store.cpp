#include "calibration/eval_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "calibration/eval_codec.h"
#include "calibration/param_space.h"

#ifndef VOIDSPAN_VERSION
#define VOIDSPAN_VERSION "unknown"
#endif

namespace voidspan::calib {
namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

void write_all(int fd, const std::string& path, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      io_error(path, "cannot write the evaluation store");
    }
    done += static_cast<std::size_t>(w);
  }
}

// A new file is durable only once its directory entry is: fsync the directory too.
void sync_directory(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd < 0) return;  // not fatal: the records themselves are fsync'ed
  ::fsync(dfd);
  ::close(dfd);
}

}  // namespace

const char* library_version() { return VOIDSPAN_VERSION; }

std::string protocol_hash(const std::string& protocol, const ParamSpace& space) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(fnv1a(protocol + "\n" + space.describe() + "\n" + library_version())));
  return buf;
}

std::string evaluation_key(const std::string& protocol_hash, const std::vector<double>& unit, std::uint64_t seed) {
  std::string key = protocol_hash + "/" + std::to_string(seed) + "/";
  for (std::size_t j = 0; j < unit.size(); ++j) {
    if (j) key += ',';
    key += std::to_string(std::llround(unit[j] * 1e9));
  }
  return key;
}

EvalStore::EvalStore() = default;

EvalStore::EvalStore(const std::string& path, StoreMode mode) : path_(path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const bool existed = std::filesystem::exists(p);
  if (mode == StoreMode::resume && existed) {
    std::ifstream in(p, std::ios::binary);
    if (!in) io_error(path, "cannot read the evaluation store");
    std::ostringstream text;
    text << in.rdbuf();
    load(text.str());
  }
  const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (mode == StoreMode::overwrite ? O_TRUNC : 0);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) io_error(path, "cannot open the evaluation store");
  if (!existed || mode == StoreMode::overwrite) sync_directory(p);
}

EvalStore::~EvalStore() {
  if (fd_ >= 0) ::close(fd_);
}

void EvalStore::load(const std::string& text) {
  std::size_t begin = 0, line_no = 0;
  while (begin < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', begin);
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(begin, complete ? nl - begin : std::string::npos);
    const std::size_t next = complete ? nl + 1 : text.size();
    std::string why;
    std::optional<StoreRecord> r = line.empty() ? std::nullopt : decode_record(line, &why);
    if (r && complete) {
      insert(std::move(*r));
    } else if (next < text.size()) {
      if (!line.empty())
        throw std::runtime_error(path_ + ":" + std::to_string(line_no) + ": damaged evaluation record (" + why +
                                 "); only the last line may be incomplete");
    } else {
      // The last line, cut by a kill during its write (or complete but without its
      // newline): drop it from the file so the next append starts a clean line. The
      // run it held, if any, is simply run again.
      warnings_.push_back(path_ + ":" + std::to_string(line_no) +
                          ": incomplete last record ignored (the run was interrupted while it was written)");
      std::filesystem::resize_file(path_, begin);
    }
    begin = next;
  }
}

void EvalStore::insert(StoreRecord record) {
  records_.push_back(std::make_unique<StoreRecord>(std::move(record)));
  by_key_.emplace(records_.back()->key, records_.back().get());
}

const StoreRecord* EvalStore::find(const std::string& key) const {
  const std::lock_guard lock(mutex_);
  const auto it = by_key_.find(key);
  return it == by_key_.end() ? nullptr : it->second;
}

void EvalStore::append(const StoreRecord& record) {
  const std::lock_guard lock(mutex_);
  if (fd_ >= 0) {
    write_all(fd_, path_, encode_record(record) + "\n");
    if (::fsync(fd_) != 0) io_error(path_, "cannot fsync the evaluation store");
  }
  insert(record);
}

std::size_t EvalStore::size() const {
  const std::lock_guard lock(mutex_);
  return records_.size();
}

std::size_t EvalStore::count_other_protocol(const std::string& protocol) const {
  const std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& r : records_) n += r->protocol != protocol;
  return n;
}

}  // namespace voidspan::calib
