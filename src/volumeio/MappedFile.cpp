#include "volumeio/MappedFile.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>

#include "base/Error.h"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define VOXSURF_HAVE_MMAP 1
#endif

namespace voxsurf::detail {

MappedFile::MappedFile(const std::filesystem::path& file, std::string_view kind) {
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
#ifdef VOXSURF_HAVE_MMAP
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0) {
    throw InputError(file.string() + ": cannot open the file for reading (" + std::strerror(errno) +
                     "); check its permissions");
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
    flags |= MAP_POPULATE;  // one bulk fault-in instead of one trap per page
#endif
    void* p = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, flags, fd, 0);
    if (p != MAP_FAILED) {
      m_map = p;
      m_mapSize = std::size_t(st.st_size);
      m_bytes = std::string_view(static_cast<const char*>(p), m_mapSize);
    }
  }
  ::close(fd);
  if (m_map) return;
#endif
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file.string() + ": cannot open the file for reading (" + std::strerror(errno) +
                     "); check its permissions");
  }
  m_copy.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad())
    throw InputError(file.string() + ": read error after " + std::to_string(m_copy.size()) + " bytes");
  m_bytes = m_copy;
}

MappedFile::~MappedFile() {
#ifdef VOXSURF_HAVE_MMAP
  if (m_map) ::munmap(m_map, m_mapSize);
#endif
}

void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace voxsurf::detail
