// Golden images for each shading method and combination of lighting terms.
#include "renderer/renderer.h"
#include "tests/golden.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace bumplab {
namespace {

struct TermCase {
  const char* name;
  LightingTerms terms;
};
constexpr TermCase kTermCases[] = {
    {"all", {true, true, true}},          {"ambient", {true, false, false}},
    {"diffuse", {false, true, false}},    {"specular", {false, false, true}},
    {"ambient-diffuse", {true, true, false}},
};

TEST(Golden, EveryMethodAndTermCombination) {
  test::headlessContext();
  Renderer renderer(test::sourceDir());
  RenderTarget target(192, 108);
  for (Method m : {Method::Flat, Method::Gouraud, Method::Phong, Method::Blinn})
    for (const TermCase& t : kTermCases) {
      Scene scene;
      scene.method = m;
      scene.level = 8;  // fixed: the goldens do not follow changes to the automatic choice
      scene.terms = t.terms;
      renderer.draw(scene, target);
      std::string name = std::string(methodKey(m)) + "-" + t.name;
      EXPECT_EQ(test::compareWithGolden(name, target.read()), "");
    }
}

}  // namespace
}  // namespace bumplab
