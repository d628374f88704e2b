// Fuzz-target support for the binary files of dem/binary_io.hpp (checkpoints, bed files): the
// fuzz bytes become the file in one of two forms, picked by the first byte:
//   even: the remaining bytes are the whole file, which exercises BinaryReader's own checks
//         (magic, version, size, checksum);
//   odd:  the remaining bytes are the payload, framed with the magic and version of a file that
//         the current code wrote, the payload size and its FNV-1a checksum, so that the fuzzer
//         reaches the field-by-field reading, which a random checksum would stop.
// make_seeds.cpp writes its seeds in both forms.
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "virtual_planter/dem/binary_io.hpp"

namespace vp::fuzz {

// Bytes of a binary_io.hpp file: 8-byte magic, uint32 version, uint32 0, uint64 size.
constexpr std::size_t kFrameHeader = 24;
constexpr std::size_t kFrameChecksum = 8;

// The first 16 bytes (magic, version, 0) of the file at `path`.
inline std::string frame_prefix_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.substr(0, 16);
}

// The file for the fuzz bytes (see the header comment); `prefix` from frame_prefix_of().
inline std::string framed_file(const std::uint8_t* data, std::size_t size,
                               const std::string& prefix) {
  if (size == 0) return "";
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) return rest;
  const std::uint64_t n = rest.size(), sum = dem::fnv1a(rest.data(), rest.size());
  std::string file = prefix;
  file.append(reinterpret_cast<const char*>(&n), sizeof n);
  file += rest;
  file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return file;
}

}  // namespace vp::fuzz
