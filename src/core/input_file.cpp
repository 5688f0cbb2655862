#include "core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/parse_error.hpp"

namespace facsrig::core {

namespace {

const char* kindOf(mode_t m) {
  if (S_ISDIR(m)) return "Is a directory";
  if (S_ISFIFO(m)) return "Is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(m)) return "Is a socket, not a regular file";
  if (S_ISCHR(m)) return "Is a character device, not a regular file";
  if (S_ISBLK(m)) return "Is a block device, not a regular file";
  return "Not a regular file";
}

}  // namespace

std::optional<std::string> readInputFile(const std::string& path, std::uint64_t maxBytes, std::string_view what,
                                         std::string* error) {
  const std::string name = printable(path, 400);
  auto fail = [&](const std::string& reason) {
    if (error) *error = name + ": " + reason;
    return std::nullopt;
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type check follows.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return fail(std::string("cannot open file: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail(std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return fail(std::string("cannot open file: ") + kindOf(st.st_mode));
  if (std::uint64_t(st.st_size) > maxBytes)
    return fail("file too large: " + std::to_string(st.st_size) + " bytes, the limit for " + std::string(what) + " is " +
                std::to_string(maxBytes));
  std::string text(std::size_t(st.st_size), '\0');
  std::size_t got = 0;
  // The file may change while read: stop at the size seen, refuse what grows past the limit.
  for (;;) {
    if (got == text.size()) {
      if (text.size() > maxBytes) break;
      text.resize(std::size_t(std::min<std::uint64_t>(maxBytes + 1, text.size() + 65536)));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) break;
    got += std::size_t(n);
  }
  if (got > maxBytes)
    return fail("file too large: it grew past the limit for " + std::string(what) + " (" + std::to_string(maxBytes) +
                " bytes) while being read");
  text.resize(got);
  return text;
}

}  // namespace facsrig::core
