#include "lessons/runner/stability_command.h"

#include "lessons/runner/render_command.h"
#include "renderer/data_dir.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace bumplab {

CLI::App* addStabilityCommand(CLI::App& app, StabilityOptions& o) {
  CLI::App* c = app.add_subcommand("stability", "where methods fail: sweeps to CSV, stability.png, report.md");
  c->add_option("--out", o.out, "output folder")->required()->type_name("DIR");
  c->add_flag("--quick", o.quick, "fewer points, smaller images, coarser references");
  c->add_option("--cache", o.cache, "folder for reference images, reused across runs (default DIR/reference-cache)")
      ->type_name("DIR");
  c->add_flag("--no-charts", o.noCharts, "write the CSV files and report only");
  addBackendOption(*c, o.backend);
  return c;
}

namespace {

constexpr float kPlaneCameraDistance = 5.0f;
constexpr int kDisplacedLevel = 128;  // displaced as a method in the sweeps: a coarser truth
// One dent a patch is deep for the teapot's patches: at 0.2 no parallax method gets near the
// bound anywhere (the depth sweep shows how it grows), so the teapot's views use 0.05.
constexpr float kTeapotDentDepth = 0.05f;

// The dent map (d = 1 at a patch's centre, 0 around it) keeps the surface where it is around the
// dent, and the image resolves it: the error is the method's, not the parallax methods' known
// inability to move the base surface or the filtering of a minified map.
Scene dentScene() {
  Scene s;
  s.bumps.maps = "dent";
  s.bumps.depthScale = 0.2f;
  return s;
}

Scene planeScene(float degreesFromNormal) {
  Scene s = dentScene();
  s.model = Model::Plane;
  s.level = 8;
  s.camera.distance = kPlaneCameraDistance;
  s.camera.azimuthDeg = 0.0f;
  s.camera.elevationDeg = 90.0f - degreesFromNormal;
  return s;
}

// A light far away (no attenuation by default), so L is nearly the same over the whole plane and
// "below the surface" means L.N <= 0 at every pixel.
glm::vec3 distantLight(float elevationDeg) {
  const float e = glm::radians(elevationDeg), az = glm::radians(30.0f);
  return kTeapotCentre + 60.0f * glm::vec3(std::sin(az) * std::cos(e), std::sin(e), std::cos(az) * std::cos(e));
}

std::string degrees(float d) {
  std::ostringstream s;
  s << d;
  return s.str();
}

}  // namespace

double interiorRmse(const FloatImage& a, const FloatImage& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("interiorRmse: sizes differ");
  std::vector<float> pa, pb;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (a.pixel(x, y)[3] >= 0.999f && b.pixel(x, y)[3] >= 0.999f) {
        pa.insert(pa.end(), a.pixel(x, y), a.pixel(x, y) + 3);
        pb.insert(pb.end(), b.pixel(x, y), b.pixel(x, y) + 3);
      }
  if (pa.empty()) return 0.0;  // nothing in view (a plane seen exactly edge-on)
  const int n = int(pa.size() / 3);
  return rmse({n, 1, 3, pa.data()}, {n, 1, 3, pb.data()});
}

FloatImage StabilitySweeps::reference(Scene scene) {
  scene.method = Method::Displaced;
  scene.level = scene.model == Model::Plane ? setup_.planeReferenceLevel : setup_.teapotReferenceLevel;
  return cache_.get(renderer_, scene, setup_.width, setup_.height, setup_.supersample);
}

StabilitySample StabilitySweeps::sample(const Scene& scene, const FloatImage& ref, const Point& p, std::string method) {
  const FloatImage image = renderImage(renderer_, scene, setup_.width, setup_.height, setup_.supersample);
  const ImageStats stats = measure(image);
  return {std::move(method), p.x, p.label, interiorRmse(ref, image), stats.nanCount + stats.infCount};
}

std::vector<StabilitySample> StabilitySweeps::run(const std::vector<Point>& points, std::span<const Method> methods) {
  std::vector<StabilitySample> out;
  for (const Point& p : points) {
    const FloatImage ref = reference(p.scene);
    for (Method m : methods) {
      Scene s = p.scene;
      s.method = m;
      if (m == Method::Displaced) s.level = kDisplacedLevel;
      else if (s.model == Model::Teapot) s.level = std::max(autoLevel(renderer_, s, setup_.width, setup_.height), 8);
      out.push_back(sample(s, ref, p, std::string(methodKey(m))));
    }
  }
  return out;
}

