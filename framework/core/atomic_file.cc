#include "framework/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::core {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(fmt::format("{}: cannot open for reading: {}", path, std::strerror(errno)));
  }
  // one allocation for a regular file (a stringstream copies and regrows: 40 % of reading a
  // trace folder went there)
  std::string out;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) out.reserve(size);
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    out.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw IoError(fmt::format("{}: read failed", path));
  return out;
}

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  std::string tmp = path + ".tmp.XXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) {
    throw IoError(fmt::format("{}: cannot create a temporary file beside it: {}", path,
                              std::strerror(errno)));
  }
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      std::remove(tmp.c_str());
      throw IoError(fmt::format("{}: write failed: {}", path, std::strerror(err)));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ::fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::remove(tmp.c_str());
    throw IoError(fmt::format("{}: flush failed: {}", path, std::strerror(errno)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError(fmt::format("{}: cannot rename the temporary file into place: {}", path,
                              std::strerror(err)));
  }
}

bool WriteFileIfChanged(const std::string& path, std::string_view contents) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) &&
      std::filesystem::file_size(path, ec) == contents.size() && !ec) {
    try {
      if (ReadFile(path) == contents) return false;
    } catch (const IoError&) {
      // unreadable: write it anew (which reports what is wrong)
    }
  }
  WriteFileAtomically(path, contents);
  return true;
}

}  // namespace rpd::core
