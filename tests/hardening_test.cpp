// Issue 6, the rest of "hardening": nothing lost when a command writes into a read-only or full
// target (for root too: the commands run in a child that is not root, under a file-size limit),
// a 10 MB lesson refused unread, an OpenGL below 3.3 refused naming what was found, a GL error
// logged once with where it happened, and no display said in one line.
#include "lessons/runner/lesson.h"
#include "renderer/gl.h"
#include "renderer/gl_context.h"
#include "renderer/image.h"
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace bumplab {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::Restrictions;

// Every file under `dir` (names relative to it) with its bytes: what "nothing lost" compares.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), dir).string()] = test::readFile(entry.path());
  return files;
}

std::vector<std::string> names(const std::map<std::string, std::string>& files) {
  std::vector<std::string> out;
  for (const auto& [name, bytes] : files) out.push_back(name);
  return out;
}

// "" when `after` is `before` byte for byte, else which files differ (names and sizes, not bytes).
std::string changes(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after) {
  std::string out;
  for (const auto& [name, bytes] : before) {
    auto it = after.find(name);
    if (it == after.end()) out += " removed " + name + ";";
    else if (it->second != bytes)
      out += " changed " + name + " (" + std::to_string(bytes.size()) + " -> " + std::to_string(it->second.size()) + " bytes);";
  }
  for (const auto& [name, bytes] : after)
    if (!before.count(name)) out += " new " + name + " (" + std::to_string(bytes.size()) + " bytes);";
  return out;
}

std::size_t countLines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

