// Where methods fail, asserted: no NaN or Inf anywhere in a small sweep of the hard cases for any
// method, no specular light through a surface lit from behind, and every method within its stated
// error bound inside its declared valid range of view angles.
#include "lessons/runner/stability_command.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bumplab {
namespace {

constexpr Method kAll[] = {Method::Flat,     Method::Gouraud,       Method::Phong, Method::Blinn,
                           Method::Normal,   Method::Parallax,      Method::OffsetLimited,
                           Method::Steep,    Method::Pom,           Method::Relief, Method::Displaced};
constexpr Method kBumps[] = {Method::Normal, Method::Parallax, Method::OffsetLimited, Method::Steep,
                             Method::Pom,    Method::Relief,   Method::Displaced};

class Stability : public ::testing::Test {
 protected:
  GlContext& context = test::headlessContext();
  Renderer renderer{test::sourceDir()};
  ReferenceCache cache{test::scratchDir("stability-cache")};
  // The quick command's plane setup (the declared ranges were measured at 320x180; the plane's
  // references are cheap at the full level), coarser teapot references.
  StabilitySweeps sweeps{renderer, cache, StabilitySetup{240, 135, 2, 128, 512}};
};

void expectFinite(const std::vector<StabilitySample>& samples, const char* sweep) {
  ASSERT_FALSE(samples.empty()) << sweep;
  for (const StabilitySample& s : samples) EXPECT_EQ(s.nonFinite, 0) << sweep << ": " << s.method << " at " << s.label;
}

TEST_F(Stability, NoNanOrInfForAnyMethod) {
  expectFinite(sweeps.viewAngle(Model::Plane, {0.0f, 89.9f}, kAll), "plane view angle");
  expectFinite(sweeps.lightAngle({-45.0f, 0.0f}, kAll), "light below the surface");
  expectFinite(sweeps.poles(kAll), "poles");
  expectFinite(sweeps.depthScale({0.0f, 2.0f}, kBumps), "depth scale");
  expectFinite(sweeps.layers({1, 256}, std::vector<Method>{Method::Steep, Method::Pom, Method::Relief}), "layers");
  expectFinite(sweeps.brokenMaps(std::vector<Method>{Method::Normal, Method::Pom}), "broken maps");
}

TEST_F(Stability, NoSpecularThroughTheSurface) {
  for (const StabilitySample& s : sweeps.specularLeak({-1.0f, -5.0f, -60.0f}, kAll)) {
    if (s.method == "displaced") continue;  // the true bumps may face a light below the mean plane
    EXPECT_EQ(s.value, 0.0) << s.method << ", light at " << s.label << " degrees";
  }
}

TEST_F(Stability, EachMethodWithinItsBoundInsideItsDeclaredRange) {
  for (const ValidRange& v : declaredViewRanges()) {
    const Method m[] = {v.method};
    for (const StabilitySample& s : sweeps.viewAngle(Model::Plane, {0.0f, v.maxViewAngleDeg / 2, v.maxViewAngleDeg}, m)) {
      EXPECT_LE(s.value, kErrorBound) << s.method << " at " << s.label << " degrees from the normal";
      EXPECT_EQ(s.nonFinite, 0) << s.method;
    }
  }
}

TEST_F(Stability, InteriorRmseLeavesOutBackgroundAndEdges) {
  FloatImage a{3, 1, {0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 0.5f}}, b{3, 1, {0.5f, 0.5f, 0.5f, 0, 1, 1, 1, 1, 0, 0, 0, 1}};
  EXPECT_EQ(interiorRmse(a, b), 0.0);  // they differ only where one does not cover fully
  b.rgba[4] = 0.0f;
  EXPECT_NEAR(interiorRmse(a, b), std::sqrt(1.0 / 3.0), 1e-9);
}

}  // namespace
}  // namespace bumplab
