#include "lessons/runner/bench_command.h"

#include "lessons/runner/measure_support.h"
#include "lessons/runner/render_command.h"
#include "lessons/runner/scene_options.h"
#include "renderer/data_dir.h"
#include "renderer/teapot.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace bumplab {

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& o) {
  CLI::App* c = app.add_subcommand("bench", "speed against accuracy of every method: tradeoff.csv, report.md, charts");
  c->add_option("--out", o.out, "output folder")->required()->type_name("DIR");
  c->add_flag("--quick", o.quick, "fewer views and settings, coarser reference: under two minutes");
  c->add_flag("--tiny", o.tiny, "one view, a handful of settings: seconds (what the tests run)");
  c->add_option_function<std::string>(
       "--size", [&o](const std::string& t) { parseSize("--size", t, o.width, o.height); },
       "image size (default 480x270; --quick 320x180, --tiny 160x90)")
      ->type_name("WxH");
  c->add_option("--cache", o.cache, "folder for reference images, reused across runs (default DIR/reference-cache)")
      ->type_name("DIR");
  c->add_flag("--no-charts", o.noCharts, "write the CSV and report only");
  addBackendOption(*c, o.backend);
  return c;
}

namespace {

using Clock = std::chrono::steady_clock;

struct BenchView {
  const char* name;
  float azimuth, elevation, distance;
};

// The views errors are averaged over. Grazing angles are where the parallax family differs most
// (and where basic parallax fails): eye level with the lid, and looking down the body's sides.
constexpr BenchView kViews[] = {
    {"three-quarter (the default camera)", 30, 25, 8},
    {"from behind, low", 150, 15, 8},
    {"handle side, from above", -80, 45, 8},
    {"grazing: eye level with the lid", 20, 3, 8},
    {"from above: the body's sides at grazing angles", 0, 75, 8},
    {"close-up of the spout", 60, 20, 5},
};

struct Mode {
  const char* name;
  int width, height, supersample;
  int referenceLevel;        // displaced level of the bumpy references
  int smoothReferenceLevel;  // the smooth teapot converges long before the bumpy one
  std::vector<int> views;    // indices into kViews
  bool fullSweep;
};

Mode modeFor(const BenchOptions& o) {
  Mode m = o.tiny    ? Mode{"tiny", 160, 90, 1, 128, 128, {0}, false}
           : o.quick ? Mode{"quick", 320, 180, 2, 384, 128, {0, 3}, false}
                     : Mode{"full", 480, 270, 2, 512, 256, {0, 1, 2, 3, 4, 5}, true};
  if (o.width > 0) {
    m.width = o.width;
    m.height = o.height;
  }
  return m;
}

int roundsFor(const Mode& m) { return m.fullSweep ? 7 : m.views.size() > 1 ? 5 : 3; }

// One row of tradeoff.csv: a method with its parameters, on one map at one depth scale.
struct Config {
  Method method = Method::Phong;
  std::string preset;  // peer preset name, empty for bumplab's own settings
  int minLayers = 8, maxLayers = 32, refine = 5;
  int level = 8;
  TbnFrame frame = TbnFrame::General;
  bool levelSweep = false;  // one of a method's rows over tessellation levels: name the level
  // Self-shadowing, off for the measured rows: the displaced reference casts no shadows and the
  // peers' tutorials have none. The defaults with it on are timed for the report only.
  bool shadows = false;
  // POM and relief: a layer per this many pixels the offset crosses (BumpSettings::pixelsPerLayer;
  // 0 for the peers, whose tutorials choose layers by view angle alone).
  float pixelsPerLayer = BumpSettings{}.pixelsPerLayer;
};

bool marches(Method m) { return m == Method::Steep || m == Method::Pom || m == Method::Relief; }
bool hasFrame(Method m) { return usesMaps(m) && m != Method::Displaced; }
bool capsLayers(Method m) { return m == Method::Pom || m == Method::Relief; }

// "8-32": by view angle; "8-32@0.5px": and at most one layer per half pixel the offset crosses.
std::string layersText(const Config& c) {
  if (!marches(c.method)) return "";
  std::string t = c.method == Method::Steep || c.minLayers == c.maxLayers
                      ? std::to_string(c.maxLayers)
                      : std::to_string(c.minLayers) + "-" + std::to_string(c.maxLayers);
  if (capsLayers(c.method) && c.pixelsPerLayer > 0.0f) {
    char px[16];
    std::snprintf(px, sizeof px, "@%gpx", double(c.pixelsPerLayer));
    t += px;
  }
  return t;
}

std::string describe(const Config& c) {
  std::string s(methodKey(c.method));
  if (!c.preset.empty()) s = c.preset;
  else if (marches(c.method)) s += " " + layersText(c);
  if (c.method == Method::Relief && c.preset.empty()) s += " r" + std::to_string(c.refine);
  if (!usesMaps(c.method) || c.method == Method::Displaced || c.levelSweep) s += " L" + std::to_string(c.level);
  if (hasFrame(c.method) && c.frame == TbnFrame::Orthonormal) s += " (orthonormal)";
  if (c.shadows) s += " +self-shadow";
  return s;
}

// The maps and depth scale a group of rows shares, and so its references. map "none": the smooth
// teapot, depth 0, against the smooth reference (the error-against-triangles chart).
struct Group {
  std::string map;
  float depth;
  std::vector<Config> configs;
};

constexpr float kPeerDepth = 0.1f;  // the most widely taught tutorial's height scale

std::vector<Config> peers(int level) {
  std::vector<Config> v = {{Method::Pom, "peer-pom-8-32", 8, 32, 0, level},
                           {Method::Pom, "peer-pom-48", 48, 48, 0, level},
                           {Method::Relief, "peer-relief-16-6", 16, 16, 6, level}};
  for (Config& c : v) c.pixelsPerLayer = 0.0f;
  return v;
}

// bumplab's defaults for every method (BumpSettings), at the level the views need.
std::vector<Config> defaults(int level) {
  const BumpSettings d;
  std::vector<Config> v = {{Method::Phong, "", 0, 0, 0, level}};
  for (Method m : {Method::Normal, Method::Parallax, Method::OffsetLimited, Method::Steep, Method::Pom, Method::Relief})
    v.push_back({m, "", d.minLayers, d.maxLayers, d.refineSteps, level, d.frame});
  v.push_back({Method::Normal, "", 0, 0, 0, level, TbnFrame::Orthonormal});
  return v;
}

// Settings around the defaults: fewer linear steps with binary refinement, adaptive ranges.
std::vector<Config> sweep(int level, bool full) {
  std::vector<Config> v = defaults(level);
  auto add = [&](Method m, int lo, int hi, int refine = 0, TbnFrame f = TbnFrame::General,
                 float pixelsPerLayer = BumpSettings{}.pixelsPerLayer) {
    Config c{m, "", lo, hi, refine, level, f};
    c.pixelsPerLayer = pixelsPerLayer;
    v.push_back(c);
  };
  using Triple = std::array<int, 3>;
  const std::vector<Triple> pom = full ? std::vector<Triple>{{4, 8, 0}, {4, 16, 0}, {16, 64, 0}} : std::vector<Triple>{{4, 16, 0}};
  const std::vector<Triple> relief =
      full ? std::vector<Triple>{{2, 8, 5}, {4, 8, 3}, {4, 8, 4}, {4, 8, 5}, {4, 12, 4}, {4, 16, 5}, {8, 16, 5}, {8, 32, 0}}
           : std::vector<Triple>{{4, 8, 5}};
  for (auto [lo, hi, r] : pom) add(Method::Pom, lo, hi);
  for (auto [lo, hi, r] : relief) add(Method::Relief, lo, hi, r);
  // The screen-footprint cap, looser (two pixels a layer) and off (by view angle alone).
  add(Method::Pom, 8, 32, 0, TbnFrame::General, 1.0f);
  add(Method::Relief, 4, 8, 5, TbnFrame::General, 1.0f);
  if (full) {
    for (float px : {0.0f, 0.25f, 2.0f}) add(Method::Pom, 8, 32, 0, TbnFrame::General, px);
    add(Method::Relief, 8, 32, 5, TbnFrame::General, 0.0f);
  }
  if (full) {
    for (int n : {8, 16, 64}) add(Method::Steep, n, n);
    add(Method::Parallax, 0, 0, 0, TbnFrame::Orthonormal);
    add(Method::Pom, 8, 32, 0, TbnFrame::Orthonormal);
    add(Method::Relief, 8, 32, 5, TbnFrame::Orthonormal);
  }
  // The shipped defaults as they are, self-shadowing on: timed for the report, not in the CSV.
  for (Config c : defaults(level))
    if (c.method == Method::Pom || c.method == Method::Relief) {
      c.shadows = true;
      v.push_back(c);
    }
  return v;
}

std::vector<Config> displacedLevels(const std::vector<int>& levels) {
  std::vector<Config> v;
  for (int l : levels) v.push_back({Method::Displaced, "", 0, 0, 0, l});
  return v;
}

// Sorted, unique, with `extra` (when positive), without those at or above `below`.
std::vector<int> ladder(std::vector<int> levels, int extra, int below) {
  if (extra > 0) levels.push_back(extra);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::erase_if(levels, [&](int l) { return l >= below; });
  return levels;
}

struct Plan {
  std::vector<Group> groups;
  std::string bumpyMap = "bricks";  // the group the triangles chart's bumpy panel shows
  float bumpyDepth = BumpSettings{}.depthScale;
};

Plan makePlan(const Mode& m, int meshLevel, int displacedLevel) {
  Plan p;
  const bool tiny = m.views.size() == 1, full = m.fullSweep;
  const std::vector<std::string> maps = tiny ? std::vector<std::string>{"bricks"} : std::vector<std::string>{"bricks", "stones"};
  // Smooth shading against the smooth reference, over tessellation levels.
  Group smooth{"none", 0.0f, {}};
  const std::vector<int> smoothLevels = tiny   ? std::vector{2, 4, 8, 16}
                                        : full ? std::vector{1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128}
                                               : std::vector{1, 2, 4, 8, 16, 32};
  for (Method method : {Method::Flat, Method::Gouraud, Method::Phong})
    for (int l : ladder(smoothLevels, meshLevel, kMaxMeshLevel + 1)) smooth.configs.push_back({method, "", 0, 0, 0, l});
  p.groups.push_back(smooth);
  // At the peers' depth scale: the sweep, the peers, the displaced surface at coarser levels.
  for (const std::string& map : maps) {
    Group g{map, kPeerDepth, {}};
    if (tiny) {
      for (const Config& c : defaults(meshLevel))
        if (c.method == Method::Phong || c.method == Method::Normal || c.method == Method::Pom || c.method == Method::Relief)
          g.configs.push_back(c);
    } else {
      g.configs = sweep(meshLevel, full);
    }
    for (const Config& c : peers(meshLevel)) g.configs.push_back(c);
    const std::vector<int> levels = tiny ? std::vector{16, 32} : full ? std::vector{32, 64, 128, 256} : std::vector{32, 128};
    for (const Config& c : displacedLevels(ladder(levels, 0, m.referenceLevel))) g.configs.push_back(c);
    p.groups.push_back(g);
  }
  if (tiny) {
    p.bumpyDepth = kPeerDepth;
    return p;
  }
  // At bumplab's default depth scale: the defaults, and (bricks) normal mapping and the displaced
  // surface over levels: normal-mapped low poly against many triangles.
  for (const std::string& map : maps) {
    if (!full && map != p.bumpyMap) continue;
    Group g{map, BumpSettings{}.depthScale, defaults(meshLevel)};
    if (map == p.bumpyMap) {
      for (int l : ladder(full ? std::vector{2, 4, 8, 16, 32, 64, 128} : std::vector{2, 32}, 0, kMaxMeshLevel + 1))
        if (l != meshLevel) g.configs.push_back({Method::Normal, "", 0, 0, 0, l, TbnFrame::General, true});
      const std::vector<int> levels = full ? std::vector{8, 16, 32, 64, 128, 192, 256, 384} : std::vector{16, 64, 128};
      for (const Config& c : displacedLevels(ladder(levels, full ? displacedLevel : 0, m.referenceLevel)))
        g.configs.push_back(c);
    }
    p.groups.push_back(g);
  }
  if (full) p.groups.push_back({p.bumpyMap, 0.05f, defaults(meshLevel)});  // shallower: how errors scale
  return p;
}

struct Row {
  Config config;
  std::string map;
  float depth;
  double ms = 0, rmse = 0, psnr = 0, ssim = 0;
  std::size_t triangles = 0;
  std::int64_t nonFinite = 0;
};

Scene sceneFor(const Config& c, const std::string& map, float depth, const BenchView& v) {
  Scene s;
  s.method = c.method;
  s.level = c.level;
  s.camera.azimuthDeg = v.azimuth;
  s.camera.elevationDeg = v.elevation;
  s.camera.distance = v.distance;
  s.bumps.maps = map == "none" ? "bricks" : map;
  s.bumps.depthScale = depth;
  s.bumps.minLayers = std::max(c.minLayers, 1);
  s.bumps.maxLayers = std::max(c.maxLayers, s.bumps.minLayers);
  s.bumps.refineSteps = c.refine;
  s.bumps.frame = c.frame;
  s.bumps.selfShadow = c.shadows;
  s.bumps.pixelsPerLayer = c.pixelsPerLayer;
  return s;
}

std::string minutes(double seconds) {
  char t[32];
  std::snprintf(t, sizeof t, "%dm%02ds", int(seconds) / 60, int(seconds) % 60);
  return t;
}

// --- the report ---

// On the front: no row is both faster and more accurate.
std::vector<const Row*> paretoFront(const std::vector<const Row*>& rows) {
  std::vector<const Row*> sorted = rows;
  std::sort(sorted.begin(), sorted.end(), [](const Row* a, const Row* b) {
    return a->ms != b->ms ? a->ms < b->ms : a->rmse < b->rmse;
  });
  std::vector<const Row*> front;
  double best = std::numeric_limits<double>::infinity();
  for (const Row* r : sorted)
    if (r->rmse < best) {
      front.push_back(r);
      best = r->rmse;
    }
  return front;
}

// "Equal error": within 1 % of the peer's RMSE, a tenth of the smallest step between two settings
// and far under the reference's own convergence error.
constexpr double kEqualError = 1.01;

std::string rowLine(const Row& r, double phongMs) {
  char t[256];
  std::snprintf(t, sizeof t, "| %s | %.2f | %.2f | %.4f | %.2f | %.4f |", describe(r.config).c_str(), r.ms,
                r.ms - phongMs, r.rmse, r.psnr, r.ssim);
  return t;
}

struct ReportInput {
  const Mode& mode;
  const std::vector<Row>& rows;
  std::string context, timer, timerNote;
  int meshLevel, displacedLevel;
  std::vector<int> viewLevels, viewDisplacedLevels;
  double seconds;
  int referencesRendered, referencesReused;
};

std::string writeReport(const ReportInput& in) {
  std::vector<Row> rows, shadowed;  // the CSV's rows; the defaults with self-shadowing on
  for (const Row& row : in.rows) (row.config.shadows ? shadowed : rows).push_back(row);
  std::ostringstream r;
  const Mode& m = in.mode;
  r << "# bumplab bench (" << m.name << "): speed against accuracy\n\n";
  r << "## What was measured, and how\n\n";
  r << "- Context: " << in.context << ".\n";
  r << "- Time: per view, the median of " << roundsFor(m)
    << " frames taken in interleaved rounds (one frame of every setting of a map and depth per round, after a "
       "warm-up frame each, so that load from other processes falls on all settings alike; settings that have "
       "spent 1.5 s stop after 3 frames, or after 1 frame of over a second), at "
    << m.width << "x" << m.height << " with 1 sample per pixel, then averaged over the views; measured with **"
    << in.timer << "** (" << in.timerNote
    << "). On a software rasteriser only ratios between methods in this run mean anything.\n";
  r << "- Error: RMSE and PSNR in linear RGB, SSIM on luminance (11x11 Gaussian, sigma 1.5), over the whole "
    << m.width << "x" << m.height << " frame, each image rendered with " << m.supersample << "x" << m.supersample
    << " samples per pixel into float targets, against the `displaced` surface at level " << m.referenceLevel
    << " (the smooth rows, map `none`: against the undisplaced surface at level " << m.smoothReferenceLevel
    << "), averaged over " << m.views.size() << " views:\n";
  for (size_t i = 0; i < m.views.size(); ++i) {
    const BenchView& v = kViews[m.views[i]];
    r << "  - " << v.name << ": camera " << v.azimuth << "," << v.elevation << "," << v.distance
      << "; chord rule level " << in.viewLevels[i] << ", displaced rule level " << in.viewDisplacedLevels[i] << "\n";
  }
  r << "- Teapot, maps bricks and stones (their own tiling), light at (5, 7, 6), Phong material; bumps on "
       "diffuse and specular, self-shadowing off (see below).\n";
  r << "- Mesh methods are drawn at level " << in.meshLevel
    << ", the largest level the chord rule picks for the views (below). Shading cost = time per frame "
       "above plain Phong on the same mesh.\n";
  r << "- Run time " << minutes(in.seconds) << "; references rendered " << in.referencesRendered << ", reused from the cache "
    << in.referencesReused << ".\n\n";
  if (m.referenceLevel < 512)
    r << "This is a reduced run: its reference (level " << m.referenceLevel
      << ") has not converged (RMSE about 0.015 against level 1024 at level 384), so compare rows "
         "with one another, not with the full bench.\n\n";

  // Groups in the order they were measured.
  std::vector<std::pair<std::string, float>> groups;
  for (const Row& row : rows)
    if (std::find(groups.begin(), groups.end(), std::pair{row.map, row.depth}) == groups.end())
      groups.push_back({row.map, row.depth});

  auto phongMsOf = [&](const std::string& map, float depth) {
    for (const Row& row : rows)
      if (row.map == map && row.depth == depth && row.config.method == Method::Phong && row.config.level == in.meshLevel)
        return row.ms;
    return 0.0;
  };

  r << "## Against the peer presets\n\n";
  r << "Peers at depth scale " << kPeerDepth
    << ". A bumplab row dominates a peer when its RMSE is at most the peer's (within 1 %) and its time "
       "per frame is lower. Listed: the fastest bumplab setting of a bump method (normal mapping or the "
       "parallax family) that dominates it; shading cost = time above plain Phong on the same mesh.\n\n";
  r << "| map | peer | peer ms | peer RMSE | fastest dominating bumplab setting | ms | RMSE | shading cost vs peer |\n";
  r << "|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, int> dominatesAll;  // setting -> peers it dominates
  int peerCount = 0;
  std::vector<std::string> otherDominators;  // plain shading or true geometry beating a peer
  for (auto [map, depth] : groups) {
    if (map == "none" || depth != kPeerDepth) continue;
    const double phongMs = phongMsOf(map, depth);
    for (const Row& peer : rows) {
      if (peer.map != map || peer.depth != depth || peer.config.preset.empty()) continue;
      ++peerCount;
      const Row* best = nullptr;
      for (const Row& own : rows) {
        if (own.map != map || own.depth != depth || !own.config.preset.empty()) continue;
        if (!(own.rmse <= peer.rmse * kEqualError && own.ms < peer.ms)) continue;
        if (!hasFrame(own.config.method)) {
          otherDominators.push_back(describe(own.config) + " dominates " + peer.config.preset + " on " + map);
          continue;
        }
        {
          ++dominatesAll[describe(own.config)];
          if (!best || own.ms < best->ms) best = &own;
        }
      }
      char t[512];
      if (best)
        std::snprintf(t, sizeof t, "| %s | %s | %.2f | %.4f | %s | %.2f | %.4f | %.0f %% |\n", map.c_str(),
                      peer.config.preset.c_str(), peer.ms, peer.rmse, describe(best->config).c_str(), best->ms,
                      best->rmse, 100.0 * (best->ms - phongMs) / std::max(peer.ms - phongMs, 1e-9));
      else
        std::snprintf(t, sizeof t, "| %s | %s | %.2f | %.4f | **none dominates** | | | |\n", map.c_str(),
                      peer.config.preset.c_str(), peer.ms, peer.rmse);
      r << t;
    }
  }
  if (!otherDominators.empty()) {
    r << "\nAlso dominating a peer, without faking bumps (at this resolution the peers' parallax does not pay "
         "for itself there):";
    for (size_t i = 0; i < otherDominators.size(); ++i) r << (i ? "; " : " ") << otherDominators[i];
    r << ".\n";
  }
  // The one setting to recommend: it dominates every peer on every map, and is the fastest such.
  std::string bestAll;
  double bestAllMs = std::numeric_limits<double>::infinity();
  for (auto [name, count] : dominatesAll) {
    if (count < peerCount) continue;
    double ms = 0;
    for (const Row& row : rows)
      if (row.depth == kPeerDepth && row.config.preset.empty() && describe(row.config) == name) ms += row.ms;
    if (ms < bestAllMs) {
      bestAllMs = ms;
      bestAll = name;
    }
  }
  r << "\n" << (bestAll.empty() ? "No single bumplab setting dominates every peer preset on every map."
                                 : "**" + bestAll + "** dominates every peer preset on every map: the fastest setting that does.")
    << "\n\n";

  if (!shadowed.empty()) {
    r << "## Self-shadowing\n\nEvery row above and in the CSV is drawn with self-shadowing off: the displaced "
         "reference casts no shadows (shaders/displaced.frag), and the peers' tutorials have none. bumplab's "
         "defaults ship with it on; what it costs, and how far it moves the image from the unshadowed reference:\n\n";
    for (const Row& s : shadowed) {
      Config plain = s.config;
      plain.shadows = false;
      for (const Row& o : rows)
        if (o.map == s.map && o.depth == s.depth && describe(o.config) == describe(plain)) {
          char t[256];
          std::snprintf(t, sizeof t, "- %s, %s: %.2f ms with shadows against %.2f without (%+.0f %%); RMSE %.4f against %.4f\n",
                        describe(plain).c_str(), s.map.c_str(), s.ms, o.ms, 100.0 * (s.ms / o.ms - 1.0), s.rmse, o.rmse);
          r << t;
        }
    }
    r << "\n";
  }

  r << "## Pareto fronts\n\n";
  r << "Per map and depth scale (errors against different references do not compare). ms above Phong = "
       "shading cost. Defaults are BumpSettings' (layers 8-32 by view angle, for POM and relief capped at two per pixel the offset crosses, 5 refinement steps, general frame).\n\n";
  for (auto [map, depth] : groups) {
    std::vector<const Row*> inGroup;
    for (const Row& row : rows)
      if (row.map == map && row.depth == depth) inGroup.push_back(&row);
    const double phongMs = phongMsOf(map, depth);
    r << "### " << (map == "none" ? std::string("smooth teapot") : map + ", depth scale " + fixed(depth, 2)) << "\n\n";
    r << "| on the front | ms | ms above Phong | RMSE | PSNR dB | SSIM |\n|---|---|---|---|---|---|\n";
    for (const Row* f : paretoFront(inGroup)) r << rowLine(*f, phongMs) << "\n";
    if (map == "none") {
      r << "\n";
      continue;
    }
    // Where each default stands: how much lower an error the front reaches in no more time.
    r << "\nDefaults against the front (the lowest RMSE any row reaches in the same time or less):\n\n";
    for (const Row* d : inGroup) {
      const Config& c = d->config;
      const BumpSettings b;
      const bool isDefault = c.preset.empty() && c.level == in.meshLevel && c.frame == b.frame && hasFrame(c.method) &&
                             (!marches(c.method) || (c.maxLayers == b.maxLayers && (c.method == Method::Steep || c.minLayers == b.minLayers))) &&
                             (c.method != Method::Relief || c.refine == b.refineSteps) &&
                             (!capsLayers(c.method) || c.pixelsPerLayer == b.pixelsPerLayer);
      if (!isDefault) continue;
      double bestThere = d->rmse;
      for (const Row* o : inGroup)
        if (o->ms <= d->ms) bestThere = std::min(bestThere, o->rmse);
      char t[256];
      std::snprintf(t, sizeof t, "- %s: %.2f ms, RMSE %.4f: %s\n", describe(c).c_str(), d->ms, d->rmse,
                    bestThere >= d->rmse ? "on the front"
                                         : ("front " + fixed(100.0 * (d->rmse / bestThere - 1.0), 1) + " % lower").c_str());
      r << t;
    }
    r << "\n";
  }

  r << "## No more than a scene needs\n\n";
  r << "Rule: the smallest level whose **chord error is under half a pixel** on screen: the largest distance, "
       "projected for the view and image size, between the true patch at quad centres and edge midpoints and "
       "the triangles there. Half a pixel because a silhouette or texture moved by less than half a pixel "
       "changes only the coverage of the edge pixels, and it needs no reference render (cheap enough for "
       "`render --level auto`). The displaced surface also carries the depth map, which a chord on the "
       "smooth patch cannot see: it gets quads no wider than half a pixel on screen, capped at the map's texels "
       "per patch.\n\n";
  for (const Row& row : rows) {
    if (row.map != "none" || row.config.level != in.meshLevel) continue;
    r << "- " << methodKey(row.config.method) << " at the chosen level " << in.meshLevel << " ("
      << row.triangles << " triangles): RMSE " << fixed(row.rmse, 4) << ", PSNR " << fixed(row.psnr, 1)
      << " dB against the smooth reference\n";
  }
  r << "- displaced: the rule asks for level " << in.displacedLevel << " (largest over the views)\n\n";
  r << "Charts: `tradeoff.png` (error against time, Pareto front), `triangles.png` (error against triangle count, "
       "chosen levels marked).\n";
  return r.str();
}

struct Progress {
  Clock::time_point started;
  std::size_t total, done = 0;
};

// One group's rows: errors view by view, then time in interleaved rounds (one frame of each
// setting per round), so that load from other processes shifts every setting alike instead of
// landing on whichever setting ran while it lasted.
std::vector<Row> measureGroup(const std::function<Renderer*()>& restart, FrameTimer& timer, const Mode& mode,
                              const Group& g, const std::vector<FloatImage>& references, Progress& progress) {
  std::vector<Row> rows;
  for (const Config& c : g.configs) rows.push_back({c, g.map, g.depth});
  const int rounds = roundsFor(mode);
  for (size_t i = 0; i < mode.views.size(); ++i) {
    Renderer& renderer = *restart();
    RenderTarget target(mode.width, mode.height);
    RenderTarget samples(mode.width * mode.supersample, mode.height * mode.supersample);
    std::vector<Scene> scenes;
    for (Row& row : rows) {
      scenes.push_back(sceneFor(row.config, g.map, g.depth, kViews[mode.views[i]]));
      const FloatImage image = renderImage(renderer, scenes.back(), samples, mode.supersample);
      const ImageComparison e = compareImages(viewOf(references[i]), viewOf(image));
      row.rmse += e.rmse;
      row.psnr += std::min(e.psnr, 99.0);  // identical images: +inf, kept finite for the mean
      row.ssim += e.ssim;
      row.nonFinite += e.nanOrInf;
      row.triangles = renderer.triangleCount(scenes.back(), mode.width, mode.height);
    }
    std::vector<std::vector<double>> ms(rows.size());
    for (size_t k = 0; k < rows.size(); ++k) renderer.draw(scenes[k], target);  // warm-up
    for (int round = 0; round < rounds; ++round)
      for (size_t k = 0; k < rows.size(); ++k) {
        // Slow settings (the displaced surface at fine levels) stop once they have spent 1.5 s:
        // after three frames, or after one that alone took a second (a hundred times the others,
        // so its noise does not matter).
        double spent = 0;
        for (double t : ms[k]) spent += t;
        if (spent > 1500.0 && (ms[k].size() >= 3 || ms[k].front() > 1000.0)) continue;
        ms[k].push_back(timer.frameMs(renderer, scenes[k], target));
      }
    for (size_t k = 0; k < rows.size(); ++k) rows[k].ms += median(ms[k]);
    trimHeap();
    std::fprintf(stderr, "  %s, depth %.2f: view %zu/%zu done (%s, %.0f MiB resident)\n", g.map.c_str(), g.depth, i + 1,
                 mode.views.size(), minutes(std::chrono::duration<double>(Clock::now() - progress.started).count()).c_str(),
                 residentMiB());
  }
  const double n = double(mode.views.size());
  for (Row& row : rows) {
    row.rmse /= n;
    row.psnr /= n;
    row.ssim /= n;
    row.ms /= n;
    ++progress.done;
    std::fprintf(stderr, "[%3zu/%zu] %-30s %-7s s=%.2f  %8.2f ms  RMSE %.4f  PSNR %5.1f  SSIM %.4f\n", progress.done,
                 progress.total, describe(row.config).c_str(), g.map.c_str(), g.depth, row.ms, row.rmse, row.psnr,
                 row.ssim);
  }
  return rows;
}

std::string rangeOf(const std::vector<int>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *lo == *hi ? std::to_string(*lo) : std::to_string(*lo) + "-" + std::to_string(*hi);
}

}  // namespace