// The lines of `output` that report an error ("bumplab: error: ...").
std::vector<std::string> errorLines(const std::string& output) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < output.size()) {
    std::size_t end = output.find('\n', start);
    if (end == std::string::npos) end = output.size();
    std::string line = output.substr(start, end - start);
    if (line.rfind("bumplab: error: ", 0) == 0) lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

// A scratch folder the unprivileged child can reach, with a `ro` folder for the outputs.
struct Target {
  fs::path dir, out;
  explicit Target(const std::string& name) : dir(test::scratchDir(name)), out(dir / "ro") {
    fs::permissions(dir, fs::perms(0755));
    fs::create_directory(out);
    fs::permissions(out, fs::perms(0755));
  }
  void readOnly() const { fs::permissions(out, fs::perms(0555)); }
  void writable() const { fs::permissions(out, fs::perms(0755)); }
  ~Target() {
    std::error_code ec;
    fs::permissions(out, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir, ec);
  }
};

const Restrictions kReadOnly{.unprivileged = true};
Restrictions fullDisk(long long bytes) { return Restrictions{.maxFileBytes = bytes}; }

// --- render --out FILE.png -------------------------------------------------------------------

TEST(NothingLost, RenderIntoAReadOnlyDirectoryKeepsTheOldPng) {
  Target t("nothing-lost-render-ro");
  const fs::path png = t.out / "still.png";
  ASSERT_EQ(test::runBumplab("render --method phong --size 64x36 --out " + png.string()).exitCode, 0);
  // The child can run bumplab and write where it may: the same render into a writable folder.
  fs::create_directory(t.dir / "open");
  fs::permissions(t.dir / "open", fs::perms::all);
  CommandResult control = test::runBumplabRestricted(
      "render --method gouraud --size 64x36 --out " + (t.dir / "open/still.png").string(), kReadOnly);
  ASSERT_EQ(control.exitCode, 0) << control.output;

  const auto before = snapshot(t.out);
  t.readOnly();
  CommandResult r = test::runBumplabRestricted("render --method gouraud --size 64x36 --out " + png.string(), kReadOnly);
  t.writable();
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_EQ(countLines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(png.string() + ": cannot create temporary file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Permission denied"), std::string::npos) << r.output;
  EXPECT_EQ(changes(before, snapshot(t.out)), "") << "the old PNG must stay byte for byte, with no temporary beside it";
}

TEST(NothingLost, RenderOnAFullDiskKeepsTheOldPng) {
  Target t("nothing-lost-render-full");
  const fs::path png = t.out / "still.png";
  ASSERT_EQ(test::runBumplab("render --method phong --size 64x36 --out " + png.string()).exitCode, 0);
  const auto before = snapshot(t.out);
  ASSERT_LT(before.at("still.png").size(), 4096u);
  // The new still is larger than the limit: the write fails half way (EFBIG, also for root).
  CommandResult r = test::runBumplabRestricted("render --method pom --size 320x180 --out " + png.string(), fullDisk(4096));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_EQ(countLines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(png.string() + ": cannot write temporary file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_EQ(changes(before, snapshot(t.out)), "");
}

// --- tour --out DIR --------------------------------------------------------------------------

struct TourSetup {
  Target t;
  std::string arguments;
  explicit TourSetup(const std::string& name) : t(name) {
    fs::create_directory(t.dir / "lessons");
    fs::copy_file(test::sourceDir() / "lessons/01-phong-terms.toml", t.dir / "lessons/01-phong-terms.toml");
    fs::permissions(t.dir / "lessons", fs::perms(0755));
    fs::permissions(t.dir / "lessons/01-phong-terms.toml", fs::perms(0644));
    arguments = "tour --lessons " + (t.dir / "lessons").string() + " --size 64x36 --max-level 4 --out " + t.out.string();
  }
};

TEST(NothingLost, TourIntoAReadOnlyDirectoryTouchesNoOutput) {
  TourSetup s("nothing-lost-tour-ro");
  CommandResult first = test::runBumplab(s.arguments);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const auto before = snapshot(s.t.out);
  ASSERT_GT(before.size(), 1u);
  ASSERT_TRUE(before.count("index.html"));
  s.t.readOnly();
  CommandResult r = test::runBumplabRestricted(s.arguments + " --lang hr", kReadOnly);
  s.t.writable();
  EXPECT_EQ(r.exitCode, 1) << r.output;
  const auto errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(s.t.out.string() + "/"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("Permission denied"), std::string::npos) << errors[0];
  EXPECT_EQ(changes(before, snapshot(s.t.out)), "");
}

TEST(NothingLost, TourOnAFullDiskLeavesEveryOutputWholeOldOrNew) {
  TourSetup s("nothing-lost-tour-full");
  ASSERT_EQ(test::runBumplab(s.arguments).exitCode, 0);
  const auto before = snapshot(s.t.out);

  // Smaller than any output: the first write fails and everything stays as it was.
  CommandResult r = test::runBumplabRestricted(s.arguments + " --lang hr", fullDisk(256));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  auto errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(s.t.out.string() + "/"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("File too large"), std::string::npos) << errors[0];
  EXPECT_EQ(changes(before, snapshot(s.t.out)), "");

  // Between the sizes of the outputs: some are replaced, then one fails. Each file is either
  // the old one or a whole new PNG; none is cut short, no temporary is left.
  std::vector<std::size_t> sizes;
  for (const auto& [name, bytes] : before) sizes.push_back(bytes.size());
  std::sort(sizes.begin(), sizes.end());
  const long long middle = (long long)(sizes.front() + sizes.back()) / 2;
  r = test::runBumplabRestricted(s.arguments + " --lang hr", fullDisk(middle));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find("File too large"), std::string::npos) << errors[0];
  const auto after = snapshot(s.t.out);
  EXPECT_NE(changes(before, after), "") << "the limit lets the first images through";
  EXPECT_EQ(names(after), names(before));
  for (const auto& [name, bytes] : after) {
    if (bytes == before.at(name)) continue;
    ASSERT_NE(fs::path(name).extension(), ".html") << "the handout is written last, after every image";
    EXPECT_NO_THROW({
      const Image image = decodePng(bytes, name);
      EXPECT_EQ(image.width, 64);
      EXPECT_EQ(image.height, 36);
    }) << name << " is not a whole PNG";
  }
}

// --- compare A B --diff FILE.png -------------------------------------------------------------

TEST(NothingLost, CompareDiffIntoAReadOnlyOrFullTargetKeepsTheOldDiff) {
  Target t("nothing-lost-compare");
  const fs::path a = t.dir / "a.png", b = t.dir / "b.png", diff = t.out / "diff.png";
  ASSERT_EQ(test::runBumplab("render --method flat --size 96x54 --out " + a.string()).exitCode, 0);
  ASSERT_EQ(test::runBumplab("render --method phong --size 96x54 --out " + b.string()).exitCode, 0);
  ASSERT_EQ(test::runBumplab("compare " + a.string() + " " + a.string() + " --diff " + diff.string()).exitCode, 0);
  const auto before = snapshot(t.out);
  const std::string call = "compare " + a.string() + " " + b.string() + " --diff " + diff.string();

  t.readOnly();
  CommandResult r = test::runBumplabRestricted(call, kReadOnly);
  t.writable();
  EXPECT_NE(r.exitCode, 0) << r.output;
  auto errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(diff.string() + ": cannot create temporary file"), std::string::npos) << errors[0];
  EXPECT_EQ(changes(before, snapshot(t.out)), "");

  r = test::runBumplabRestricted(call, fullDisk(64));
  EXPECT_NE(r.exitCode, 0) << r.output;
  errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(diff.string() + ": cannot write temporary file"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("File too large"), std::string::npos) << errors[0];
  EXPECT_EQ(changes(before, snapshot(t.out)), "");
}

// --- bench --out DIR: the CSV and the report -------------------------------------------------

TEST(NothingLost, BenchOnAFullDiskKeepsTheOldCsvAndReport) {
  Target t("nothing-lost-bench");
  // The reference cache lives elsewhere, so only tradeoff.csv and report.md are in the target.
  const std::string arguments = "bench --tiny --no-charts --out " + t.out.string() + " --cache " + (t.dir / "cache").string();
  CommandResult first = test::runBumplab(arguments);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const auto before = snapshot(t.out);
  ASSERT_EQ(names(before), (std::vector<std::string>{"report.md", "tradeoff.csv"}));
  CommandResult r = test::runBumplabRestricted(arguments, fullDisk(std::min(before.at("report.md").size(), before.at("tradeoff.csv").size()) / 2));
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.exitCode, -1) << "a signal, not an error: " << r.output;
  const auto errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(t.out.string() + "/"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("File too large"), std::string::npos) << errors[0];
  EXPECT_EQ(changes(before, snapshot(t.out)), "");
}

