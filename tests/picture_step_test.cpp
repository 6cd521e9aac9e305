// Lesson steps that show a picture (a chart of measured results) instead of a scene: the file is
// checked when the lesson loads, the picture is fitted above the caption band, and the scene
// carries on to the next step.
#include "lessons/runner/lesson.h"
#include "lessons/runner/lesson_render.h"
#include "renderer/image.h"
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace bumplab {
namespace {

namespace fs = std::filesystem;

// A 40x20 chart: white, with a pure red left half.
fs::path writeChart(const fs::path& dir) {
  std::vector<std::uint8_t> rgb(40 * 20 * 3, 255);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      rgb[std::size_t((y * 40 + x) * 3 + 1)] = 0;
      rgb[std::size_t((y * 40 + x) * 3 + 2)] = 0;
    }
  fs::create_directories(dir / "charts");
  savePng8(dir / "charts" / "c.png", 40, 20, 3, rgb.data());
  return dir / "charts" / "c.png";
}

TEST(PictureStep, FitsThePictureAboveTheCaptionAndKeepsTheScene) {
  const fs::path dir = test::scratchDir("picture-step");
  writeChart(dir);
  test::writeFile(dir / "l.toml",
            "title = \"t\"\n[[step]]\nmethod = \"gouraud\"\ncaption = \"a\"\n"
            "[[step]]\npicture = \"charts/c.png\"\ncaption = \"the chart\"\n[[step]]\ncaption = \"b\"\n");
  const Lesson lesson = loadLesson(dir / "l.toml");
  ASSERT_EQ(lesson.steps.size(), 3u);
  EXPECT_EQ(fs::path(lesson.steps[1].picture), fs::weakly_canonical(dir / "charts" / "c.png"));
  EXPECT_TRUE(lesson.steps[2].picture.empty()) << "a picture belongs to its own step";
  EXPECT_EQ(lesson.steps[2].scene.method, Method::Gouraud) << "the scene carries on past the picture";

  test::headlessContext();
  Renderer renderer(test::sourceDir());
  LessonRenderer lessons(renderer);
  StepRenderOptions o;
  o.width = 320;
  o.height = 180;
  o.ui = false;
  const FloatImage image = lessons.renderStep(lesson, 1, o);
  ASSERT_EQ(image.width, 320);
  // 40x20 scaled to fit 320 - 2 margins wide: (320 - 7.2) / 40 = 7.8x, 312 x 156, centred.
  auto at = [&](int x, int y, int c) { return image.rgba[(std::size_t(y) * 320 + std::size_t(x)) * 4 + std::size_t(c)]; };
  EXPECT_NEAR(at(80, 90, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(at(80, 90, 1), 0.0f, 1e-6f) << "left half red";
  EXPECT_NEAR(at(240, 90, 1), 1.0f, 1e-6f) << "right half white";
  EXPECT_NEAR(at(2, 2, 0), lesson.steps[1].scene.background.r, 1e-6f) << "the frame around it";
  EXPECT_TRUE(lessons.levelsDrawn().empty()) << "no scene drawn";

  // With the caption, the picture stays above the band.
  o.ui = true;
  const FloatImage framed = lessons.renderStep(lesson, 1, o);
  EXPECT_LT(framed.rgba[(std::size_t(175) * 320 + 240) * 4 + 1], 0.5f) << "the band, not the chart, at the bottom";
}

TEST(PictureStep, BadPicturesAreTheLessonsErrorNamingThePath) {
  const fs::path dir = test::scratchDir("picture-step-bad");
  writeChart(dir);
  test::writeFile(dir / "broken.png", "\x89PNG\r\n\x1a\nnot really");
  struct Case {
    const char* body;
    const char* message;
  } cases[] = {
      {"picture = \"charts/none.png\"", "picture 'charts/none.png' not found in"},
      {"picture = \"../outside.png\"", "leaves the lesson's folder"},
      {"picture = \"broken.png\"", "broken.png: "},
      {"picture = 3", "expected a string"},
      {"picture = \"charts/c.png\"\ncompare = { method = \"flat\" }", "drop compare"},
  };
  for (const Case& c : cases) {
    test::writeFile(dir / "l.toml", std::string("title = \"t\"\n[[step]]\n") + c.body + "\n");
    try {
      loadLesson(dir / "l.toml");
      ADD_FAILURE() << c.body << ": no error";
    } catch (const LessonError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind((dir / "l.toml").string() + ":3: key 'picture': ", 0), 0u) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << what;
    }
  }
}

// The measured lesson shows the charts `bumplab bench` and `bumplab stability` write, by the
// names they write them under.
TEST(PictureStep, TheMeasuredLessonShowsTheBenchAndStabilityCharts) {
  const Lesson lesson = loadLesson(test::sourceDir() / "lessons" / "13-measured.toml");
  std::vector<std::string> pictures;
  for (const LessonStep& step : lesson.steps)
    if (!step.picture.empty()) pictures.push_back(fs::path(step.picture).filename().string());
  EXPECT_EQ(pictures, (std::vector<std::string>{"tradeoff.png", "tradeoff-zoom.png", "triangles.png", "stability.png"}));
  for (const LessonStep& step : lesson.steps)
    if (!step.picture.empty()) EXPECT_GE(loadPng(step.picture).width, 1000) << step.picture << ": big enough to read";
}

}  // namespace
}  // namespace bumplab
