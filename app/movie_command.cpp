#include "app/movie_command.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "common/atomic_file.h"

namespace sulci {

namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

}  // namespace

int movie_command(const std::string& run_dir, const std::string& out, int fps) {
  const std::string first = run_dir + "/frames/frame_000000.png";
  if (!std::filesystem::exists(first)) {
    std::fprintf(stderr, "sulci movie: %s not found; make frames with sulci run ... --frames N\n",
                 first.c_str());
    return 2;
  }
  if (fps < 1 || fps > 240) {
    std::fprintf(stderr, "sulci movie: --fps = %d is invalid: allowed 1 to 240\n", fps);
    return 2;
  }
  // The video goes to a new path or over an earlier video: never over a
  // run's files, a link, a FIFO or a device, nor read by ffmpeg as an option.
  {
    struct stat st;
    if (::lstat(out.c_str(), &st) == 0) {
      std::string head;
      const bool video = S_ISREG(st.st_mode) && read_whole_file(out, &head) && head.size() > 8 &&
                         head.compare(4, 4, "ftyp") == 0;
      if (!video) {
        std::fprintf(stderr,
                     "sulci movie: \"%s\" exists and is not an MP4 video; it is not replaced "
                     "(remove it, or write elsewhere)\n",
                     out.c_str());
        return 4;
      }
    }
  }
  if (!on_path("ffmpeg")) {
    std::fprintf(stderr,
                 "sulci movie: ffmpeg is not installed; install it with\n"
                 "  sudo apt-get install -y ffmpeg\n"
                 "and run this again (the frames are in %s/frames/)\n",
                 run_dir.c_str());
    return 2;
  }
  const std::string pattern = run_dir + "/frames/frame_%06d.png", rate = std::to_string(fps);
  std::vector<std::string> args = {
      "ffmpeg",   "-loglevel", "error", "-y",      "-framerate",
      rate,       "-i",        pattern, "-vf",     "pad=ceil(iw/2)*2:ceil(ih/2)*2",
      "-pix_fmt", "yuv420p",   "-c:v",  "libx264", out.rfind('-', 0) == 0 ? "./" + out : out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execvp("ffmpeg", argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "sulci movie: ffmpeg failed to encode %s\n", out.c_str());
    return 4;
  }
  std::fprintf(stderr, "sulci movie: wrote %s\n", out.c_str());
  return 0;
}

}  // namespace sulci