// --- turntable --out FILE.gif (ffmpeg writes a temporary that is renamed) -------------------

struct TurntableSetup {
  Target t;
  fs::path gif;
  std::string arguments;
  std::map<std::string, std::string> before;
  explicit TurntableSetup(const std::string& name) : t(name), gif(t.out / "loop.gif") {
    arguments = "turntable --method phong --level 4 --size 64x36 --seconds 1 --fps 10 --out " + gif.string();
    CommandResult first = test::runBumplab(arguments);
    EXPECT_EQ(first.exitCode, 0) << first.output;
    before = snapshot(t.out);
  }
};

bool ffmpegInstalled() { return std::system("ffmpeg -version > /dev/null 2>&1") == 0; }

// Nothing lost, and bumplab does not report success. (What it says: the next test.)
TEST(NothingLost, TurntableIntoAReadOnlyDirectoryKeepsTheOldVideo) {
  if (!ffmpegInstalled()) GTEST_SKIP() << "ffmpeg is not installed";
  TurntableSetup s("nothing-lost-turntable-ro");
  ASSERT_EQ(names(s.before), std::vector<std::string>{"loop.gif"});
  s.t.readOnly();
  CommandResult r = test::runBumplabRestricted(s.arguments + " --orbit light", kReadOnly);
  s.t.writable();
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("loop.gif"), std::string::npos) << r.output;
  EXPECT_EQ(changes(s.before, snapshot(s.t.out)), "");
}

