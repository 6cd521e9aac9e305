// The lighting equation as drawn on the GPU against the CPU's independent evaluation
// (renderer/phong_model.cpp) at pixels whose geometry a CPU ray cast finds.
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace bumplab {
namespace {

constexpr int kWidth = 160, kHeight = 120;

class LightingTest : public ::testing::Test {
 protected:
  FloatImage render(const Scene& scene) {
    RenderTarget target(kWidth, kHeight);
    renderer.draw(scene, target);
    return target.read();
  }
  GlContext& context = test::headlessContext();  // before anything that owns GL objects
  Renderer renderer{test::sourceDir()};
};

// Interpolated vertex attribute at a hit, as the rasteriser interpolates it.
template <typename Get>
glm::vec3 interpolate(const Mesh& mesh, const test::RayHit& hit, Get get) {
  glm::vec3 sum(0.0f);
  for (int k = 0; k < 3; ++k) sum += hit.barycentric[k] * get(mesh.vertices[mesh.indices[hit.triangle + size_t(k)]]);
  return sum;
}

// The colour the CPU predicts for a pixel under each method.
glm::vec3 expectedColour(const Scene& s, const Mesh& mesh, const test::RayHit& hit) {
  const glm::vec3 eye = eyePosition(s.camera);
  const bool blinn = s.method == Method::Blinn;
  auto vertex = [&](int k) -> const Vertex& { return mesh.vertices[mesh.indices[hit.triangle + size_t(k)]]; };
  switch (s.method) {
    case Method::Flat: {
      glm::vec3 P = (vertex(0).position + vertex(1).position + vertex(2).position) / 3.0f;
      glm::vec3 N = glm::normalize(glm::cross(vertex(1).position - vertex(0).position,
                                              vertex(2).position - vertex(0).position));
      if (glm::dot(N, vertex(0).normal + vertex(1).normal + vertex(2).normal) < 0.0f) N = -N;  // outward
      if (glm::dot(N, eye - P) < 0.0f) N = -N;  // a face seen from inside is lit from inside
      return evaluatePhongAt(s.light, s.material, s.terms, P, N, eye).sum();
    }
    case Method::Gouraud: {
      // Both sides are lit at each vertex; the pixel shows the side it sees.
      const glm::vec3 Ni = interpolate(mesh, hit, [](const Vertex& v) { return v.normal; });
      const float side = glm::dot(Ni, eye - hit.position) < 0.0f ? -1.0f : 1.0f;
      glm::vec3 colour(0.0f);
      for (int k = 0; k < 3; ++k)
        colour += hit.barycentric[k] *
                  evaluatePhongAt(s.light, s.material, s.terms, vertex(k).position, side * vertex(k).normal, eye).sum();
      return colour;
    }
    default: {
      glm::vec3 N = glm::normalize(interpolate(mesh, hit, [](const Vertex& v) { return v.normal; }));
      if (glm::dot(N, eye - hit.position) < 0.0f) N = -N;  // seen from inside: as gl_FrontFacing
      return evaluatePhongAt(s.light, s.material, s.terms, hit.position, N, eye, blinn).sum();
    }
  }
}

TEST_F(LightingTest, AmbientAloneIsExactlyIaTimesKa) {
  Scene scene;
  scene.terms = {true, false, false};
  FloatImage image = render(scene);
  const glm::vec3 expected = scene.light.Ia * scene.material.ka;
  int covered = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float* p = image.pixel(x, y);
      const bool surface = p[3] > 0.5f;
      covered += surface;
      const glm::vec3 want = surface ? expected : scene.background;
      for (int c = 0; c < 3; ++c) ASSERT_FLOAT_EQ(p[c], want[c]) << "pixel " << x << "," << y;
    }
  EXPECT_GT(covered, kWidth * kHeight / 10);
}

TEST_F(LightingTest, NoTermsIsBlack) {
  Scene scene;
  scene.terms = {false, false, false};
  FloatImage image = render(scene);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (image.pixel(x, y)[3] > 0.5f)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(image.pixel(x, y)[c], 0.0f);
}

// Probes a grid of interior pixels and compares each with the CPU's evaluation.
void expectPixelsMatchCpu(LightingTest& t, Renderer& renderer, const Scene& scene,
                          const FloatImage& image, float tolerance) {
  const Mesh& mesh = renderer.cpuMesh(scene.model, renderer.levelFor(scene, kWidth, kHeight));
  int probed = 0;
  float worst = 0.0f;
  for (int y = 4; y < kHeight; y += 7)
    for (int x = 3; x < kWidth; x += 7) {
      if (!test::interiorPixel(image, x, y)) continue;
      auto hit = test::castPixelRay(mesh, scene.camera, kWidth, kHeight, x, y);
      ASSERT_TRUE(hit) << "the GPU covers pixel " << x << "," << y << " but the CPU ray misses";
      glm::vec3 want = expectedColour(scene, mesh, *hit);
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(image.pixel(x, y)[c] - want[c]));
        EXPECT_NEAR(image.pixel(x, y)[c], want[c], tolerance)
            << methodKey(scene.method) << " pixel " << x << "," << y << " channel " << c;
      }
      ++probed;
    }
  (void)t;
  EXPECT_GT(probed, 40);
  std::printf("%s: %d pixels probed, worst difference %.2e\n",
              std::string(methodKey(scene.method)).c_str(), probed, worst);
}

// Tolerance: the GPU interpolates at the pixel centre in float, the CPU in double from the same
// vertices; 2e-3 is half an 8-bit step.
constexpr float kTolerance = 2e-3f;

TEST_F(LightingTest, DiffuseMatchesLambertAtProbedPixels) {
  Scene scene;
  scene.terms = {false, true, false};
  expectPixelsMatchCpu(*this, renderer, scene, render(scene), kTolerance);
}

TEST_F(LightingTest, EveryMethodMatchesTheCpuWithAllTerms) {
  for (Method m : {Method::Flat, Method::Gouraud, Method::Phong, Method::Blinn}) {
    Scene scene;
    scene.method = m;
    scene.level = 6;
    scene.camera.azimuthDeg = -20.0f;
    scene.material.shininess = 12.0f;  // a broad highlight, so many probes sample it
    expectPixelsMatchCpu(*this, renderer, scene, render(scene), kTolerance);
  }
}

TEST_F(LightingTest, DiffuseAttenuationDividesByDistance) {
  for (Attenuation a : {Attenuation::Distance, Attenuation::DistanceSquared}) {
    Scene scene;
    scene.terms = {false, true, false};
    scene.light.attenuation = a;
    scene.light.position = {2.0f, 4.0f, 3.0f};
    expectPixelsMatchCpu(*this, renderer, scene, render(scene), kTolerance);
  }
}

TEST_F(LightingTest, LightBelowThePlaneLeavesOnlyAmbient) {
  // L.N <= 0 everywhere: no diffuse, and no specular either, even where R.V would be large.
  Scene scene;
  scene.model = Model::Plane;
  scene.camera.elevationDeg = 30.0f;
  scene.light.position = {0.0f, 1.0f, 3.0f};  // the plane is at y = 1.575
  scene.material.shininess = 2.0f;
  FloatImage image = render(scene);
  const glm::vec3 ambient = scene.light.Ia * scene.material.ka;
  int covered = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (image.pixel(x, y)[3] > 0.5f) {
        ++covered;
        for (int c = 0; c < 3; ++c) ASSERT_FLOAT_EQ(image.pixel(x, y)[c], ambient[c]);
      }
  EXPECT_GT(covered, 1000);
}

}  // namespace
}  // namespace bumplab