std::vector<StabilitySample> StabilitySweeps::viewAngle(Model model, const std::vector<float>& angles,
                                                        std::span<const Method> methods) {
  std::vector<Point> points;
  for (float a : angles) {
    Scene s = model == Model::Plane ? planeScene(a) : dentScene();
    if (model == Model::Teapot) {
      s.camera.elevationDeg = 90.0f - a;  // a from the lid's axis
      s.bumps.depthScale = kTeapotDentDepth;
    }
    points.push_back({a, degrees(a), s});
  }
  return run(points, methods);
}

std::vector<StabilitySample> StabilitySweeps::lightAngle(const std::vector<float>& elevations,
                                                         std::span<const Method> methods) {
  std::vector<Point> points;
  for (float e : elevations) {
    Scene s = planeScene(45.0f);
    s.light.position = distantLight(e);
    points.push_back({e, degrees(e), s});
  }
  return run(points, methods);
}

std::vector<StabilitySample> StabilitySweeps::specularLeak(const std::vector<float>& elevations,
                                                           std::span<const Method> methods) {
  std::vector<StabilitySample> out;
  for (float e : elevations) {
    Scene s = planeScene(45.0f);
    s.light.position = distantLight(e);
    s.terms = {false, false, true};
    s.background = glm::vec3(0.0f);  // so that edge pixels cannot read as specular
    for (Method m : methods) {
      s.method = m;
      s.level = m == Method::Displaced ? kDisplacedLevel : 8;
      const FloatImage image = renderImage(renderer_, s, setup_.width, setup_.height, 1);
      double largest = 0.0;
      for (size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        if (image.rgba[i + 3] > 0.0f)
          largest = std::max({largest, double(image.rgba[i]), double(image.rgba[i + 1]), double(image.rgba[i + 2])});
      const ImageStats stats = measure(image);
      out.push_back({std::string(methodKey(m)), e, degrees(e), largest, stats.nanCount + stats.infCount});
    }
  }
  return out;
}

std::vector<StabilitySample> StabilitySweeps::depthScale(const std::vector<float>& scales,
                                                         std::span<const Method> methods) {
  std::vector<Point> points;
  for (float d : scales) {
    Scene s = dentScene();
    s.bumps.depthScale = d;
    points.push_back({d, degrees(d), s});
  }
  return run(points, methods);
}

std::vector<StabilitySample> StabilitySweeps::layers(const std::vector<int>& counts, std::span<const Method> methods) {
  std::vector<StabilitySample> out;
  for (int n : counts) {
    Scene s = planeScene(70.0f);
    s.bumps.minLayers = s.bumps.maxLayers = n;
    s.bumps.pixelsPerLayer = 0.0f;  // exactly n layers: the stair steps are the point
    std::vector<Point> one{{double(n), std::to_string(n), s}};
    for (StabilitySample& x : run(one, methods)) out.push_back(std::move(x));
  }
  return out;
}

std::vector<StabilitySample> StabilitySweeps::level(const std::vector<int>& levels, std::span<const Method> methods) {
  std::vector<StabilitySample> out;
  Scene smooth;
  smooth.bumps.depthScale = 0.0f;  // the displaced surface at depth 0: the exact teapot
  const Point p{0, "", smooth};
  Scene ref = smooth;
  ref.method = Method::Displaced;
  ref.level = std::min(setup_.teapotReferenceLevel, 256);  // smooth: converged long before
  const FloatImage truth = cache_.get(renderer_, ref, setup_.width, setup_.height, setup_.supersample);
  for (int l : levels)
    for (Method m : methods) {
      Scene s = smooth;
      s.method = m;
      s.level = l;
      out.push_back(sample(s, truth, {double(l), std::to_string(l), s}, std::string(methodKey(m))));
    }
  return out;
}

std::vector<StabilitySample> StabilitySweeps::poles(std::span<const Method> methods) {
  Scene top = dentScene(), bottom = dentScene();
  top.bumps.depthScale = bottom.bumps.depthScale = kTeapotDentDepth;
  top.camera = {0.0f, 89.9f, 5.0f};
  top.light.position = {0.0f, 9.0f, 0.1f};
  bottom.camera = {0.0f, -89.9f, 5.0f};
  bottom.light.position = {0.0f, -6.0f, 0.1f};
  return run({{0, "lid knob's pole", top}, {1, "bottom's pole", bottom}}, methods);
}

std::vector<StabilitySample> StabilitySweeps::frames(const std::vector<float>& azimuths) {
  std::vector<StabilitySample> out;
  for (float az : azimuths) {
    Scene s;
    s.bumps.maps = "stones";
    s.bumps.tiles = 1.0f;  // one tile a patch: the map resolved, so the frame decides the error
    s.bumps.depthScale = 0.03f;
    s.camera.azimuthDeg = az;
    const FloatImage ref = reference(s);
    s.method = Method::Normal;
    s.level = std::max(autoLevel(renderer_, s, setup_.width, setup_.height), 8);
    for (TbnFrame f : {TbnFrame::Orthonormal, TbnFrame::General}) {
      s.bumps.frame = f;
      out.push_back(sample(s, ref, {az, degrees(az), s}, "normal-" + std::string(frameKey(f))));
    }
  }
  return out;
}

std::vector<StabilitySample> StabilitySweeps::brokenMaps(std::span<const Method> methods) {
  // Measured against the same method with the right map: the error the broken map adds.
  const std::string maps = (dataDir() / "media" / "maps").string();
  Scene bump = planeScene(30.0f);
  bump.bumps.maps = "bump";
  Scene badBlue = bump;
  badBlue.bumps.normalMapFile = maps + "/bad_blue_normal.png";
  badBlue.bumps.depthMapFile = maps + "/bump_depth.png";
  badBlue.bumps.mapStrength = 0.2f;  // the bump set's
  badBlue.bumps.tiles = 1.0f;
  Scene bricks;  // the teapot with the shipped (OpenGL) bricks
  Scene dx = bricks;
  dx.bumps.normalMapFile = maps + "/bricks_normal_dx.png";
  dx.bumps.depthMapFile = maps + "/bricks_depth.png";
  dx.bumps.mapStrength = 0.06f;
  dx.bumps.tiles = 2.0f;
  Scene dxRight = dx;
  dxRight.bumps.greenDown = true;
  struct Case {
    Point p;
    Scene right;
  };
  const Case cases[] = {
      {{0, "blue < 128 (bad_blue)", badBlue}, bump},
      {{1, "DirectX map read as DirectX", dxRight}, bricks},
      {{2, "DirectX map read as OpenGL", dx}, bricks},
  };
  std::vector<StabilitySample> out;
  for (const Case& c : cases)
    for (Method m : methods) {
      Scene s = c.p.scene, right = c.right;
      s.method = right.method = m;
      if (s.model == Model::Teapot) s.level = right.level = std::max(autoLevel(renderer_, s, setup_.width, setup_.height), 8);
      const FloatImage ref = renderImage(renderer_, right, setup_.width, setup_.height, setup_.supersample);
      out.push_back(sample(s, ref, c.p, std::string(methodKey(m))));
    }
  return out;
}

std::span<const ValidRange> declaredViewRanges() {
  // Measured (320x180): normal within to 55, offset-limited to 65, parallax and steep to 75, POM,
  // relief and displaced (level 128) to 88 degrees. Declared a step inside, so that the tests'
  // smaller images keep them.
  static constexpr ValidRange ranges[] = {
      {Method::Normal, 45.0f}, {Method::OffsetLimited, 55.0f}, {Method::Parallax, 65.0f},
      {Method::Steep, 70.0f},  {Method::Pom, 85.0f},           {Method::Relief, 85.0f},
      {Method::Displaced, 85.0f},
  };
  return ranges;
}

// --- the command ---

namespace {

struct SweepInfo {
  std::string name, title, xLabel, yLabel;
  double bound;  // the stated error bound (0: none, the chart draws no line)
  std::vector<StabilitySample> samples;
};

void writeSweep(const std::filesystem::path& dir, const SweepInfo& s) {
  CsvTable csv({"sweep", "method", "x", "label", "value", "nonfinite", "bound", "x_label", "y_label", "title"});
  for (const StabilitySample& x : s.samples)
    csv.add({s.name, x.method, fixed(x.x, 3), x.label, fixed(x.value, 6), std::to_string(x.nonFinite), fixed(s.bound, 4),
             s.xLabel, s.yLabel, s.title});
  csv.write(dir / ("sweep-" + s.name + ".csv"));
}

// For one method in one sweep: where it stays within the bound (and free of NaN/Inf), and where
// it breaks.
std::string rangeText(const SweepInfo& s, const std::string& method) {
  std::vector<const StabilitySample*> v;
  for (const StabilitySample& x : s.samples)
    if (x.method == method) v.push_back(&x);
  if (v.empty()) return "";
  std::int64_t nonFinite = 0;
  std::vector<bool> good;
  for (const StabilitySample* x : v) {
    nonFinite += x->nonFinite;
    good.push_back(x->value <= s.bound && x->nonFinite == 0);
  }
  auto at = [](const StabilitySample* x) { return x->label + " (" + fixed(x->value, 4) + (x->nonFinite ? ", NaN/Inf" : "") + ")"; };
  // The longest run of points within the bound.
  size_t bestStart = 0, bestLength = 0;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j < v.size() && good[j]) ++j;
    if (j - i > bestLength) {
      bestStart = i;
      bestLength = j - i;
    }
    i = j + 1;
  }
  std::ostringstream t;
  t << "- **" << method << "**: ";
  if (bestLength == v.size()) {
    const auto worst = *std::max_element(v.begin(), v.end(), [](auto a, auto b) { return a->value < b->value; });
    t << "within the bound over the whole sweep (largest " << at(worst) << ")";
  } else if (bestLength == 0) {
    const auto best = *std::min_element(v.begin(), v.end(), [](auto a, auto b) { return a->value < b->value; });
    t << "never within the bound (smallest " << at(best) << ")";
  } else {
    if (bestLength == 1) t << "within the bound only at " << v[bestStart]->label << "; over it at";
    else t << "within the bound from " << v[bestStart]->label << " to " << v[bestStart + bestLength - 1]->label << "; over it at";
    for (size_t i = 0; i < v.size(); ++i)
      if (!good[i]) t << " " << at(v[i]);
  }
  t << "; NaN/Inf pixels: " << nonFinite << "\n";
  return t.str();
}

}  // namespace