// When ffmpeg cannot create its output it exits at once, and the frames still being written
// meet a closed pipe: bumplab must report that in one line, not die of SIGPIPE (which small
// frames, fitting the pipe buffer, can hide; 320x180 frames always show it).
TEST(NothingLost, TurntableThatCannotWriteSaysSoInOneLine) {
  if (!ffmpegInstalled()) GTEST_SKIP() << "ffmpeg is not installed";
  Target t("nothing-lost-turntable-sigpipe");
  const fs::path gif = t.out / "loop.gif";
  t.readOnly();
  CommandResult r = test::runBumplabRestricted(
      "turntable --method phong --level 4 --size 320x180 --seconds 1 --fps 10 --out " + gif.string(), kReadOnly);
  t.writable();
  EXPECT_EQ(r.exitCode, 1) << r.output;
  const auto errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(gif.string() + ": ffmpeg failed"), std::string::npos) << errors[0];
  EXPECT_FALSE(fs::exists(gif));
}

// ffmpeg (5.1, Debian 12) reports "Error writing trailer ...: File too large" for the GIF but
// exits 0: encodeVideo must not trust the exit status alone, or the cut-short temporary
// replaces the old video.
TEST(NothingLost, TurntableOnAFullDiskKeepsTheOldVideo) {
  if (!ffmpegInstalled()) GTEST_SKIP() << "ffmpeg is not installed";
  TurntableSetup s("nothing-lost-turntable-full");
  ASSERT_GT(s.before.at("loop.gif").size(), 2048u);
  CommandResult r = test::runBumplabRestricted(s.arguments + " --orbit light", fullDisk(2048));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  const auto errors = errorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(s.gif.string()), std::string::npos) << errors[0];
  EXPECT_EQ(changes(s.before, snapshot(s.t.out)), "");
}

// --- a 10 MB lesson --------------------------------------------------------------------------

TEST(BadLesson, TenMegabytesAreRefusedUnreadAndQuickly) {
  const fs::path dir = test::scratchDir("lesson-ten-mb");
  fs::permissions(dir, fs::perms(0755));
  const fs::path file = dir / "huge.toml";
  {
    std::string text = "title = \"ten megabytes\"\n[[step]]\nmethod = \"phong\n";  // broken from line 3
    text.resize(std::size_t(10) << 20, 'x');
    test::writeFile(file, text);
  }
  const std::string expected = file.string() + ":1: file is 10485760 bytes, over the 1 MiB a lesson may have";

  const auto t0 = std::chrono::steady_clock::now();
  try {
    loadLesson(file);
    ADD_FAILURE() << "no error";
  } catch (const LessonError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.1);

  // Unread: with the file unreadable (as root: in a child that is not root), the size is still
  // what refuses it; a loader that opened it first would say it cannot read it.
  fs::permissions(file, fs::perms::none);
  EXPECT_EQ(test::inRestrictedChild(kReadOnly, [&]() -> std::string {
              try {
                loadLesson(file);
              } catch (const LessonError& e) {
                return e.what();
              }
              return "no error";
            }),
            expected);
  fs::permissions(file, fs::perms(0644));

  for (const std::string& call : {"render --lesson " + file.string() + " --size 64x36 --out " + (dir / "out.png").string(),
                                  "tour --lessons " + dir.string() + " --size 64x36 --out " + (dir / "tour").string()}) {
    CommandResult r = test::runBumplab(call);
    EXPECT_EQ(r.exitCode, 1) << call << " -> " << r.output;
    EXPECT_EQ(r.output, "bumplab: error: " + expected + "\n") << call;
  }
  EXPECT_FALSE(fs::exists(dir / "out.png"));
  EXPECT_FALSE(fs::exists(dir / "tour"));
  fs::remove_all(dir);
}

// --- OpenGL below 3.3 ------------------------------------------------------------------------

