// The pixel probe's numbers against the pixels the GPU draws: the sum of the terms it reports
// must be the pixel's float value, and the terms must add up to that sum.
#include "renderer/probe.h"
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace bumplab {
namespace {

constexpr int kWidth = 200, kHeight = 120;

class ProbeTest : public ::testing::Test {
 protected:
  FloatImage render(const Scene& scene) {
    RenderTarget target(kWidth, kHeight);
    renderer.draw(scene, target);
    return target.read();
  }

  struct Errors {
    int probed = 0;
    std::vector<float> worst;  // per probed pixel, the largest channel difference
    float at(double fraction) {
      std::sort(worst.begin(), worst.end());
      return worst.empty() ? 0.0f : worst[std::min(worst.size() - 1, std::size_t(fraction * double(worst.size())))];
    }
  };

  // Probes a grid of interior pixels, checking that the terms add up, and returns how far the
  // probe's colour is from the pixel at each.
  Errors probeGrid(const Scene& scene) {
    const FloatImage image = render(scene);
    Errors e;
    for (int y = 4; y < kHeight; y += 5)
      for (int x = 3; x < kWidth; x += 5) {
        if (!test::interiorPixel(image, x, y)) continue;
        const ProbeResult r = prober.probe(renderer, scene, kWidth, kHeight, {x, y});
        EXPECT_TRUE(r.hit) << "the GPU covers pixel " << x << "," << y << " but the probe misses";
        if (!r.hit) continue;
        const glm::vec3 sum = r.terms.ambient + r.terms.diffuse + r.terms.specular;
        float worst = 0.0f;
        for (int c = 0; c < 3; ++c) {
          EXPECT_FLOAT_EQ(sum[c], r.colour[c]) << "the terms do not add up at " << x << "," << y;
          worst = std::max(worst, std::abs(image.pixel(x, y)[c] - r.colour[c]));
        }
        e.worst.push_back(worst);
        ++e.probed;
      }
    std::printf("%s: %d pixels probed; difference to the pixel: median %.2e, 99%% %.2e, worst %.2e\n",
                std::string(methodKey(scene.method)).c_str(), e.probed, double(e.at(0.5)),
                double(e.at(0.99)), double(e.at(1.0)));
    return e;
  }

  GlContext& context = test::headlessContext();  // first: the renderer makes GL objects
  Renderer renderer{test::sourceDir()};
  PixelProber prober{test::sourceDir()};
};

Scene smoothScene(Method m) {
  Scene scene;
  scene.method = m;
  scene.level = 6;
  scene.camera.azimuthDeg = -20.0f;
  scene.material.shininess = 12.0f;  // a broad highlight, so many probes see the specular term
  return scene;
}

// The same tolerance as tests/lighting_test.cpp: the GPU interpolates in float at the pixel
// centre, the probe from the same vertices with the ray cast in double; 2e-3 is half an 8-bit step.
constexpr float kSmoothTolerance = 2e-3f;

TEST_F(ProbeTest, SmoothMethodsMatchEveryProbedPixel) {
  for (Method m : {Method::Flat, Method::Gouraud, Method::Phong, Method::Blinn}) {
    Errors e = probeGrid(smoothScene(m));
    EXPECT_GT(e.probed, 150);
    EXPECT_LE(e.at(1.0), kSmoothTolerance) << methodKey(m);
  }
}

TEST_F(ProbeTest, TermsAreTheEquationsTerms) {
  const Scene scene = smoothScene(Method::Phong);
  const ProbeResult r = prober.probe(renderer, scene, kWidth, kHeight, {kWidth / 2, kHeight / 2});
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.LdotN, glm::dot(r.L, r.N), 1e-6f);
  EXPECT_NEAR(glm::length(r.L), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(r.V), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(r.R), 1.0f, 1e-5f);
  const glm::vec3 ambient = scene.light.Ia * scene.material.ka;
  const glm::vec3 diffuse = scene.light.Ii * scene.material.kd * std::max(r.LdotN, 0.0f);
  const glm::vec3 specular = scene.light.Ii * scene.material.ks * std::pow(std::max(r.RdotV, 0.0f), scene.material.shininess);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(r.terms.ambient[c], ambient[c]);
    EXPECT_NEAR(r.terms.diffuse[c], diffuse[c], 1e-6f);
    EXPECT_NEAR(r.terms.specular[c], specular[c], 1e-6f);
  }
}