int runBench(const BenchOptions& o) {
  const auto started = Clock::now();
  const Mode mode = modeFor(o);
  returnLargeBuffersToTheSystem();
  const std::filesystem::path out = o.out;
  std::filesystem::create_directories(out);
  // A fresh context and renderer for each view of each group: llvmpipe's memory otherwise grows
  // by 100 to 200 MiB a view while many parallax settings are drawn, past 1 GiB in a full run.
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> fresh;
  FrameTimer timer;
  auto restart = [&] {
    timer.release();
    fresh.reset();
    context.reset();
    context = createHeadlessContext(o.backend);
    fresh = std::make_unique<Renderer>(dataDir());
    return fresh.get();
  };
  Renderer* renderer = restart();
  ReferenceCache cache(o.cache.empty() ? out / "reference-cache" : std::filesystem::path(o.cache));
  const BezierSurface teapot = loadTeapot(dataDir() / "media" / "utah-teapot.txt");

  // The level the views need, the largest over them, so that every view's geometry is right.
  std::vector<int> viewLevels, viewDisplaced;
  const BumpTextures& bricks = renderer->maps(BumpSettings{});
  for (int v : mode.views) {
    OrbitCamera cam;
    cam.azimuthDeg = kViews[v].azimuth;
    cam.elevationDeg = kViews[v].elevation;
    cam.distance = kViews[v].distance;
    viewLevels.push_back(chooseLevel(teapot, cam, mode.width, mode.height));
    viewDisplaced.push_back(chooseDisplacedLevel(teapot, cam, mode.width, mode.height,
                                                 int(std::lround(float(bricks.depthSize) * bricks.tiles))));
  }
  const int meshLevel = *std::max_element(viewLevels.begin(), viewLevels.end());
  const int displacedLevel = *std::max_element(viewDisplaced.begin(), viewDisplaced.end());
  const Plan plan = makePlan(mode, meshLevel, displacedLevel);

  // A frame heavy enough that a real GPU's query dwarfs the cost of glFinish itself.
  timer.calibrate(*renderer, sceneFor(peers(meshLevel)[1], "bricks", kPeerDepth, kViews[0]), 1280, 720);
  std::size_t total = 0;
  for (const Group& g : plan.groups) total += g.configs.size();
  std::fprintf(stderr, "bench (%s): %zu settings x %zu views at %dx%d (%dx%d samples for errors), mesh level %d; %s\n",
               mode.name, total, mode.views.size(), mode.width, mode.height, mode.supersample, mode.supersample,
               meshLevel, context->description().c_str());
  std::fprintf(stderr, "timing with %s (%s)\n", timer.source().c_str(), timer.note().c_str());

  std::vector<Row> rows;
  Progress progress{started, total};
  for (const Group& g : plan.groups) {
    std::vector<FloatImage> references;
    const auto refStart = Clock::now();
    for (int v : mode.views) {
      Scene ref = sceneFor({Method::Displaced, ""}, g.map, g.depth, kViews[v]);
      ref.level = g.map == "none" ? mode.smoothReferenceLevel : mode.referenceLevel;
      references.push_back(cache.get(*fresh, ref, mode.width, mode.height, mode.supersample));
    }
    std::fprintf(stderr, "references: %s, depth %.2f (%.1f s)\n", g.map.c_str(), g.depth,
                 std::chrono::duration<double>(Clock::now() - refStart).count());
    for (Row& row : measureGroup(restart, timer, mode, g, references, progress)) rows.push_back(std::move(row));
  }

  CsvTable csv({"method", "preset", "map", "depth_scale", "layers", "refine", "level", "frame", "resolution",
                "views", "ms", "triangles", "rmse", "psnr", "ssim"});
  const std::string resolution = std::to_string(mode.width) + "x" + std::to_string(mode.height);
  for (const Row& r : rows) {
    const Config& c = r.config;
    if (c.shadows) continue;
    csv.add({std::string(methodKey(c.method)), c.preset, r.map, fixed(r.depth, 3), layersText(c),
             c.method == Method::Relief ? std::to_string(c.refine) : "", std::to_string(c.level),
             hasFrame(c.method) ? std::string(frameKey(c.frame)) : "", resolution, std::to_string(mode.views.size()),
             fixed(r.ms, 3), std::to_string(r.triangles), fixed(r.rmse, 6), fixed(r.psnr, 3), fixed(r.ssim, 5)});
  }
  csv.write(out / "tradeoff.csv");
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  writeText(out / "report.md", writeReport({mode, rows, context->description(), timer.source(), timer.note(), meshLevel,
                                            displacedLevel, viewLevels, viewDisplaced, seconds, cache.rendered(),
                                            cache.reused()}));
  bool charted = true;
  if (!o.noCharts) {
    const std::string csvPath = (out / "tradeoff.csv").string();
    charted = runCharts({"tradeoff", csvPath, (out / "tradeoff.png").string(), "--peer-depth", fixed(kPeerDepth, 3)}) &&
              runCharts({"triangles", csvPath, (out / "triangles.png").string(), "--chosen-level",
                         std::to_string(meshLevel), "--chosen-displaced", std::to_string(displacedLevel), "--chosen-range",
                         rangeOf(viewLevels), "--displaced-range", rangeOf(viewDisplaced),
                         "--bumpy-map", plan.bumpyMap, "--bumpy-depth", fixed(plan.bumpyDepth, 3)});
  }
  std::printf("wrote %s/tradeoff.csv (%zu rows), %s/report.md%s in %s\n", o.out.c_str(), csv.size(), o.out.c_str(),
              !o.noCharts ? (charted ? ", tradeoff.png, triangles.png" : " (charts failed)") : "", minutes(seconds).c_str());
  return charted ? 0 : 1;
}

}  // namespace bumplab
