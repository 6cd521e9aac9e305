// One lesson step as a picture, headless: the step's scene, or its comparison (split screen,
// wipe or difference image, composed on the CPU from two float renders of the same size), and,
// with the UI, the lesson's heading and the step's caption on a band at the bottom.
// Used by `bumplab render --lesson` and `bumplab tour`.
#pragma once
#include "lessons/runner/lesson.h"
#include "renderer/image.h"
#include "renderer/overlays.h"
#include "renderer/render_target.h"
#include "renderer/renderer.h"

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace bumplab {

enum class Language { English, Croatian };

struct StepRenderOptions {
  int width = kLessonFrameWidth, height = kLessonFrameHeight;
  bool ui = true;                 // caption band and comparison labels
  Language language = Language::English;
  int maxLevel = 0;               // > 0: cap every tessellation level (quick checks and tests)
  int supersample = 1;            // N x N samples per pixel for each scene render
};

// The step's text in a language, falling back to English where the Croatian is missing.
const std::string& stepCaption(const LessonStep& step, Language language);
const std::string& lessonTitle(const Lesson& lesson, Language language);
// "Phong lighting - step 2/5"
std::string stepHeading(const Lesson& lesson, std::size_t index, Language language);

class LessonRenderer {
 public:
  explicit LessonRenderer(Renderer& renderer) : renderer_(renderer) {}

  // The scene alone at width x height; the probe (kept in lesson-frame pixels) is scaled.
  FloatImage renderScene(Scene scene, int width, int height, int maxLevel = 0, int supersample = 1);
  FloatImage renderStep(const LessonStep& step, const std::string& heading, const StepRenderOptions& options);
  FloatImage renderStep(const Lesson& lesson, std::size_t index, const StepRenderOptions& options);
  // The tessellation levels the last renderStep drew (one, or two for a comparison): a step's
  // level "auto" is chosen for its view and size (renderer/tessellation_level.h).
  struct LevelDrawn {
    int level;
    bool chosen;  // the scene said kAutoLevel
  };
  const std::vector<LevelDrawn>& levelsDrawn() const { return levelsDrawn_; }

 private:
  RenderTarget& target(int width, int height);
  // A picture step's file fitted to a frame: decoded once, fitted again only when the file or
  // the frame changes (the window draws the same step every frame).
  const FloatImage& fittedPicture(const std::string& file, int width, int height, int areaHeight, glm::vec3 background);
  Renderer& renderer_;
  std::map<std::pair<int, int>, std::unique_ptr<RenderTarget>> targets_;
  std::vector<LevelDrawn> levelsDrawn_;
  std::map<std::string, Image> pictures_;  // picture steps' files, decoded once
  std::tuple<std::string, int, int, int, glm::vec3> fittedKey_;
  FloatImage fitted_;
};

// --- composition on the CPU (exposed for tests) ---

// A picture (a chart) scaled to fit, centred in the top `areaHeight` rows of a width x height
// frame filled with `background`.
FloatImage fitPicture(const Image& picture, int width, int height, int areaHeight, glm::vec3 background);
// a beside b (same size), cropped to `width`.
FloatImage composeSideBySide(const FloatImage& a, const FloatImage& b, int width);
// a left of column round(position * width), b from there on.
FloatImage composeWipe(const FloatImage& a, const FloatImage& b, float position);
int wipeColumn(int width, float position);
// |a - b| x gain per channel; alpha where either covers.
FloatImage composeDifference(const FloatImage& a, const FloatImage& b, float gain = 4.0f);
// The thin light line between two pictures, centred on column x, from the top down to `bottom`.
void drawDivider(FloatImage& image, int x, int bottom);

}  // namespace bumplab
