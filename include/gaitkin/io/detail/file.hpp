/// @file io/detail/file.hpp
/// File plumbing shared by every reader and writer: whole-file reads with a size check, and
/// atomic output (write to a temporary name beside the target, rename on success), so a
/// failed write never leaves a half-written file or destroys the one that was there.
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"

namespace gaitkin::io::detail {

/// Reads a whole file into `bytes` (resized to the file's size; a buffer reused across calls
/// keeps its capacity, so reading many files does not fault in fresh pages each time); throws
/// IoError if it cannot be opened or read, or if it is larger than `max_bytes`.
inline void read_file_bytes(const std::string& path, std::vector<std::uint8_t>& bytes,
                            std::uint64_t max_bytes = (1ull << 32)) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw IoError(path, std::string("cannot open for reading: ") + std::strerror(errno));
  bytes.clear();
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    if (size < 0) {
      std::fclose(f);
      throw IoError(path, "cannot determine the file size");
    }
    if (static_cast<std::uint64_t>(size) > max_bytes) {
      std::fclose(f);
      throw IoError(path, "file is larger than " + std::to_string(max_bytes) + " bytes");
    }
    std::rewind(f);
    bytes.resize(static_cast<std::size_t>(size));
    const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), f);
    if (got != bytes.size()) {
      std::fclose(f);
      throw IoError(path, "short read");
    }
  }
  std::fclose(f);
}

/// Reads a whole file into memory; throws IoError if it cannot be opened or read, or if it is
/// larger than `max_bytes` (default 4 GiB).
inline std::vector<std::uint8_t> read_file_bytes(const std::string& path,
                                                 std::uint64_t max_bytes = (1ull << 32)) {
  std::vector<std::uint8_t> bytes;
  read_file_bytes(path, bytes, max_bytes);
  return bytes;
}

/// Reads a whole text file.
inline std::string read_file_text(const std::string& path) {
  const auto b = read_file_bytes(path);
  return std::string(b.begin(), b.end());
}

/// Output written to `<target>.tmp-XXXXXX` and renamed onto `target` by commit(). If the
/// object is destroyed without commit() (an exception on the way), the temporary is removed
/// and the target is left as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::string target) : target_(std::move(target)) {
    std::random_device rd;
    std::ostringstream name;
    name << target_ << ".tmp-" << std::hex << (rd() & 0xffffffu);
    temp_ = name.str();
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_)
      throw IoError(target_, std::string("cannot open for writing: ") + std::strerror(errno));
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::remove(temp_.c_str());
    }
  }
  /// The stream to write to.
  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames the temporary onto the target; throws IoError on failure.
  void commit() {
    out_.flush();
    const bool ok = static_cast<bool>(out_);
    out_.close();
    if (!ok || out_.fail()) throw IoError(target_, "write failed (disk full?)");
    if (std::rename(temp_.c_str(), target_.c_str()) != 0)
      throw IoError(target_,
                    std::string("cannot rename the temporary file: ") + std::strerror(errno));
    committed_ = true;
  }

 private:
  std::string target_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace gaitkin::io::detail