int runStability(const StabilityOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const std::filesystem::path out = o.out;
  std::filesystem::create_directories(out);
  returnLargeBuffersToTheSystem();
  auto context = createHeadlessContext(o.backend);
  Renderer renderer(dataDir());
  ReferenceCache cache(o.cache.empty() ? out / "reference-cache" : std::filesystem::path(o.cache));
  StabilitySetup setup;
  if (o.quick) setup = {240, 135, 2, 256, 512};
  StabilitySweeps sweeps(renderer, cache, setup);

  const std::vector<Method> bumps = {Method::Phong, Method::Normal, Method::Parallax, Method::OffsetLimited,
                                     Method::Steep,  Method::Pom,    Method::Relief,   Method::Displaced};
  const std::vector<Method> all = {Method::Flat,  Method::Gouraud, Method::Phong, Method::Blinn,
                                   Method::Normal, Method::Parallax, Method::OffsetLimited, Method::Steep,
                                   Method::Pom,   Method::Relief,  Method::Displaced};
  const std::vector<Method> marching = {Method::Steep, Method::Pom, Method::Relief};
  const bool q = o.quick;
  auto pick = [q](std::vector<float> full, std::vector<float> quick) { return q ? quick : full; };
  const std::string rmse = "error (RMSE inside the silhouette, linear RGB)";

  std::vector<SweepInfo> all_sweeps;
  auto add = [&](SweepInfo s) {
    std::fprintf(stderr, "sweep %-14s done (%.0f s)\n", s.name.c_str(),
                 std::chrono::duration<double>(Clock::now() - started).count());
    writeSweep(out, s);
    all_sweeps.push_back(std::move(s));
  };
  add({"view-plane", "View angle, flat patch (dent map, depth 0.2)", "degrees from the normal", rmse, kErrorBound,
       sweeps.viewAngle(Model::Plane, pick({0, 15, 30, 45, 55, 65, 75, 80, 85, 88, 89.9f}, {0, 45, 70, 85, 89.9f}), bumps)});
  add({"view-teapot", "View angle, teapot (dent map, depth 0.05)", "degrees from the lid's axis (90 - elevation)", rmse,
       kTeapotErrorBound, sweeps.viewAngle(Model::Teapot, pick({0.1f, 30, 60, 75, 85, 89.9f}, {0.1f, 60, 89.9f}), bumps)});
  add({"light", "Light angle, flat patch at 45 degrees (dent)", "light elevation above the surface (degrees)", rmse,
       kErrorBound, sweeps.lightAngle(pick({90, 60, 30, 15, 5, 0, -5, -15, -45}, {60, 15, 0, -15}), bumps)});
  add({"specular-leak", "Specular alone, light below the surface", "light elevation (degrees)",
       "largest specular value on the surface", 0.0, sweeps.specularLeak(pick({-1, -5, -20, -60}, {-1, -20}), all)});
  add({"depth", "Depth scale, teapot (dent map)", "depth scale s (world units)", rmse, kTeapotErrorBound,
       sweeps.depthScale(pick({0, 0.02f, 0.05f, 0.08f, 0.12f, 0.2f, 0.5f, 1.0f, 2.0f}, {0, 0.05f, 0.2f, 2.0f}), bumps)});
  add({"layers", "Layer count, flat patch at 70 degrees (dent)", "layers (min = max)", rmse, kErrorBound,
       sweeps.layers(q ? std::vector{1, 4, 16, 64} : std::vector{1, 2, 4, 8, 16, 32, 64, 128, 256}, marching)});
  add({"level", "Tessellation level, smooth teapot", "level (N x N quads a patch)", rmse, kErrorBound,
       sweeps.level(q ? std::vector{2, 4, 8, 16, 32} : std::vector{1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 64},
                    std::vector<Method>{Method::Flat, Method::Gouraud, Method::Phong})});
  add({"poles", "The teapot's degenerate poles (dent, depth 0.05)", "", rmse, kTeapotErrorBound, sweeps.poles(all)});
  add({"frame", "TBN frame on stretched patches (stones, 1 tile, depth 0.03)", "camera azimuth (degrees)", rmse, 0.0,
       sweeps.frames(pick({0, 30, 90, 150, 210}, {30, 90}))});
  add({"maps", "Broken maps: error added against the right map", "", rmse, kErrorBound,
       sweeps.brokenMaps(std::vector<Method>{Method::Normal, Method::Parallax, Method::Steep, Method::Pom, Method::Relief})});

  // The report: the bound, and per sweep and method the range within it and where it breaks.
  std::ostringstream r;
  r << "# bumplab stability" << (q ? " (quick)" : "") << ": where methods break\n\n";
  r << "Context: " << context->description() << ". Images " << setup.width << "x" << setup.height << ", "
    << setup.supersample << "x" << setup.supersample << " samples per pixel, against the displaced surface at level "
    << setup.teapotReferenceLevel << " (teapot) / " << setup.planeReferenceLevel
    << " (flat patch). Error: RMSE (linear RGB) over the pixels both images cover fully: a surface seen "
       "edge-on is not diluted by background, and silhouettes, which no parallax method can move, are left "
       "to the bench (which measures the whole frame). Stated bound: **RMSE " << kErrorBound
    << "** on the flat patch's sweeps (a third of what ignoring the dent costs plain Phong head-on), **RMSE "
    << kTeapotErrorBound << "** on the teapot's (its mesh at the chosen level is 0.005 from the exact surface "
       "at depth 0, and its references are coarser); the "
       "specular-leak check: exactly 0). The plane, teapot and depth sweeps use the dent map (d = 1 at each "
       "patch's centre, 0 around it): the surface stays put around the dent and the image resolves it, so "
       "the error is the method's own. Self-shadowing on, as shipped; "
       "the displaced reference has no shadows, so shadowed methods carry that difference too.\n\n";
  r << "Declared valid ranges (the tests assert them), view angle on the flat patch: ";
  for (const ValidRange& v : declaredViewRanges()) r << methodKey(v.method) << " to " << v.maxViewAngleDeg << " deg; ";
  r << "\n\n";
  for (const SweepInfo& s : all_sweeps) {
    r << "## " << s.title << "\n\n";
    std::vector<std::string> methods;
    for (const StabilitySample& x : s.samples)
      if (std::find(methods.begin(), methods.end(), x.method) == methods.end()) methods.push_back(x.method);
    if (s.name == "specular-leak") {
      for (const std::string& m : methods) {
        double leak = 0;
        std::int64_t nonFinite = 0;
        for (const StabilitySample& x : s.samples)
          if (x.method == m) {
            leak = std::max(leak, x.value);
            nonFinite += x.nonFinite;
          }
        r << "- " << m << ": " << (leak == 0 ? "no leak" : "LEAKS, largest specular " + fixed(leak, 4))
          << "; NaN/Inf " << nonFinite << "\n";
      }
    } else if (s.bound > 0) {
      for (const std::string& m : methods) r << rangeText(s, m);
    } else {
      for (const StabilitySample& x : s.samples)
        r << "- " << x.method << " at " << x.label << ": " << fixed(x.value, 4) << (x.nonFinite ? " (NaN/Inf)" : "") << "\n";
    }
    r << "\n";
  }
  r << "Chart: `stability.png`. Data: `sweep-*.csv`. Run time "
    << int(std::chrono::duration<double>(Clock::now() - started).count()) << " s.\n";
  writeText(out / "report.md", r.str());
  const bool charted = o.noCharts || runCharts({"stability", out.string()});
  std::printf("wrote %s/report.md, %zu sweeps (sweep-*.csv)%s\n", o.out.c_str(), all_sweeps.size(),
              o.noCharts ? "" : (charted ? ", stability.png" : " (chart failed)"));
  return charted ? 0 : 1;
}

}  // namespace bumplab
