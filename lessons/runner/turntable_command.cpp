#include "lessons/runner/turntable_command.h"

#include "lessons/runner/lesson.h"
#include "lessons/runner/lesson_render.h"
#include "renderer/data_dir.h"
#include "renderer/renderer.h"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace bumplab {

CLI::App* addTurntableCommand(CLI::App& app, TurntableOptions& o) {
  CLI::App* t = app.add_subcommand("turntable", "a seamless loop of the teapot turning (or the light circling) to a video");
  addSceneOptions(*t, o.scene);
  t->add_option("--lesson", o.lesson, "take the scene from a step of this lesson")->type_name("FILE");
  t->add_option("--step", o.step, "the step of --lesson, from 1")->check(CLI::PositiveNumber);
  t->add_option("--out", o.out, "video file: .mp4, .webm or .gif (written atomically)")->required()->type_name("FILE");
  t->add_option("--seconds", o.seconds, "length of the loop")->check(CLI::Range(0.1f, 120.0f));
  t->add_option("--fps", o.fps, "frames per second")->check(CLI::Range(1, 120));
  t->add_option_function<std::string>(
       "--orbit",
       [&o](const std::string& v) {
         if (v == "camera") o.orbit = Orbit::Camera;
         else if (v == "light") o.orbit = Orbit::Light;
         else throw CLI::ValidationError("--orbit", "use camera or light, not '" + v + "'");
       },
       "what goes round: the camera (default) or the light")
      ->type_name("camera|light");
  return t;
}

Scene turntableFrame(const Scene& base, Orbit orbit, int index, int count) {
  Scene s = base;
  const float turn = 360.0f * float(index) / float(count);
  if (orbit == Orbit::Camera) {
    s.camera.azimuthDeg += turn;
  } else {  // the light keeps its height and distance from the vertical axis through the teapot
    const glm::vec3 p = base.light.position - kTeapotCentre;
    const float a = glm::radians(turn), c = std::cos(a), si = std::sin(a);
    s.light.position = kTeapotCentre + glm::vec3(c * p.x + si * p.z, p.y, -si * p.x + c * p.z);
  }
  return s;
}

namespace {
// 'text' for /bin/sh, with any ' inside closed, escaped and reopened.
std::string shellQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

bool ffmpegAvailable() { return std::system("ffmpeg -version > /dev/null 2>&1") == 0; }

void encodeVideo(const std::filesystem::path& out, int width, int height, int fps, int count,
                 const std::function<std::vector<std::uint8_t>(int)>& frameAt) {
  if (!ffmpegAvailable())
    throw std::runtime_error("ffmpeg not found: install it with 'sudo apt-get install ffmpeg' (tools/install-deps does); stills work without it");
  const std::string ext = out.extension().string();
  // Single-threaded, bit-exact and without metadata, so the same frames give the same file.
  std::string codec;
  if (ext == ".mp4")
    codec = "-c:v libx264 -preset medium -crf 18 -pix_fmt yuv420p -threads 1 -x264-params threads=1 -movflags +faststart";
  else if (ext == ".webm")
    codec = "-c:v libvpx-vp9 -b:v 0 -crf 32 -deadline good -cpu-used 4 -row-mt 0 -threads 1 -pix_fmt yuv420p";
  else if (ext == ".gif")
    codec = "-vf \"split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=bayer\" -threads 1";
  else
    throw std::invalid_argument(out.string() + ": use .mp4, .webm or .gif");
  if ((ext != ".gif") && (width % 2 || height % 2))
    throw std::invalid_argument("--size: video needs an even width and height, not " + std::to_string(width) + "x" + std::to_string(height));
  // Unique names, so two runs into one folder do not collide; ffmpeg's messages go to a log in
  // the system's temporary folder, which is writable even where `out` is not.
  const std::string tag = std::to_string(::getpid());
  const std::filesystem::path temporary = out.parent_path() / ("." + out.filename().string() + ".partial." + tag + ext);
  const std::filesystem::path log = std::filesystem::temp_directory_path() / ("bumplab-ffmpeg-" + tag + ".log");
  const std::string command = "ffmpeg -v error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width) + "x" +
                              std::to_string(height) + " -r " + std::to_string(fps) + " -i - " + codec +
                              " -fflags +bitexact -flags:v +bitexact -map_metadata -1 -f " +
                              (ext == ".mp4" ? "mp4" : ext == ".webm" ? "webm" : "gif") + " " +
                              shellQuoted(temporary.string()) + " 2>" + shellQuoted(log.string());
  FILE* pipe = popen(command.c_str(), "w");
  if (!pipe) throw std::runtime_error("could not start ffmpeg");
  // An ffmpeg that stopped early (it cannot write its file) closes the pipe: the next write
  // must fail with EPIPE, not kill bumplab with SIGPIPE before it can say why.
  const auto previousHandler = std::signal(SIGPIPE, SIG_IGN);
  bool written = true;
  for (int i = 0; i < count && written; ++i) {
    std::vector<std::uint8_t> rgb = frameAt(i);
    written = std::fwrite(rgb.data(), 1, rgb.size(), pipe) == rgb.size();
  }
  const int status = pclose(pipe);
  std::signal(SIGPIPE, previousHandler);
  // ffmpeg 5.1 exits with 0 even when it could not finish its file (a full disk): with -v error
  // anything it printed is an error, so a message fails the video as surely as an exit status.
  std::string message;
  {
    std::ifstream in(log);
    std::getline(in, message);
  }
  std::filesystem::remove(log);
  if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !message.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(out.string() + ": ffmpeg failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" +
                             (message.empty() ? std::string() : ": " + message));
  }
  std::filesystem::rename(temporary, out);
}

int runTurntable(const TurntableOptions& o) {
  using Clock = std::chrono::steady_clock;
  Scene base = o.scene.scene;
  if (!o.lesson.empty()) {
    Lesson lesson = loadLesson(o.lesson);
    if (o.step < 1 || std::size_t(o.step) > lesson.steps.size())
      throw std::invalid_argument("--step " + std::to_string(o.step) + ": " + o.lesson + " has " +
                                  std::to_string(lesson.steps.size()) + " steps");
    base = lesson.steps[std::size_t(o.step) - 1].scene;
  }
  const int count = std::max(1, int(std::lround(o.seconds * float(o.fps))));
  auto context = createHeadlessContext(o.backend);
  Renderer renderer(dataDir());
  RenderTarget target(o.scene.width, o.scene.height);
  const auto start = Clock::now();
  try {
    encodeVideo(o.out, o.scene.width, o.scene.height, o.fps, count, [&](int i) {
      renderer.draw(turntableFrame(base, o.orbit, i, count), target);
      std::fprintf(stderr, "\rturntable: frame %d/%d", i + 1, count);
      return toRgb8(target.read());
    });
  } catch (...) {
    std::fputc('\n', stderr);  // end the progress line: the error gets a line of its own
    throw;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::fprintf(stderr, "\rturntable: %d frames %dx%d in %.1f s (%.1f frames per second, render + encode) -> %s\n",
               count, o.scene.width, o.scene.height, seconds, count / seconds, o.out.c_str());
  return 0;
}

}  // namespace bumplab
