#include "virtual_planter/dem/binary_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vp::dem {

namespace {

constexpr std::size_t kHeader = 8 + 4 + 4 + 8;

// fsync(2) of a file or folder: its data (a folder: its entries) on the disk. False on failure.
bool sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 1099511628211ULL;
  }
  return h;
}

void BinaryWriter::save(const std::string& path, const char (&magic)[9],
                        std::uint32_t version) const {
  // A temporary of this process's own: the runs of a sweep that fill one bed cache at once
  // each write and rename their own (the same bytes), never into one another's.
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw DemError(path + ": cannot open for writing");
    const std::uint32_t zero = 0;
    const std::uint64_t size = data_.size(), sum = fnv1a(data_.data(), data_.size());
    out.write(magic, 8);
    out.write(reinterpret_cast<const char*>(&version), 4);
    out.write(reinterpret_cast<const char*>(&zero), 4);
    out.write(reinterpret_cast<const char*>(&size), 8);
    out.write(data_.data(), std::streamsize(data_.size()));
    out.write(reinterpret_cast<const char*>(&sum), 8);
    if (!out.flush()) {
      std::remove(tmp.c_str());
      throw DemError(path + ": writing failed (disk full?)");
    }
  }
  // On the disk before the rename, and the rename itself after it: a crash or power cut at any
  // moment leaves either the previous file or the whole new one under `path`.
  if (!sync_path(tmp)) {
    std::remove(tmp.c_str());
    throw DemError(path + ": cannot flush the file to the disk");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw DemError(path + ": cannot replace the file");
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  sync_path(dir.empty() ? std::string(".") : dir.string());
}

BinaryReader::BinaryReader(const std::string& path, const char (&magic)[9], std::uint32_t version,
                           const std::string& what)
    : path_(path), what_(what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DemError(path + ": cannot open the " + what + " (missing or unreadable)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string file = buffer.str();
  if (file.size() < kHeader || file.compare(0, 8, magic, 8) != 0)
    throw DemError(path + ": not a virtual_planter " + what + " (wrong file type)");
  std::uint32_t v = 0;
  std::uint64_t size = 0, sum = 0;
  std::memcpy(&v, file.data() + 8, 4);
  std::memcpy(&size, file.data() + 16, 8);
  if (v != version)
    throw DemError(path + ": " + what + " format version " + std::to_string(v) +
                   ", this program reads version " + std::to_string(version));
  if (file.size() < kHeader + 8 || size != file.size() - kHeader - 8)
    throw DemError(path + ": " + what + " is truncated or has trailing bytes (" +
                   std::to_string(file.size()) + " bytes, header announces " +
                   std::to_string(size + kHeader + 8) + ")");
  data_ = file.substr(kHeader, size);
  std::memcpy(&sum, file.data() + kHeader + size, 8);
  if (sum != fnv1a(data_.data(), data_.size()))
    throw DemError(path + ": " + what + " is corrupt (checksum mismatch)");
}

const char* BinaryReader::take(std::size_t n) {
  if (n > data_.size() - pos_) fail("unexpected end of data");
  const char* p = data_.data() + pos_;
  pos_ += n;
  return p;
}

void BinaryReader::finish() const {
  if (pos_ != data_.size()) fail("unexpected data after the end");
}

void BinaryReader::fail(const std::string& why) const {
  throw DemError(path_ + ": " + what_ + " is inconsistent: " + why);
}

}  // namespace vp::dem
