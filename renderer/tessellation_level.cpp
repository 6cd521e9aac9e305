#include "renderer/tessellation_level.h"

#include "renderer/mesh.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bumplab {

namespace {

// Screen position in pixels, or nothing for a point behind the eye or well outside the image.
struct Projector {
  glm::mat4 viewProjection;
  int width, height;
  bool toPixels(glm::vec3 p, glm::dvec2& out) const {
    glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
    if (c.w <= 1e-4f) return false;
    const double x = c.x / c.w, y = c.y / c.w;
    if (std::abs(x) > 1.1 || std::abs(y) > 1.1) return false;
    out = {(x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height};
    return true;
  }
  // How far the drawn point `drawn` lies from the true `exact` on screen (0 when out of view).
  double pixels(glm::vec3 exact, glm::vec3 drawn) const {
    glm::dvec2 a, b;
    if (!toPixels(exact, a) || !toPixels(drawn, b)) return 0.0;
    return glm::length(a - b);
  }
};

// Largest chord error of one patch; stops early once above `stopAbove`.
double patchChordPixels(const BezierPatch& patch, int level, const Projector& proj, double stopAbove) {
  const float h = 1.0f / float(level);
  std::vector<glm::vec3> grid(size_t(level + 1) * size_t(level + 1));
  for (int j = 0; j <= level; ++j)
    for (int i = 0; i <= level; ++i) grid[size_t(j * (level + 1) + i)] = evaluatePatch(patch, float(i) * h, float(j) * h).P;
  auto at = [&](int i, int j) { return grid[size_t(j * (level + 1) + i)]; };
  auto exact = [&](float u, float v) { return evaluatePatch(patch, u, v).P; };
  double worst = 0.0;
  for (int j = 0; j < level; ++j) {
    for (int i = 0; i < level; ++i) {
      const float u = float(i) * h, v = float(j) * h;
      // The quad's centre lies on the diagonal both triangles share; edges on their sides.
      worst = std::max(worst, proj.pixels(exact(u + 0.5f * h, v + 0.5f * h), 0.5f * (at(i, j) + at(i + 1, j + 1))));
      worst = std::max(worst, proj.pixels(exact(u + 0.5f * h, v), 0.5f * (at(i, j) + at(i + 1, j))));
      worst = std::max(worst, proj.pixels(exact(u, v + 0.5f * h), 0.5f * (at(i, j) + at(i, j + 1))));
      if (j == level - 1)
        worst = std::max(worst, proj.pixels(exact(u + 0.5f * h, 1.0f), 0.5f * (at(i, level) + at(i + 1, level))));
      if (i == level - 1)
        worst = std::max(worst, proj.pixels(exact(1.0f, v + 0.5f * h), 0.5f * (at(level, j) + at(level, j + 1))));
    }
    if (worst > stopAbove) return worst;
  }
  return worst;
}

double chordError(const BezierSurface& surface, int level, const OrbitCamera& camera, int width, int height,
                  double stopAbove) {
  const Projector proj{projectionMatrix(camera, float(width) / float(height)) * viewMatrix(camera), width, height};
  double worst = 0.0;
  for (const BezierPatch& patch : surface.patches) {
    worst = std::max(worst, patchChordPixels(patch, level, proj, stopAbove));
    if (worst > stopAbove) break;
  }
  return worst;
}

}  // namespace

double chordErrorPixels(const BezierSurface& surface, int level, const OrbitCamera& camera, int width,
                        int height) {
  return chordError(surface, level, camera, width, height, std::numeric_limits<double>::infinity());
}

int chooseLevel(const BezierSurface& surface, const OrbitCamera& camera, int width, int height,
                double boundPixels, int maxLevel) {
  auto fits = [&](int level) { return chordError(surface, level, camera, width, height, boundPixels) < boundPixels; };
  // Chord error shrinks as 1/level^2 (the second derivative over the squared step), so one
  // measurement at level 8 predicts the level; a short walk from there makes it exact. Cheap
  // enough to run every frame while the camera orbits.
  constexpr int kProbe = 8;
  const double e = chordErrorPixels(surface, kProbe, camera, width, height);
  int level = std::clamp(int(std::ceil(kProbe * std::sqrt(e / boundPixels))), 1, maxLevel);
  if (fits(level)) {
    while (level > 1 && fits(level - 1)) --level;
  } else {
    while (level < maxLevel && !fits(level)) ++level;
  }
  return level;
}

namespace {

// Longest quad edge on screen, in pixels, over the quads in view at `level`.
double longestQuadEdgePixels(const BezierSurface& surface, int level, const OrbitCamera& camera, int width,
                             int height) {
  const Projector proj{projectionMatrix(camera, float(width) / float(height)) * viewMatrix(camera), width, height};
  double longest = 0.0;
  for (const BezierPatch& patch : surface.patches) {
    const float h = 1.0f / float(level);
    for (int j = 0; j <= level; ++j)
      for (int i = 0; i <= level; ++i) {
        const glm::vec3 p = evaluatePatch(patch, float(i) * h, float(j) * h).P;
        if (i < level) longest = std::max(longest, proj.pixels(p, evaluatePatch(patch, float(i + 1) * h, float(j) * h).P));
        if (j < level) longest = std::max(longest, proj.pixels(p, evaluatePatch(patch, float(i) * h, float(j + 1) * h).P));
      }
  }
  return longest;
}

}  // namespace

int chooseDisplacedLevel(const BezierSurface& surface, const OrbitCamera& camera, int width, int height,
                         int texelsPerPatch, double boundPixels) {
  // Edges shrink as 1/level: measure at one level and scale.
  constexpr int kProbeLevel = 32;
  const double edge = longestQuadEdgePixels(surface, kProbeLevel, camera, width, height);
  const int micropolygons = int(std::ceil(edge * kProbeLevel / boundPixels));
  const int smooth = chooseLevel(surface, camera, width, height, boundPixels, kMaxMeshLevel);
  return std::clamp(std::max(smooth, std::min(micropolygons, texelsPerPatch)), 1, kMaxLevel);
}

}  // namespace bumplab
