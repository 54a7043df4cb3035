// Stimulus videos: MuJoCo's offscreen renderer -> raw RGB frames -> an ffmpeg child process on a
// pipe -> H.264 MP4 (yuv420p, faststart: plays in every browser and study platform). See study_video.hpp.
#include "study_video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "mujoco_assets.hpp"
#include "pamor/motion/resample.hpp"
#include "pamor/mujoco/offscreen_renderer.hpp"
#include "pamor/util/error.hpp"

extern char** environ;

namespace pamor::cli::study {
namespace {

/// The first executable `ffmpeg` on PATH, or "".
std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string exe = (dir.empty() ? "." : dir) + "/ffmpeg";
    struct stat st {};
    if (stat(exe.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(exe.c_str(), X_OK) == 0) return exe;
  }
  return "";
}

std::string tail_of(const std::string& file, std::size_t max_chars) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.size() > max_chars ? "..." + text.substr(text.size() - max_chars) : text;
}

}  // namespace

std::string video_unavailable() {
  return find_ffmpeg().empty() ? "ffmpeg is not on PATH (Debian: apt-get install ffmpeg)" : "";
}

struct VideoRenderer::Impl {
  VideoSpec spec;
  std::string ffmpeg;
  mujoco::OffscreenRenderer renderer;
  Impl(const VideoSpec& s, std::string exe) : spec(s), ffmpeg(std::move(exe)), renderer(default_g1_scene(), s.width, s.height) {}
};

VideoRenderer::VideoRenderer(const VideoSpec& spec) {
  if (spec.width % 2 || spec.height % 2 || spec.width < 16 || spec.height < 16)
    throw Error("study make: the video size must be even and at least 16x16");
  const std::string exe = find_ffmpeg();
  if (exe.empty()) throw Error("study make: " + video_unavailable());
  impl_ = std::make_unique<Impl>(spec, exe);
}

VideoRenderer::~VideoRenderer() = default;

void VideoRenderer::write(const Motion& clip, const std::string& path) {
  const VideoSpec& spec = impl_->spec;
  const Motion m = resample(clip, spec.fps);
  if (m.frames.empty()) throw Error(path + ": the clip has no frames");
  const std::string log = path + ".ffmpeg.log";
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", spec.width, spec.height);
  std::snprintf(rate, sizeof rate, "%.6g", spec.fps);
  // Raw frames in, H.264 out; -crf 18 is visually lossless for this kind of picture, -g one key
  // frame a second so that a study page can seek.
  std::vector<std::string> args = {impl_->ffmpeg, "-hide_banner", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
                                   "-s", size, "-r", rate, "-i", "pipe:0", "-an", "-c:v", "libx264", "-preset", "medium",
                                   "-crf", "18", "-g", std::to_string(int(spec.fps)), "-pix_fmt", "yuv420p",
                                   "-movflags", "+faststart", "-f", "mp4", "-y", path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw Error(path + ": cannot make a pipe to ffmpeg (" + std::strerror(errno) + ")");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    throw Error(path + ": cannot start " + impl_->ffmpeg + " (" + std::strerror(spawned) + ")");
  }
  // A dead ffmpeg must come back as EPIPE from write(), not kill this process.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  bool pipe_ok = true;
  mujoco::CameraView view;
  view.distance = 3.2;
  for (const Pose& p : m.frames) {
    view.lookat = {p.root_pos.x(), p.root_pos.y(), 0.65};  // the pelvis over the ground, at standing height
    const mujoco::Image img = impl_->renderer.render(p, view);
    const std::uint8_t* data = img.rgb.data();
    std::size_t left = img.rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(fds[1], data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        pipe_ok = false;
        break;
      }
      data += n, left -= std::size_t(n);
    }
    if (!pipe_ok) break;
  }
  close(fds[1]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  sigaction(SIGPIPE, &old, nullptr);
  const bool ok = pipe_ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string why = ok ? "" : tail_of(log, 400);
  std::remove(log.c_str());
  if (!ok) {
    std::remove(path.c_str());
    throw Error(path + ": ffmpeg failed" + (why.empty() ? std::string() : ": " + why));
  }
}

}  // namespace pamor::cli::study
