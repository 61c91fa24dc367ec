#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace sulci {

void write_file_atomically(const std::string& path, std::string_view bytes) {
  // NAME.tmp.PID beside the target; a name too long for that suffix (the
  // limit is 255 bytes) gets a short temporary named by the PID alone.
  const std::size_t slash = path.rfind('/');
  const std::string name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  const std::string suffix = ".tmp." + std::to_string(getpid());
  const std::string tmp = name.size() + suffix.size() <= 255
                              ? path + suffix
                              : path.substr(0, path.size() - name.size()) + ".sulci" + suffix;
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw OutputError("cannot write \"" + path + "\": " + what + ": " + reason);
  };
  // Output goes to regular files or new paths only: a FIFO, a device, a
  // folder or a link given as the output is refused, never replaced.
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode)                          ? "a folder"
                       : S_ISLNK(st.st_mode)                        ? "a symbolic link"
                       : S_ISFIFO(st.st_mode)                       ? "a FIFO"
                       : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                                                                    : "a special file";
    throw OutputError("cannot write \"" + path + "\": it is " + kind +
                      "; output goes only to regular files or new paths");
  }
  // A fresh temporary of our own: never one planted there, nor through a link.
  ::unlink(tmp.c_str());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write");
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    ::close(fd);
    fail("fsync");
  }
  if (::close(fd) != 0) fail("close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
}

void check_replaceable(const std::string& path, std::string_view signature,
                       const std::string& kind) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  std::ifstream in(path, std::ios::binary);
  std::string head(signature.size(), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  if (!in || head != signature)
    throw OutputError("\"" + path + "\" exists and is not " + kind +
                      "; it is not replaced (remove it, or write elsewhere)");
}

bool read_whole_file(const std::string& path, std::string* bytes) {
  // Regular files only: a FIFO or a device would block or never end.
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return false;
  *bytes = text.str();
  return true;
}

}  // namespace sulci