TEST_F(ProbeTest, AgreesWithTheTestsOwnRayCast) {
  const Mesh& mesh = renderer.cpuMesh(Model::Teapot, 6);
  const OrbitCamera camera = smoothScene(Method::Phong).camera;
  int hits = 0;
  for (int y = 0; y < kHeight; y += 9)
    for (int x = 0; x < kWidth; x += 9) {
      auto mine = castPixelRay(mesh, camera, kWidth, kHeight, x, y);
      auto theirs = test::castPixelRay(mesh, camera, kWidth, kHeight, x, y);
      ASSERT_EQ(bool(mine), bool(theirs)) << x << "," << y;
      if (!mine) continue;
      ++hits;
      EXPECT_EQ(mine->triangle, theirs->triangle);
      EXPECT_LT(glm::distance(mine->barycentric, theirs->barycentric), 1e-5f);
    }
  EXPECT_GT(hits, 30);
}

TEST_F(ProbeTest, BackgroundIsAMiss) {
  const ProbeResult r = prober.probe(renderer, Scene{}, kWidth, kHeight, {1, 1});
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(probeJson(r), "{\"pixel\": [1, 1], \"method\": \"phong\", \"hit\": false}");
}

// Normal mapping reads the map through mipmapped trilinear filtering; the probe rebuilds the mip
// chain and the level of detail (renderer/probe.cpp), leaving the GPU's own rounding of its mip
// levels and filter weights, which the bumped normal amplifies by depthScale / mapStrength (8 for
// the bricks). Measured on llvmpipe at 200x120: median 4e-4, 99th percentile 1.1e-2, worst 3.2e-2.
constexpr float kBumpMedianTolerance = 2e-3f, kBumpTolerance99 = 2e-2f, kBumpWorstTolerance = 5e-2f;

TEST_F(ProbeTest, NormalMappingMatchesWithinTextureFiltering) {
  for (TbnFrame frame : {TbnFrame::General, TbnFrame::Orthonormal}) {
    Scene scene = smoothScene(Method::Normal);
    scene.bumps.frame = frame;
    Errors e = probeGrid(scene);
    EXPECT_GT(e.probed, 150);
    EXPECT_LE(e.at(0.5), kBumpMedianTolerance);
    EXPECT_LE(e.at(0.99), kBumpTolerance99);
    EXPECT_LE(e.at(1.0), kBumpWorstTolerance);
  }
}

TEST_F(ProbeTest, ParallaxMethodsMatchWithinTextureFiltering) {
  for (Method m : {Method::Parallax, Method::OffsetLimited}) {
    Errors e = probeGrid(smoothScene(m));
    EXPECT_LE(e.at(0.5), kBumpMedianTolerance) << methodKey(m);
    EXPECT_LE(e.at(0.99), kBumpTolerance99) << methodKey(m);
  }
}

// The marching methods decide per layer, and self-shadowing is all or nothing: where the GPU's
// filtered depth and the probe's fall on two sides of a layer, the two settle a layer apart. Most
// pixels still match to the 8-bit step.
TEST_F(ProbeTest, MarchingMethodsMatchAtMostPixels) {
  for (Method m : {Method::Steep, Method::Pom, Method::Relief}) {
    Errors e = probeGrid(smoothScene(m));
    EXPECT_LE(e.at(0.5), kBumpMedianTolerance) << methodKey(m);
    EXPECT_LE(e.at(0.9), kBumpTolerance99) << methodKey(m);
  }
}

