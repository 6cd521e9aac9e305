// "No more than a scene needs": the level chosen for a view and an image size
// (renderer/tessellation_level), and level "auto" through the renderer, the command line and
// the lessons.
#include "renderer/tessellation_level.h"

#include "renderer/image.h"
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace bumplab {
namespace {

class LevelChoice : public ::testing::Test {
 protected:
  BezierSurface teapot = loadTeapot(test::sourceDir() / "media" / "utah-teapot.txt");
  OrbitCamera camera;
};

TEST_F(LevelChoice, ChordErrorFallsAsTheLevelRises) {
  double previous = 1e30;
  for (int level : {1, 2, 4, 8, 16, 32}) {
    const double e = chordErrorPixels(teapot, level, camera, 480, 270);
    EXPECT_LT(e, previous) << level;
    previous = e;
  }
  // Quadratic convergence: doubling the level quarters the chord (roughly).
  const double ratio = chordErrorPixels(teapot, 8, camera, 480, 270) / chordErrorPixels(teapot, 16, camera, 480, 270);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
}

TEST_F(LevelChoice, IsTheSmallestLevelUnderHalfAPixel) {
  const int level = chooseLevel(teapot, camera, 480, 270);
  EXPECT_LT(chordErrorPixels(teapot, level, camera, 480, 270), kChordBoundPixels);
  EXPECT_GE(chordErrorPixels(teapot, level - 1, camera, 480, 270), kChordBoundPixels);
  EXPECT_GE(level, 8);
  EXPECT_LE(level, 32);
}

TEST_F(LevelChoice, GrowsWithResolutionAndNearness) {
  const int small = chooseLevel(teapot, camera, 320, 180), large = chooseLevel(teapot, camera, 1920, 1080);
  EXPECT_LT(small, large);
  OrbitCamera near = camera;
  near.distance = 4.0f;
  EXPECT_GT(chooseLevel(teapot, near, 320, 180), small);
  // The flat patch is exactly bilinear: one quad has no chord error.
  EXPECT_EQ(chooseLevel(planeSurface(), camera, 1920, 1080), 1);
}

TEST_F(LevelChoice, DisplacedNeedsMicropolygonsCappedAtTheMap) {
  const int smooth = chooseLevel(teapot, camera, 480, 270);
  const int displaced = chooseDisplacedLevel(teapot, camera, 480, 270, 1024);
  EXPECT_GT(displaced, 4 * smooth);
  EXPECT_LE(displaced, 1024);
  EXPECT_EQ(chooseDisplacedLevel(teapot, camera, 3840, 2160, 256), 256);  // the map's texels cap it
}

// Bisection from scratch: the smallest level under the bound, found without the estimate the
// chooser starts from.
int smallestFittingLevel(const BezierSurface& s, const OrbitCamera& c, int w, int h) {
  int level = 1;
  while (level < kMaxMeshLevel && chordErrorPixels(s, level, c, w, h) >= kChordBoundPixels) ++level;
  return level;
}

TEST_F(LevelChoice, MatchesAnExhaustiveSearchOverViews) {
  for (float azimuth : {0.0f, 30.0f, 90.0f, 200.0f})
    for (float elevation : {-60.0f, 3.0f, 25.0f, 89.0f})
      for (float distance : {5.0f, 8.0f, 20.0f}) {
        OrbitCamera c = camera;
        c.azimuthDeg = azimuth;
        c.elevationDeg = elevation;
        c.distance = distance;
        EXPECT_EQ(chooseLevel(teapot, c, 640, 360), smallestFittingLevel(teapot, c, 640, 360))
            << azimuth << "," << elevation << "," << distance;
      }
}

TEST(AutoLevel, TheRendererDrawsTheChosenLevelAndKeepsAGivenOne) {
  test::headlessContext();
  Renderer renderer(test::sourceDir());
  const BezierSurface teapot = loadTeapot(test::sourceDir() / "media" / "utah-teapot.txt");
  Scene scene;
  EXPECT_EQ(scene.level, kAutoLevel) << "the default is chosen, not fixed";
  EXPECT_EQ(renderer.levelFor(scene, 640, 360), chooseLevel(teapot, scene.camera, 640, 360));
  EXPECT_LT(renderer.levelFor(scene, 320, 180), renderer.levelFor(scene, 1920, 1080));
  EXPECT_EQ(renderer.triangleCount(scene, 640, 360), triangleCount(teapot, renderer.levelFor(scene, 640, 360)));
  scene.level = 5;
  EXPECT_EQ(renderer.levelFor(scene, 640, 360), 5);

  // The image is the chosen level's image.
  Scene automatic, fixed;
  fixed.level = renderer.levelFor(automatic, 160, 90);
  RenderTarget a(160, 90), b(160, 90);
  renderer.draw(automatic, a);
  renderer.draw(fixed, b);
  EXPECT_EQ(a.read().rgba, b.read().rgba);
}

TEST(AutoLevel, CommandLineAndLessonsSayWhichLevelTheyDrew) {
  const test::CommandResult r = test::runBumplab("render --size 320x180 --stats --out " +
                                                 (test::scratchDir("auto-level") / "a.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const BezierSurface teapot = loadTeapot(test::sourceDir() / "media" / "utah-teapot.txt");
  const int chosen = chooseLevel(teapot, OrbitCamera{}, 320, 180);
  EXPECT_NE(r.output.find("\"level\": " + std::to_string(chosen) + ","), std::string::npos) << r.output;
  // A lesson step says level = "auto" (or nothing): the stats give the level drawn.
  const auto dir = test::scratchDir("auto-level-lesson");
  writeFileAtomically(dir / "l.toml", "title = \"t\"\n[[step]]\nlevel = \"auto\"\ncaption = \"c\"\n");
  const test::CommandResult lesson = test::runBumplab("render --lesson " + (dir / "l.toml").string() +
                                                      " --step 1 --no-ui --size 320x180 --stats --out " +
                                                      (dir / "l.png").string());
  ASSERT_EQ(lesson.exitCode, 0) << lesson.output;
  EXPECT_NE(lesson.output.find("\"level\": " + std::to_string(chosen) + ","), std::string::npos) << lesson.output;
  const test::CommandResult bad = test::runBumplab("render --level many --out /tmp/x.png");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("--level"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace bumplab
