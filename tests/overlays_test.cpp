// Overlays change the image exactly where they are drawn, with alpha 1 and finite colours, also
// at the degenerate poles of the teapot.
#include "renderer/overlays.h"
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bumplab {
namespace {

constexpr int kWidth = 200, kHeight = 120;

Scene baseScene() {
  Scene scene;
  scene.camera.azimuthDeg = -20.0f;
  scene.camera.elevationDeg = 30.0f;
  scene.light.position = {-1.5f, 4.0f, 4.0f};  // in view, so its marker shows
  scene.overlays.probe = glm::ivec2(90, 70);
  return scene;
}

class OverlaysTest : public ::testing::Test {
 protected:
  FloatImage render(const Scene& scene) {
    RenderTarget target(kWidth, kHeight);
    renderer.draw(scene, target);
    return target.read();
  }
  // The overlays alone over a cleared target, with no surface to hide them: every pixel they can
  // touch, alpha 1 there and 0 elsewhere.
  FloatImage overlaysAlone(const Scene& scene) {
    RenderTarget target(kWidth, kHeight);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    pass.draw(renderer, scene, target);
    return target.read();
  }
  // The pixel a world point projects to, x and y from the top left.
  static glm::ivec2 pixelOf(const Scene& scene, glm::vec3 p) {
    glm::vec4 clip = projectionMatrix(scene.camera, float(kWidth) / float(kHeight)) * viewMatrix(scene.camera) * glm::vec4(p, 1.0f);
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int((ndc.x * 0.5f + 0.5f) * kWidth), int((0.5f - ndc.y * 0.5f) * kHeight)};
  }

  GlContext& context = test::headlessContext();  // first: the renderer makes GL objects
  Renderer renderer{test::sourceDir()};
  OverlayPass pass{test::sourceDir()};
};

void expectCleanCoverage(const FloatImage& alone) {
  for (std::size_t i = 0; i < alone.rgba.size(); i += 4) {
    const float a = alone.rgba[i + 3];
    ASSERT_TRUE(a == 0.0f || a == 1.0f) << "overlay alpha " << a;
    for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(alone.rgba[i + std::size_t(c)]));
  }
}

TEST_F(OverlaysTest, EachOverlayChangesOnlyThePixelsItCovers) {
  const Scene plain = baseScene();
  const FloatImage without = render(plain);
  const char* names[] = {"tbn", "vectors", "wireframe", "light"};
  for (int k = 0; k < 4; ++k) {
    Scene scene = plain;
    scene.overlays.tangentFrames = k == 0;
    scene.overlays.vectors = k == 1;
    scene.overlays.wireframe = k == 2;
    scene.overlays.light = k == 3;
    const FloatImage with = render(scene);
    const FloatImage alone = overlaysAlone(scene);
    expectCleanCoverage(alone);
    int changed = 0, outside = 0, covered = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const float *a = without.pixel(x, y), *b = with.pixel(x, y);
        const bool inMask = alone.pixel(x, y)[3] == 1.0f;
        covered += inMask;
        if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3]) continue;
        ++changed;
        if (!inMask) ++outside;
        EXPECT_EQ(b[3], 1.0f) << names[k] << " pixel " << x << "," << y;
      }
    std::printf("%s: %d pixels changed, %d in its coverage\n", names[k], changed, covered);
    EXPECT_GT(changed, 20) << names[k];
    EXPECT_EQ(outside, 0) << names[k] << " changed pixels it does not cover";
  }
}

TEST_F(OverlaysTest, NothingChangesWithEveryOverlayOff) {
  Scene scene = baseScene();
  const FloatImage a = render(scene);
  scene.overlays.probe.reset();
  const FloatImage b = render(scene);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(overlaysAlone(scene).rgba, std::vector<float>(a.rgba.size(), 0.0f));
}

TEST_F(OverlaysTest, CachedGeometryFollowsTheCamera) {
  Scene scene = baseScene();
  scene.overlays.tangentFrames = scene.overlays.wireframe = true;
  overlaysAlone(scene);
  scene.camera.azimuthDeg += 40.0f;
  const FloatImage moved = overlaysAlone(scene);
  OverlayPass fresh{test::sourceDir()};
  RenderTarget target(kWidth, kHeight);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  fresh.draw(renderer, scene, target);
  EXPECT_EQ(moved.rgba, target.read().rgba);
}

