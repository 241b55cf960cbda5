// Input files are read only when they are regular files of a bounded size: a device (/dev/zero)
// or a runaway file would otherwise be read until memory runs out.
#pragma once
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace wri {

/// Throws std::runtime_error naming `what` and the path unless it is a regular file of at most
/// maxBytes; returns its size.
inline std::uintmax_t checkInputFile(const std::string& path, const std::string& what,
                                     std::uintmax_t maxBytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw std::runtime_error("cannot open " + what + " '" + path + "'");
  if (!std::filesystem::is_regular_file(status))
    throw std::runtime_error(what + " '" + path + "' is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error("cannot read the size of " + what + " '" + path + "'");
  if (size > maxBytes)
    throw std::runtime_error(what + " '" + path + "' is " + std::to_string(size) +
                             " bytes, more than the " + std::to_string(maxBytes) + " accepted");
  return size;
}

/// Limits of the text inputs (a profile of 10^5 points is ~3 MB; a 3000-step Path ~50 kB).
constexpr std::uintmax_t kMaxTextInputBytes = 256ull << 20;
/// Sample files grow by 3.5 kB per sample: 4 GiB is over a million samples.
constexpr std::uintmax_t kMaxSampleFileBytes = 4ull << 30;

}  // namespace wri
