#pragma once
// A file written whole or not at all: bytes go to "<path>.part", and commit() renames that onto
// `path`. A reader (ParaView polling a series, a user opening the CSV) or a run killed mid-write
// never sees a half-written snapshot. Little-endian helpers for the VTK binary blocks. Internal to
// dem/io.

#include "dem/vec3.h"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace chute::dem::io_detail {

class OutputFile {
public:
  /// Opens "<path>.part" for writing; throws InputError("output", ...) if the folder is missing
  /// or not writable.
  explicit OutputFile(std::filesystem::path path);
  ~OutputFile(); ///< removes the partial file unless commit() ran
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, std::size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }

  /// `count` arithmetic values, little endian whatever the host order.
  template <class T> void write_le(const T* data, std::size_t count) {
    static_assert(std::is_arithmetic_v<T>);
    if constexpr (std::endian::native == std::endian::little || sizeof(T) == 1) {
      write(data, count * sizeof(T));
    } else {
      std::array<unsigned char, sizeof(T)> bytes;
      for (std::size_t i = 0; i < count; ++i) {
        const auto* p = reinterpret_cast<const unsigned char*>(data + i);
        for (std::size_t b = 0; b < sizeof(T); ++b)
          bytes[b] = p[sizeof(T) - 1 - b];
        write(bytes.data(), sizeof(T));
      }
    }
  }
  template <class T> void write_le(const T& value) { write_le(&value, 1); }

  /// The first `count` vectors as 3 `count` doubles (x0 y0 z0 x1 ...).
  void write_vec3(const std::vector<Vec3>& v, std::size_t count);

  /// Bytes written so far.
  std::uint64_t written() const { return written_; }

  /// Flushes, closes and renames the partial file onto the final path.
  void commit();

private:
  std::filesystem::path path_;
  std::filesystem::path partial_;
  int partial_slot_ = -1; ///< its registration for removal on a signal (core/partial_files.h)
  std::FILE* file_ = nullptr;
  std::uint64_t written_ = 0;
};

/// `s` with the five XML special characters escaped, for attribute values and text.
std::string xml_escape(std::string_view s);

} // namespace chute::dem::io_detail