// The lid's knob and the bottom collapse to a point, where the frame comes from a neighbouring
// parameter value: every overlay on, the probe right on the pole, for smooth and bump methods.
TEST_F(OverlaysTest, NoNanOrInfAtTheDegeneratePoles) {
  const Mesh& mesh = renderer.cpuMesh(Model::Teapot, 8);
  glm::vec3 top(0.0f, -1e9f, 0.0f), bottom(0.0f, 1e9f, 0.0f);
  for (const Vertex& v : mesh.vertices)
    if (v.degenerate > 0.5f) {
      if (v.position.y > top.y) top = v.position;
      if (v.position.y < bottom.y) bottom = v.position;
    }
  ASSERT_GT(top.y, 3.0f);
  ASSERT_LT(bottom.y, 0.1f);
  PixelProber prober{test::sourceDir()};
  for (float elevation : {89.0f, -89.0f})
    for (Method m : {Method::Phong, Method::Flat, Method::Normal, Method::Pom}) {
      Scene scene;
      scene.method = m;
      scene.camera.elevationDeg = elevation;
      scene.camera.distance = 6.0f;
      scene.overlays = {true, 6, true, true, true, pixelOf(scene, elevation > 0 ? top : bottom)};
      scene.light.position = {1.0f, elevation > 0 ? 6.0f : -4.0f, 1.0f};
      const FloatImage image = render(scene);
      const ImageStats s = measure(image);
      EXPECT_EQ(s.nanCount, 0) << methodKey(m) << " elevation " << elevation;
      EXPECT_EQ(s.infCount, 0) << methodKey(m) << " elevation " << elevation;
      const ProbeResult r = prober.probe(renderer, scene, kWidth, kHeight, *scene.overlays.probe);
      ASSERT_TRUE(r.hit) << methodKey(m) << " elevation " << elevation;
      EXPECT_EQ(probeJson(r).find("null"), std::string::npos) << probeJson(r);
    }
}

TEST_F(OverlaysTest, DegenerateFramesAreMarked) {
  Scene scene;
  scene.camera.elevationDeg = 89.0f;  // straight down on the knob
  scene.camera.distance = 5.0f;
  scene.overlays.tangentFrames = true;
  const FloatImage alone = overlaysAlone(scene);
  int yellow = 0;  // the marker's colour, used by nothing else in the frames overlay
  for (std::size_t i = 0; i < alone.rgba.size(); i += 4)
    yellow += alone.rgba[i] == 1.0f && std::abs(alone.rgba[i + 1] - 0.88f) < 1e-6f && std::abs(alone.rgba[i + 2] - 0.08f) < 1e-6f;
  EXPECT_GT(yellow, 10);
}

// A mirrored teapot has left-handed frames: their arc from T to B turns the other way and is
// drawn pink. Dropping the handedness (B = N × T) makes them right-handed again, wrongly.
TEST_F(OverlaysTest, MirroredFramesShowTheirHandedness) {
  auto pinkPixels = [&](const Scene& scene) {
    const FloatImage alone = overlaysAlone(scene);
    int pink = 0;
    for (std::size_t i = 0; i < alone.rgba.size(); i += 4)
      pink += alone.rgba[i] == 1.0f && std::abs(alone.rgba[i + 1] - 0.40f) < 1e-6f && std::abs(alone.rgba[i + 2] - 0.62f) < 1e-6f;
    return pink;
  };
  Scene scene = baseScene();
  scene.camera.distance = 5.0f;
  scene.overlays.tangentFrames = true;
  EXPECT_EQ(pinkPixels(scene), 0);
  scene.scale = {-1.0f, 1.0f, 1.0f};
  EXPECT_GT(pinkPixels(scene), 20);
  scene.mistakes.dropHandedness = true;
  EXPECT_EQ(pinkPixels(scene), 0);
}

}  // namespace
}  // namespace bumplab