TEST(GlVersionCheck, ReadsTheVersionDriversReport) {
  struct Case {
    const char* text;
    int major, minor;
  };
  const Case cases[] = {
      {"2.1 Mesa 22.3.6", 2, 1},
      {"3.0", 3, 0},
      {"3.0 Mesa 22.3.6", 3, 0},
      {"3.3 (Core Profile) Mesa 22.3.6", 3, 3},
      {"4.5 (Compatibility Profile) Mesa 22.3.6", 4, 5},
      {"4.6 NVIDIA", 4, 6},
      {"4.6.0 NVIDIA 535.54.03", 4, 6},
      {"1.4 (2.1 Mesa 7.0.4)", 1, 4},
      {"", 0, 0},
      {"garbage", 0, 0},
      {"OpenGL ES 3.2 Mesa 22.3.6", 0, 0},  // not desktop OpenGL
      {"3", 0, 0},
      {"3.", 0, 0},
      {".3", 0, 0},
      {"0.9", 0, 0},
      {"3.3x", 0, 0},
      {"99999999999.1", 0, 0},
      {" 4.6", 0, 0},
  };
  for (const Case& c : cases) {
    const GlVersion v = parseGlVersion(c.text);
    EXPECT_EQ(v.major, c.major) << "'" << c.text << "'";
    EXPECT_EQ(v.minor, c.minor) << "'" << c.text << "'";
  }
}

std::string refusal(GlVersion version, const std::string& found) {
  try {
    requireGl33("OSMesa", version, found);
  } catch (const GlContextError& e) {
    return e.what();
  }
  return "";
}

TEST(GlVersionCheck, BelowThreeThreeIsRefusedNamingWhatWasFound) {
  EXPECT_EQ(refusal({2, 1}, "2.1 Mesa 22.3.6, llvmpipe"),
            "OSMesa gave OpenGL 2.1 Mesa 22.3.6, llvmpipe; bumplab needs OpenGL 3.3 core or newer");
  EXPECT_EQ(refusal({3, 0}, "3.0 Mesa 22.3.6, llvmpipe"),
            "OSMesa gave OpenGL 3.0 Mesa 22.3.6, llvmpipe; bumplab needs OpenGL 3.3 core or newer");
  EXPECT_NE(refusal({3, 2}, "3.2, x").find("gave OpenGL 3.2, x;"), std::string::npos);
  EXPECT_EQ(refusal({0, 0}, "garbage, ?"),
            "OSMesa gave no desktop OpenGL version bumplab can read (garbage, ?); bumplab needs OpenGL 3.3 core or newer");
  EXPECT_EQ(refusal({3, 3}, "3.3"), "");
  EXPECT_EQ(refusal({4, 6}, "4.6 NVIDIA"), "");
  EXPECT_EQ(refusal({10, 0}, "10.0"), "");
}