// The model matrix (a non-uniform scale, a mirror) and the common mistakes change what the
// shaders compute; the probe follows each.
TEST_F(ProbeTest, FollowsTheModelMatrixAndTheMistakes) {
  struct Case {
    const char* name;
    Method method;
    glm::vec3 scale;
    Mistakes mistakes;
  };
  const Case cases[] = {
      {"squashed", Method::Phong, {1.0f, 0.6f, 1.3f}, {}},
      {"mirrored", Method::Blinn, {-1.0f, 1.0f, 1.0f}, {}},
      {"mirrored flat", Method::Flat, {-1.0f, 1.0f, 1.0f}, {}},
      {"squashed gouraud", Method::Gouraud, {1.0f, 0.6f, 1.3f}, {}},
      {"model-matrix normals", Method::Phong, {1.0f, 0.6f, 1.3f}, {false, false, true, false}},
      {"specular leak", Method::Phong, {1.0f, 1.0f, 1.0f}, {false, false, false, true}},
      {"mirrored bumps", Method::Normal, {-1.0f, 1.0f, 1.0f}, {}},
      {"no handedness", Method::Normal, {-1.0f, 1.0f, 1.0f}, {true, false, false, false}},
      {"no Gram-Schmidt", Method::Normal, {1.0f, 0.6f, 1.3f}, {false, true, false, false}},
  };
  for (const Case& c : cases) {
    Scene scene = smoothScene(c.method);
    scene.scale = c.scale;
    scene.mistakes = c.mistakes;
    if (c.mistakes.skipGramSchmidt) scene.bumps.frame = TbnFrame::Orthonormal;
    if (c.mistakes.specularLeak) scene.light.position = {2.7f, -1.0f, -6.8f};  // behind the teapot, facing the eye
    Errors e = probeGrid(scene);
    EXPECT_GT(e.probed, 100) << c.name;
    if (c.mistakes.specularLeak) {  // the case is not vacuous: highlights where L·N <= 0
      int leaks = 0;
      for (int y = 4; y < kHeight; y += 5)
        for (int x = 3; x < kWidth; x += 5) {
          const ProbeResult r = prober.probe(renderer, scene, kWidth, kHeight, {x, y});
          leaks += r.hit && r.LdotN <= 0.0f && r.terms.specular.x > 1e-3f;
        }
      EXPECT_GT(leaks, 5);
    }
    if (usesMaps(c.method)) {
      EXPECT_LE(e.at(0.5), kBumpMedianTolerance) << c.name;
      EXPECT_LE(e.at(0.99), kBumpTolerance99) << c.name;
    } else {
      EXPECT_LE(e.at(1.0), kSmoothTolerance) << c.name;
    }
  }
}

TEST_F(ProbeTest, BumpNumbersAreReported) {
  Scene scene = smoothScene(Method::Parallax);
  const ProbeResult r = prober.probe(renderer, scene, kWidth, kHeight, {kWidth / 2, kHeight / 2});
  ASSERT_TRUE(r.hit && r.bump);
  EXPECT_TRUE(r.bump->generalInverse);
  EXPECT_GT(glm::length(r.bump->offset), 0.0f);
  EXPECT_NEAR(glm::length(r.bump->bumpedNormal), 1.0f, 1e-5f);
  EXPECT_GT(r.bump->mapNormal.z, 0.5f);  // a normal map is mostly blue
  const std::string json = probeJson(r);
  for (const char* key : {"\"bump\"", "\"map_normal\"", "\"offset\"", "\"L_tangent\"", "\"sum\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::vector<std::string> lines = probeLines(r);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) { return l.find("parallax offset") == 0; }));
}

TEST_F(ProbeTest, RenderStatsCarryTheProbe) {
  const auto dir = test::scratchDir("probe-cli");
  auto r = test::runBumplab("render --size 320x180 --overlay tbn,vectors,wireframe,light --probe 160,90 --stats --out " +
                            (dir / "p.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"probe\": {\"pixel\": [160, 90], \"method\": \"phong\", \"hit\": true"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"nan\": 0, \"inf\": 0"), std::string::npos) << r.output;
  r = test::runBumplab("render --size 320x180 --probe 320,10 --out " + (dir / "q.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("outside the 320x180 image"), std::string::npos) << r.output;
  r = test::runBumplab("render --overlay tbn,arrows --out " + (dir / "q.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("unknown overlay 'arrows'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bumplab
