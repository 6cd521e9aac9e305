// A lesson: a TOML file with a title and an ordered list of steps. Each step changes only what
// differs from the previous one (the first starts from the default Scene), so a file reads like
// the teacher's script: "now switch the specular term on", "now move the light".
//
//     title = "The Phong lighting model"
//     title_hr = "Phongov model osvjetljenja"
//
//     [[step]]
//     method = "phong"
//     terms = ["ambient"]
//     caption = "Ambient: I = Iₐ·kₐ, the same everywhere."
//     caption_hr = "Ambijentna komponenta: I = Iₐ·kₐ, jednaka posvuda."
//
//     [[step]]
//     terms = ["ambient", "diffuse"]
//     compare = { terms = ["ambient"] }     # the second configuration, relative to this step
//     compare_mode = "split"                # split | wipe | difference
//
// Scene keys carry over from step to step; caption, caption_hr, compare, compare_mode, wipe,
// labels, animate and picture belong to their own step only. The keys are listed in lesson.cpp (kSceneKeys) and in
// README.md, "Lessons". Every error names the file, the line and the key.
#pragma once
#include "renderer/scene.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bumplab {

// what() is "FILE:LINE: key 'KEY': REASON", without the key part where no key is involved (a file
// that is too big) and without the line where the file as a whole is at fault (line 0: missing).
class LessonError : public std::runtime_error {
 public:
  LessonError(const std::filesystem::path& file, int line, const std::string& key,
              const std::string& reason);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string key_;
};

enum class CompareMode { Split, Wipe, Difference };
std::string_view compareModeKey(CompareMode mode);

struct LessonStep {
  Scene scene;
  std::optional<Scene> compare;  // the second configuration, when the step compares two
  CompareMode mode = CompareMode::Split;
  float wipe = 0.5f;             // wipe mode: where B starts, as a fraction of the width
  // What each side shows, for the labels over a comparison: given in the file (`labels`), else
  // made from the keys the compare table changes, e.g. "frame orthonormal" / "frame general".
  std::string labelA, labelB, labelAHr, labelBHr;
  std::string caption, captionHr;  // UTF-8, may hold several lines
  bool orbitCamera = false, orbitLight = false;  // `animate`: what moves when the step opens
  // `picture`: a PNG shown instead of the scene (a chart of measured results), a path in the
  // lesson's folder, checked when the lesson loads. The step's scene carries on to the next.
  std::string picture;
  int line = 0;                    // the line of the step's [[step]] header
};

struct Lesson {
  std::string title, titleHr;
  std::filesystem::path file;
  std::vector<LessonStep> steps;
  std::string name() const { return file.stem().string(); }  // "01-phong-terms"
};

inline constexpr std::uintmax_t kMaxLessonFileBytes = 1u << 20;

// Probe positions in a lesson are pixels of a frame of this size, scaled to the size rendered,
// so one lesson file works for the tour, the window and the tests alike.
inline constexpr int kLessonFrameWidth = 1280, kLessonFrameHeight = 720;

// Reads and checks a lesson. Map files named in it are resolved against the lesson's folder and
// may not leave it. Throws LessonError.
Lesson loadLesson(const std::filesystem::path& file);
// The same from text already in memory; `file` is used for messages and relative paths.
Lesson parseLesson(std::string_view text, const std::filesystem::path& file);

// The *.toml files of a folder, sorted by name (01-..., 02-...: the order of the course).
std::vector<std::filesystem::path> lessonFiles(const std::filesystem::path& dir);

// "method, model, level, ...": the keys a step (and a compare table) may set.
std::string lessonStepKeyList();

}  // namespace bumplab
