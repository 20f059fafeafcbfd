#include "base/FileBytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <system_error>

#include "base/Error.h"
#include "base/HugePages.h"

namespace voxsurf {

namespace {
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void failRead(const std::filesystem::path& file, std::size_t done) {
  throw InputError(file.string() + ": read error after " + std::to_string(done) + " bytes (" +
                   std::strerror(errno) + ")");
}
}  // namespace

FileBytes::FileBytes(const std::filesystem::path& file, std::string_view kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(file.string() + ": cannot access the file (" + ec.message() +
                     "); check the path and permissions");
  if (!fs::exists(status))
    throw InputError(file.string() + ": file not found; check the path and the working directory");
  if (fs::is_directory(status))
    throw InputError(file.string() + ": is a directory, not " + std::string(kind) + "; give the path of " +
                     std::string(kind));
  const Fd in{::open(file.c_str(), O_RDONLY | O_CLOEXEC)};
  if (in.fd < 0)
    throw InputError(file.string() + ": cannot open the file for reading (" + std::strerror(errno) +
                     "); check its permissions");
  struct stat st {};
  if (::fstat(in.fd, &st) != 0) failRead(file, 0);
  // Regular files are read in one sized pass; anything else (a pipe, /dev/stdin) grows a buffer.
  std::size_t capacity = S_ISREG(st.st_mode) && st.st_size > 0 ? std::size_t(st.st_size) : 0;
  const bool sized = capacity > 0;
  if (!sized) capacity = 1 << 16;
  m_data.reset(new char[capacity]);
  adviseHugePages(m_data.get(), capacity);
  for (;;) {
    if (m_size == capacity) {
      if (sized) break;  // the size fstat gave; bytes appended since are not this file's
      std::unique_ptr<char[]> bigger(new char[2 * capacity]);
      std::memcpy(bigger.get(), m_data.get(), m_size);
      m_data = std::move(bigger);
      capacity *= 2;
    }
    const ssize_t n = ::read(in.fd, m_data.get() + m_size, capacity - m_size);
    if (n < 0) {
      if (errno == EINTR) continue;
      failRead(file, m_size);
    }
    if (n == 0) break;  // end of file (earlier than fstat said if it was truncated meanwhile)
    m_size += std::size_t(n);
  }
}

}  // namespace voxsurf
