// `bumplab stability --out DIR`: where methods fail. Sweeps of view angle (plane and teapot),
// light angle down below the surface (with a specular-leak check), depth scale, layer count and
// tessellation level, the teapot's degenerate poles, the TBN frame on stretched patches, a normal
// map with blue under 128 and a DirectX map read as OpenGL. Each sweep goes to DIR/sweep-*.csv,
// all of them to DIR/stability.png, and each method's valid range to DIR/report.md.
#pragma once
#include "lessons/runner/measure_support.h"
#include "renderer/gl_context.h"

#include <CLI/CLI.hpp>

#include <span>
#include <string>
#include <vector>

namespace bumplab {

struct StabilityOptions {
  std::string out;
  bool quick = false;
  HeadlessBackend backend = HeadlessBackend::OSMesa;
  std::string cache;  // reference images (default DIR/reference-cache)
  bool noCharts = false;
};

CLI::App* addStabilityCommand(CLI::App& app, StabilityOptions& options);
int runStability(const StabilityOptions& options);

// --- the sweeps, for the command and the tests ---

struct StabilitySetup {
  int width = 320, height = 180, supersample = 2;
  int teapotReferenceLevel = 512, planeReferenceLevel = 512;
};

// One measurement: `value` is the error against the displaced reference (RMSE over the pixels
// both images cover fully: a plane seen edge-on is not diluted by background, and silhouettes,
// which no parallax method can move, are the bench's to measure), or for the specular-leak
// sweep the largest specular value on the surface.
struct StabilitySample {
  std::string method;  // a method key, or key-frame for the frame sweep
  double x;            // the swept value (for categories: their index)
  std::string label;   // the x value as the chart and report write it
  double value;
  std::int64_t nonFinite;
};

class StabilitySweeps {
 public:
  StabilitySweeps(Renderer& renderer, ReferenceCache& cache, StabilitySetup setup)
      : renderer_(renderer), cache_(cache), setup_(setup) {}
  // The flat patch (Model::Plane) or the teapot seen at these angles from the normal (the
  // teapot: from the lid's axis), the dent map at depth 0.2.
  std::vector<StabilitySample> viewAngle(Model model, const std::vector<float>& degrees, std::span<const Method> methods);
  // The plane at 45 degrees, a distant light at these elevations above the surface (negative: below).
  std::vector<StabilitySample> lightAngle(const std::vector<float>& elevations, std::span<const Method> methods);
  // Specular term alone, light at or below the plane: any value above 0 is light leaking through.
  std::vector<StabilitySample> specularLeak(const std::vector<float>& elevations, std::span<const Method> methods);
  std::vector<StabilitySample> depthScale(const std::vector<float>& scales, std::span<const Method> methods);
  // min = max = N layers, the plane at 70 degrees (stair steps at few layers).
  std::vector<StabilitySample> layers(const std::vector<int>& counts, std::span<const Method> methods);
  // The smooth teapot against its exact surface: flat and Gouraud at low tessellation.
  std::vector<StabilitySample> level(const std::vector<int>& levels, std::span<const Method> methods);
  // Camera and light straight above the lid knob's pole, and below the bottom's.
  std::vector<StabilitySample> poles(std::span<const Method> methods);
  // Normal mapping, orthonormal against general frame, on stretched patches (stones, one tile).
  std::vector<StabilitySample> frames(const std::vector<float>& azimuths);
  // bad_blue (blue < 128) against the bump map it was made from; the bricks DirectX map read
  // right and read as OpenGL against the OpenGL map: the error each broken map adds.
  std::vector<StabilitySample> brokenMaps(std::span<const Method> methods);

 private:
  struct Point {
    double x;
    std::string label;
    Scene scene;  // the method is set per method
  };
  std::vector<StabilitySample> run(const std::vector<Point>& points, std::span<const Method> methods);
  StabilitySample sample(const Scene& scene, const FloatImage& reference, const Point& p, std::string method);
  FloatImage reference(Scene scene);

  Renderer& renderer_;
  ReferenceCache& cache_;
  StabilitySetup setup_;
};

// RMSE over the pixels both images cover fully (alpha 1), through the shared metric.
double interiorRmse(const FloatImage& a, const FloatImage& b);

// The stated bounds and each method's declared valid range on the plane's view-angle sweep:
// within kErrorBound from 0 degrees up to maxViewAngle (dent map, depth 0.2). The report checks
// them against the measurement; the tests assert them. Phong draws no bumps: it has no range.
inline constexpr double kErrorBound = 0.01;  // RMSE inside the silhouette, linear RGB
// The teapot's sweeps: its mesh at the chosen level already differs from the exact surface by
// about 0.005 at depth 0, and its references are coarser, so twice the plane's bound.
inline constexpr double kTeapotErrorBound = 0.02;
struct ValidRange {
  Method method;
  float maxViewAngleDeg;
};
std::span<const ValidRange> declaredViewRanges();

}  // namespace bumplab
