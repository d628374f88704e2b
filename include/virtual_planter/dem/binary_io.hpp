// Versioned, checksummed binary files of the DEM (checkpoints, soil beds). Layout:
//   8-byte magic | uint32 version | uint32 0 | uint64 payload size | payload | uint64 FNV-1a
// (Fowler-Noll-Vo 1a, 64 bit, over the payload). Values are stored in the machine's byte order
// (x86-64: little endian); vectors as a uint64 count and their elements' bytes.
// BinaryReader refuses a file that is missing, of another kind (magic), of another version,
// truncated or longer than its header says, or whose checksum does not match, with a DemError
// naming the file and the reason; reads past the end of the payload are errors, not garbage.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "virtual_planter/dem/dem_error.hpp"

namespace vp::dem {

// Types stored as raw bytes: plain values and fixed-size Eigen objects (bitwise copyable,
// though Eigen declares its own copy constructors).
template <typename T>
constexpr bool kRaw = std::is_trivially_destructible_v<T>&& std::is_standard_layout_v<T>;

// 64-bit FNV-1a hash of n bytes (the files' checksum; also a cache key).
std::uint64_t fnv1a(const char* p, std::size_t n);

class BinaryWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(kRaw<T>);
    data_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void put_vector(const std::vector<T>& v) {
    static_assert(kRaw<T>);
    put<std::uint64_t>(v.size());
    data_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    data_.append(s);
  }
  const std::string& bytes() const { return data_; }
  // Writes magic, version, payload and checksum to `path` atomically: a temporary file
  // ("<path>.tmp.<pid>", so that processes saving one path at once never share it), fsync,
  // rename, fsync of the folder, so a kill or crash at any moment leaves the previous file or
  // the whole new one, never a half file under the real name.
  void save(const std::string& path, const char (&magic)[9], std::uint32_t version) const;

 private:
  std::string data_;
};

class BinaryReader {
 public:
  // Reads and checks the whole file (see the header comment); `what` names the kind of file in
  // messages ("checkpoint", "bed file").
  BinaryReader(const std::string& path, const char (&magic)[9], std::uint32_t version,
               const std::string& what);

  template <typename T>
  T get() {
    static_assert(kRaw<T>);
    T v;
    std::memcpy(static_cast<void*>(&v), take(sizeof(T)), sizeof(T));
    return v;
  }
  template <typename T>
  std::vector<T> get_vector() {
    static_assert(kRaw<T>);
    const auto n = get<std::uint64_t>();
    if (n > (data_.size() - pos_) / (sizeof(T) > 0 ? sizeof(T) : 1))
      fail("a list is longer than the file");
    std::vector<T> v(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > data_.size() - pos_) fail("a name is longer than the file");
    return std::string(take(n), n);
  }
  // Throws unless the whole payload was read.
  void finish() const;
  [[noreturn]] void fail(const std::string& why) const;

 private:
  const char* take(std::size_t n);
  std::string path_, what_, data_;
  std::size_t pos_ = 0;
};

}  // namespace vp::dem