TEST(GlVersionCheck, TheTestContextPassesAndLeavesNoGlError) {
  test::headlessContext();
  const std::string description = checkGlVersion("OSMesa");
  EXPECT_EQ(description.rfind("OSMesa, ", 0), 0u) << description;
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// End to end on the real driver: Mesa's MESA_GL_VERSION_OVERRIDE makes OSMesa an old driver
// (no 3.3 core context; a plain one reports 2.1 or 3.0).
TEST(GlVersionCheck, AnOldDriverIsRefusedInOneLineNamingWhatItOffers) {
  const fs::path dir = test::scratchDir("old-gl");
  for (const char* version : {"2.1", "3.0", "3.2"}) {
    const fs::path out = dir / "out.png";
    CommandResult r = test::runShell(std::string("MESA_GL_VERSION_OVERRIDE=") + version + " " + test::bumplabBinary() +
                                     " render --method phong --size 64x36 --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << version << ": " << r.output;
    EXPECT_EQ(countLines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("bumplab: error: OSMesa could not create an OpenGL 3.3 core context; it offers OpenGL " +
                            std::string(version) + " "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("bumplab needs OpenGL 3.3 core or newer"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));

    // The EGL back end, the same way. (Its driver is dlclose'd before LeakSanitizer looks: see
    // Cli.EglBackendDrawsWhatOsmesaDraws.)
    r = test::runShell(std::string("ASAN_OPTIONS=detect_leaks=0 MESA_GL_VERSION_OVERRIDE=") + version + " " +
                       test::bumplabBinary() + " render --backend egl --method phong --size 64x36 --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << version << ": " << r.output;
    EXPECT_EQ(countLines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("bumplab: error: EGL: could not create an OpenGL 3.3 core context; the driver offers OpenGL " +
                            std::string(version) + " "),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

// --- a GL error during a frame ---------------------------------------------------------------

TEST(GlErrors, AnErrorIsLoggedOnceWithItsSiteAndDrawingGoesOn) {
  test::headlessContext();
  while (glGetError() != GL_NO_ERROR) {
  }
  Renderer renderer(test::sourceDir());
  RenderTarget target(64, 36);
  Scene scene;
  renderer.draw(scene, target);
  ASSERT_FALSE(reportGlError("GlErrors test, clean frame"));
  const FloatImage clean = target.read();

  testing::internal::CaptureStderr();
  const GLenum noSuchTarget = 0x1234;
  for (int i = 0; i < 3; ++i) {
    glBindTexture(noSuchTarget, 0);   // GL_INVALID_ENUM
    glBindTexture(noSuchTarget, 7);   // twice: one report drains both
    EXPECT_TRUE(reportGlError("GlErrors test site"));
    EXPECT_FALSE(reportGlError("GlErrors test site"));
    // An error left for the frame's own check: it is reported (at most once) and the frame is drawn.
    glBindTexture(noSuchTarget, 0);
    renderer.draw(scene, target);
    EXPECT_FALSE(reportGlError("GlErrors test, after the frame"));
    EXPECT_EQ(target.read().rgba, clean.rgba) << "frame " << i;
  }
  const std::string log = testing::internal::GetCapturedStderr();
  auto linesWith = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = log.find(what); at != std::string::npos; at = log.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(linesWith("\n"), linesWith("bumplab: ")) << log;
  EXPECT_EQ(linesWith("bumplab: GL_INVALID_ENUM (0x0500) in GlErrors test site (reported once)\n"), 1u) << log;
  EXPECT_LE(linesWith(" in Renderer::draw (reported once)"), 1u) << log;
  EXPECT_EQ(linesWith("after the frame"), 0u) << log;
}

// --- no display ------------------------------------------------------------------------------

TEST(NoDisplay, TheWindowCommandSaysSoInOneLine) {
  CommandResult r = test::runShell("env -u DISPLAY -u WAYLAND_DISPLAY " + test::bumplabBinary() + " run --frames 1");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_EQ(countLines(r.output), 1u) << r.output;
  EXPECT_EQ(r.output.rfind("bumplab: no display", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("bumplab render --out FILE.png"), std::string::npos) << r.output;
}

// Plain `bumplab` without a display renders the tour into ./bumplab-stills. The whole tour takes
// half a minute, so here ./bumplab-stills is a file: the one line about the display, then the
// tour's own error naming ./bumplab-stills shows the fallback was taken.
TEST(NoDisplay, PlainBumplabFallsBackToTheStills) {
  const fs::path dir = test::scratchDir("no-display");
  test::writeFile(dir / "bumplab-stills", "in the way");
  CommandResult r = test::runShell("cd " + dir.string() + " && env -u DISPLAY -u WAYLAND_DISPLAY " + test::bumplabBinary());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_EQ(countLines(r.output), 2u) << r.output;
  EXPECT_EQ(r.output.rfind("bumplab: no display", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("bumplab-stills"), std::string::npos) << r.output;
  EXPECT_EQ(test::readFile(dir / "bumplab-stills"), "in the way");
}

}  // namespace
}  // namespace bumplab
