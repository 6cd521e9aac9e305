#include "lessons/runner/lesson.h"

#include "renderer/bump_maps.h"
#include "renderer/image.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <span>
#include <sstream>

namespace bumplab {
namespace fs = std::filesystem;

namespace {

std::string errorText(const fs::path& file, int line, const std::string& key, const std::string& reason) {
  // Line 0: the file as a whole (missing, unreadable).
  std::string text = file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
  if (!key.empty()) text += "key '" + key + "': ";
  return text + reason;
}

}  // namespace

LessonError::LessonError(const fs::path& file, int line, const std::string& key, const std::string& reason)
    : std::runtime_error(errorText(file, line, key, reason)), file_(file), line_(line), key_(key) {}

std::string_view compareModeKey(CompareMode mode) {
  switch (mode) {
    case CompareMode::Split: return "split";
    case CompareMode::Wipe: return "wipe";
    case CompareMode::Difference: return "difference";
  }
  return "?";
}

namespace {

// Where a value is being read: enough to name file, line and key in any error.
struct Context {
  const fs::path& file;
  fs::path folder;  // the lesson's folder: map files are resolved in it and may not leave it
  std::string key;
};

int lineOf(const toml::node& n) { return int(n.source().begin.line); }

[[noreturn]] void fail(const Context& c, const toml::node& n, const std::string& reason) {
  throw LessonError(c.file, lineOf(n), c.key, reason);
}

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// --- typed readers: each fails with "expected ..., got ..." or an out-of-range message ---

double readNumber(const Context& c, const toml::node& n, double lo, double hi) {
  double v = 0.0;
  if (auto i = n.as_integer()) v = double(i->get());
  else if (auto f = n.as_floating_point()) v = f->get();
  else fail(c, n, "expected a number, got " + typeName(n));
  if (!std::isfinite(v)) fail(c, n, "must be a finite number");
  if (v < lo || v > hi)
    fail(c, n, formatNumber(v) + " is out of range (use " + formatNumber(lo) + ".." + formatNumber(hi) + ")");
  return v;
}

int readInteger(const Context& c, const toml::node& n, int lo, int hi) {
  auto i = n.as_integer();
  if (!i) fail(c, n, "expected a whole number, got " + typeName(n));
  if (i->get() < lo || i->get() > hi)
    fail(c, n, std::to_string(i->get()) + " is out of range (use " + std::to_string(lo) + ".." +
                   std::to_string(hi) + ")");
  return int(i->get());
}

std::string readString(const Context& c, const toml::node& n) {
  auto s = n.as_string();
  if (!s) fail(c, n, "expected a string, got " + typeName(n));
  return s->get();
}

bool readSwitch(const Context& c, const toml::node& n, std::string_view on, std::string_view off) {
  if (auto b = n.as_boolean()) return b->get();
  if (!n.is_string()) fail(c, n, "expected true/false or \"" + std::string(on) + "\"/\"" + std::string(off) + "\", got " + typeName(n));
  std::string s = readString(c, n);
  if (s == on) return true;
  if (s == off) return false;
  fail(c, n, "unknown value '" + s + "' (use " + std::string(on) + "|" + std::string(off) + ")");
}

const toml::array& readArray(const Context& c, const toml::node& n, std::size_t minSize, std::size_t maxSize,
                             const std::string& shape) {
  auto a = n.as_array();
  if (!a) fail(c, n, "expected " + shape + ", got " + typeName(n));
  if (a->size() < minSize || a->size() > maxSize)
    fail(c, n, "expected " + shape + ", got " + std::to_string(a->size()) + " values");
  return *a;
}

glm::vec3 readVec3(const Context& c, const toml::node& n, double lo, double hi, const std::string& shape) {
  const toml::array& a = readArray(c, n, 3, 3, shape);
  return {float(readNumber(c, a[0], lo, hi)), float(readNumber(c, a[1], lo, hi)), float(readNumber(c, a[2], lo, hi))};
}

// One of a fixed set of words, with the set in the message.
template <typename T>
T readChoice(const Context& c, const toml::node& n, const std::function<std::optional<T>(std::string_view)>& parse,
             const std::string& what, const std::string& choices) {
  std::string s = readString(c, n);
  auto v = parse(s);
  if (!v) fail(c, n, "unknown " + what + " '" + s + "' (use " + choices + ")");
  return *v;
}

std::string mapSetList() {
  std::string list;
  for (const MapSet& s : mapSets()) list += (list.empty() ? "" : "|") + std::string(s.name);
  return list;
}

// A map file named in a lesson: relative to the lesson's folder, and inside it, so a lesson
// handed around a class cannot read files elsewhere on the machine.
// A file named in a lesson: relative to the lesson's folder and inside it.
std::string readFileInFolder(const Context& c, const toml::node& n, const std::string& what) {
  const std::string text = readString(c, n);
  const fs::path relative(text);
  if (text.empty() || relative.is_absolute() || relative.has_root_name())
    fail(c, n, "'" + text + "' must be a path relative to the lesson's folder");
  std::error_code ec;
  const fs::path folder = fs::weakly_canonical(c.folder, ec);
  const fs::path full = fs::weakly_canonical(c.folder / relative, ec);
  const fs::path inside = full.lexically_relative(folder);
  if (ec || inside.empty() || *inside.begin() == "..")
    fail(c, n, "'" + text + "' leaves the lesson's folder " + c.folder.string());
  if (!fs::is_regular_file(full, ec)) fail(c, n, what + " '" + text + "' not found in " + c.folder.string());
  return full.string();
}

std::string readMapFile(const Context& c, const toml::node& n) { return readFileInFolder(c, n, "map file"); }

// Decodes a picture once per version of the file: the window reparses a lesson each time it
// changes, and the fuzzer thousands of times a second.
void checkPicture(const std::string& file) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> checked;
  std::error_code ec;
  const auto version = std::make_pair(fs::file_size(file, ec), fs::last_write_time(file, ec));
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = checked.find(file);
  if (!ec && it != checked.end() && it->second == version) return;
  loadPng(file, 4096);
  if (!ec) checked[file] = version;
}

// --- the keys: how each is read into a Scene and how its value is described in a label ---

struct SceneKey {
  std::string_view name;
  std::function<void(const Context&, const toml::node&, Scene&)> read;
  std::function<std::string(const Scene&)> describe;  // "level 4", for comparison labels
};

std::string termsText(const LightingTerms& t) {
  std::string s;
  if (t.ambient) s += "ambient";
  if (t.diffuse) s += std::string(s.empty() ? "" : "+") + "diffuse";
  if (t.specular) s += std::string(s.empty() ? "" : "+") + "specular";
  return s.empty() ? "no terms" : s;
}

std::string overlaysText(const Overlays& o) {
  std::string s;
  auto add = [&s](bool on, const char* name) { if (on) s += std::string(s.empty() ? "" : "+") + name; };
  add(o.tangentFrames, "tbn");
  add(o.vectors, "vectors");
  add(o.wireframe, "wireframe");
  add(o.light, "light");
  return s.empty() ? "no overlays" : s;
}

std::string vecText(glm::vec3 v) {
  return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + ")";
}

LightingTerms readTerms(const Context& c, const toml::node& n) {
  if (n.is_string()) {
    std::string s = readString(c, n);
    if (s == "none") return {false, false, false};
    if (s == "all") return {true, true, true};
    fail(c, n, "unknown value '" + s + "' (use an array of ambient, diffuse, specular, or \"none\" / \"all\")");
  }
  const toml::array& a = readArray(c, n, 0, 3, "an array of ambient, diffuse, specular (or \"none\")");
  LightingTerms t{false, false, false};
  for (const toml::node& e : a) {
    std::string term = readString(c, e);
    if (term == "ambient") t.ambient = true;
    else if (term == "diffuse") t.diffuse = true;
    else if (term == "specular") t.specular = true;
    else fail(c, e, "unknown term '" + term + "' (use ambient|diffuse|specular)");
  }
  return t;
}

Overlays readOverlays(const Context& c, const toml::node& n, Overlays o) {
  o.tangentFrames = o.vectors = o.wireframe = o.light = false;
  if (n.is_string() && readString(c, n) == "none") return o;
  const toml::array& a = readArray(c, n, 0, 4, "an array of tbn, vectors, wireframe, light (or \"none\")");
  for (const toml::node& e : a) {
    std::string name = readString(c, e);
    if (name == "tbn") o.tangentFrames = true;
    else if (name == "vectors") o.vectors = true;
    else if (name == "wireframe") o.wireframe = true;
    else if (name == "light") o.light = true;
    else fail(c, e, "unknown overlay '" + name + "' (use tbn|vectors|wireframe|light)");
  }
  return o;
}

// In the order they are applied: `maps` before the map files, so a step that names both ends
// with the files (and a later `maps` switches back to a shipped set).
const std::vector<SceneKey>& sceneKeys() {
  static const std::vector<SceneKey> keys = {
      {"method",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.method = readChoice<Method>(c, n, parseMethod, "method", methodKeyList());
       },
       [](const Scene& s) { return std::string(methodKey(s.method)); }},
      {"model",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.model = readChoice<Model>(c, n, parseModel, "model", "teapot|plane");
       },
       [](const Scene& s) { return std::string(modelKey(s.model)); }},
      {"level",
       [](const Context& c, const toml::node& n, Scene& s) {
         if (n.is_string() && n.as_string()->get() != "auto")
           fail(c, n, "expected a whole number or \"auto\", got \"" + n.as_string()->get() + "\"");
         s.level = n.is_string() ? kAutoLevel : readInteger(c, n, 1, kMaxLevel);
       },
       [](const Scene& s) { return s.level == kAutoLevel ? std::string("level auto") : "level " + std::to_string(s.level); }},
      {"terms", [](const Context& c, const toml::node& n, Scene& s) { s.terms = readTerms(c, n); },
       [](const Scene& s) { return termsText(s.terms); }},
      {"camera",
       [](const Context& c, const toml::node& n, Scene& s) {
         const toml::array& a = readArray(c, n, 2, 3, "[azimuth, elevation] or [azimuth, elevation, distance]");
         s.camera.azimuthDeg = float(readNumber(c, a[0], -720.0, 720.0));
         s.camera.elevationDeg = float(readNumber(c, a[1], -90.0, 90.0));
         if (a.size() == 3) s.camera.distance = float(readNumber(c, a[2], 1.0, 100.0));
       },
       [](const Scene& s) {
         return "camera " + formatNumber(s.camera.azimuthDeg) + ", " + formatNumber(s.camera.elevationDeg);
       }},
      {"look_at",
       [](const Context& c, const toml::node& n, Scene& s) { s.camera.target = readVec3(c, n, -20.0, 20.0, "[x, y, z]"); },
       [](const Scene& s) { return "looking at " + vecText(s.camera.target); }},
      {"light",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.light.position = readVec3(c, n, -100.0, 100.0, "[x, y, z]");
       },
       [](const Scene& s) { return "light " + vecText(s.light.position); }},
      {"shininess",
       [](const Context& c, const toml::node& n, Scene& s) { s.material.shininess = float(readNumber(c, n, 0.0, 10000.0)); },
       [](const Scene& s) { return "n = " + formatNumber(s.material.shininess); }},
      {"ka",
       [](const Context& c, const toml::node& n, Scene& s) { s.material.ka = readVec3(c, n, 0.0, 1.0, "a colour [r, g, b]"); },
       [](const Scene& s) { return "ka " + vecText(s.material.ka); }},
      {"kd",
       [](const Context& c, const toml::node& n, Scene& s) { s.material.kd = readVec3(c, n, 0.0, 1.0, "a colour [r, g, b]"); },
       [](const Scene& s) { return "kd " + vecText(s.material.kd); }},
      {"ks", [](const Context& c, const toml::node& n, Scene& s) { s.material.ks = float(readNumber(c, n, 0.0, 1.0)); },
       [](const Scene& s) { return "ks = " + formatNumber(s.material.ks); }},
      {"attenuation",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.light.attenuation = readChoice<Attenuation>(
             c, n,
             [](std::string_view k) -> std::optional<Attenuation> {
               if (k == "none") return Attenuation::None;
               if (k == "d") return Attenuation::Distance;
               if (k == "d2") return Attenuation::DistanceSquared;
               return std::nullopt;
             },
             "attenuation", "none|d|d2");
       },
       [](const Scene& s) {
         const char* names[] = {"none", "d", "d2"};
         return std::string("attenuation ") + names[int(s.light.attenuation)];
       }},
      {"maps",
       [](const Context& c, const toml::node& n, Scene& s) {
         std::string name = readString(c, n);
         auto sets = mapSets();
         if (std::none_of(sets.begin(), sets.end(), [&](const MapSet& m) { return m.name == name; }))
           fail(c, n, "unknown map set '" + name + "' (use " + mapSetList() + ")");
         s.bumps.maps = name;
         s.bumps.normalMapFile.clear();
         s.bumps.depthMapFile.clear();
       },
       [](const Scene& s) { return "maps " + s.bumps.maps; }},
      {"normal_map",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.normalMapFile = readMapFile(c, n); },
       [](const Scene& s) { return "normal map " + fs::path(s.bumps.normalMapFile).filename().string(); }},
      {"depth_map",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.depthMapFile = readMapFile(c, n); },
       [](const Scene& s) { return "depth map " + fs::path(s.bumps.depthMapFile).filename().string(); }},
      {"map_strength",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.mapStrength = float(readNumber(c, n, 0.0, 10.0)); },
       [](const Scene& s) { return "map strength " + formatNumber(s.bumps.mapStrength); }},
      {"frame",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.bumps.frame = readChoice<TbnFrame>(c, n, parseFrame, "frame", "orthonormal|general");
       },
       [](const Scene& s) { return std::string(frameKey(s.bumps.frame)) + " inverse TBN"; }},
      {"bumps",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.bumps.bumpSpecular = readChoice<bool>(
             c, n,
             [](std::string_view k) -> std::optional<bool> {
               if (k == "all") return true;
               if (k == "diffuse") return false;
               return std::nullopt;
             },
             "value", "diffuse|all");
       },
       [](const Scene& s) { return std::string(s.bumps.bumpSpecular ? "bumps on all terms" : "bumps on diffuse only"); }},
      {"depth_scale",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.depthScale = float(readNumber(c, n, 0.0, 10.0)); },
       [](const Scene& s) { return "s = " + formatNumber(s.bumps.depthScale); }},
      {"layers",
       [](const Context& c, const toml::node& n, Scene& s) {
         const toml::array& a = readArray(c, n, 2, 2, "[min, max]");
         int lo = readInteger(c, a[0], 1, 256), hi = readInteger(c, a[1], 1, 256);
         if (hi < lo) fail(c, n, "max " + std::to_string(hi) + " is below min " + std::to_string(lo));
         s.bumps.minLayers = lo;
         s.bumps.maxLayers = hi;
       },
       [](const Scene& s) {
         return s.bumps.minLayers == s.bumps.maxLayers
                    ? std::to_string(s.bumps.maxLayers) + " layers"
                    : std::to_string(s.bumps.minLayers) + ".." + std::to_string(s.bumps.maxLayers) + " layers";
       }},
      {"pixels_per_layer",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.pixelsPerLayer = float(readNumber(c, n, 0.0, 64.0)); },
       [](const Scene& s) {
         return s.bumps.pixelsPerLayer > 0.0f ? "a layer per " + formatNumber(s.bumps.pixelsPerLayer) + " px"
                                              : std::string("layers by view angle alone");
       }},
      {"refine", [](const Context& c, const toml::node& n, Scene& s) { s.bumps.refineSteps = readInteger(c, n, 0, 16); },
       [](const Scene& s) { return std::to_string(s.bumps.refineSteps) + " refinement steps"; }},
      {"shadows",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.selfShadow = readSwitch(c, n, "on", "off"); },
       [](const Scene& s) { return std::string(s.bumps.selfShadow ? "self-shadows on" : "self-shadows off"); }},
      {"view",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.bumps.view = readChoice<DebugView>(c, n, parseDebugView, "view", debugViewKeyList());
       },
       [](const Scene& s) { return "view " + std::string(debugViewKey(s.bumps.view)); }},
      {"green",
       [](const Context& c, const toml::node& n, Scene& s) { s.bumps.greenDown = !readSwitch(c, n, "opengl", "directx"); },
       [](const Scene& s) { return std::string(s.bumps.greenDown ? "green -Y (DirectX)" : "green +Y (OpenGL)"); }},
      {"tiles", [](const Context& c, const toml::node& n, Scene& s) { s.bumps.tiles = float(readNumber(c, n, 0.0, 64.0)); },
       [](const Scene& s) { return "tiles " + formatNumber(s.bumps.tiles); }},
      {"overlays",
       [](const Context& c, const toml::node& n, Scene& s) { s.overlays = readOverlays(c, n, s.overlays); },
       [](const Scene& s) { return overlaysText(s.overlays); }},
      {"mistakes",
       [](const Context& c, const toml::node& n, Scene& s) {
         s.mistakes = Mistakes{};
         const toml::array* list = n.as_array();
         if (!list) fail(c, n, "expected a list such as [\"specular-leak\"], got " + typeName(n));
         for (const toml::node& item : *list)
           if (!setMistake(s.mistakes, readString(c, item)))
             fail(c, item, "unknown mistake '" + readString(c, item) + "' (use " + mistakesKeyList() + ")");
       },
       [](const Scene& s) {
         const Mistakes& m = s.mistakes;
         std::string t = std::string(m.dropHandedness ? "handedness dropped " : "") + (m.skipGramSchmidt ? "no Gram-Schmidt " : "") +
                         (m.modelMatrixNormals ? "normals through the model matrix " : "") + (m.specularLeak ? "specular not cut " : "");
         return t.empty() ? std::string("correct") : t.substr(0, t.size() - 1);
       }},
      {"scale",
       [](const Context& c, const toml::node& n, Scene& s) { s.scale = readVec3(c, n, -20.0, 20.0, "[x, y, z]"); },
       [](const Scene& s) { return "scale " + formatNumber(s.scale.x) + ", " + formatNumber(s.scale.y) + ", " + formatNumber(s.scale.z); }},
      {"tbn_density",
       [](const Context& c, const toml::node& n, Scene& s) { s.overlays.frameDensity = readInteger(c, n, 1, 32); },
       [](const Scene& s) { return std::to_string(s.overlays.frameDensity) + " frames per patch side"; }},
      {"probe",
       [](const Context& c, const toml::node& n, Scene& s) {
         if (n.is_string() && readString(c, n) == "none") {
           s.overlays.probe.reset();
           return;
         }
         const toml::array& a = readArray(c, n, 2, 2, "[x, y] (a pixel of a 1280x720 frame) or \"none\"");
         s.overlays.probe = glm::ivec2(readInteger(c, a[0], 0, kLessonFrameWidth - 1),
                                       readInteger(c, a[1], 0, kLessonFrameHeight - 1));
       },
       [](const Scene& s) {
         return s.overlays.probe ? "probe " + std::to_string(s.overlays.probe->x) + ", " + std::to_string(s.overlays.probe->y)
                                 : std::string("no probe");
       }},
  };
  return keys;
}

// Keys of a step that are not scene keys: they belong to that step alone.
constexpr std::string_view kStepOnlyKeys[] = {"caption", "caption_hr", "compare", "compare_mode", "wipe",
                                              "labels", "labels_hr", "animate", "picture"};
constexpr std::string_view kTopKeys[] = {"title", "title_hr", "step"};

bool isSceneKey(std::string_view k) {
  const auto& keys = sceneKeys();
  return std::any_of(keys.begin(), keys.end(), [&](const SceneKey& s) { return s.name == k; });
}

template <typename List>
std::string joined(const List& list) {
  std::string s;
  for (const auto& k : list) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

std::string sceneKeyList() {
  std::vector<std::string_view> names;
  for (const SceneKey& k : sceneKeys()) names.push_back(k.name);
  return joined(names);
}

// Applies every scene key of `table` to `scene`, in sceneKeys() order. Unknown keys are errors;
// `allowed` are the other keys the caller reads itself.
void applySceneKeys(const Context& base, const toml::table& table, Scene& scene,
                    std::span<const std::string_view> allowed, const std::string& where) {
  for (auto&& [key, node] : table) {
    const std::string_view k = key.str();
    if (isSceneKey(k) || std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string known = sceneKeyList();
    if (!allowed.empty()) known += ", " + joined(allowed);
    throw LessonError(base.file, int(key.source().begin.line), std::string(k),
                      "unknown key in " + where + " (known: " + known + ")");
  }
  for (const SceneKey& k : sceneKeys())
    if (const toml::node* n = table.get(k.name)) k.read(Context{base.file, base.folder, std::string(k.name)}, *n, scene);
}

// Normal and depth map files come in pairs: the shading needs both to describe one surface.
void checkMapPair(const Context& base, const toml::table& table, const Scene& scene, int line) {
  if (scene.bumps.normalMapFile.empty() == scene.bumps.depthMapFile.empty()) return;
  const char* missing = scene.bumps.normalMapFile.empty() ? "normal_map" : "depth_map";
  const char* given = scene.bumps.normalMapFile.empty() ? "depth_map" : "normal_map";
  const toml::node* n = table.get(given);
  throw LessonError(base.file, n ? lineOf(*n) : line, missing,
                    std::string("missing: ") + given + " needs " + missing + " too (both describe one surface)");
}

std::string readCaption(const Context& base, const toml::table& step, std::string_view key) {
  const toml::node* n = step.get(key);
  if (!n) return {};
  Context c{base.file, base.folder, std::string(key)};
  std::string text = readString(c, *n);
  if (text.size() > 2000) fail(c, *n, "caption is " + std::to_string(text.size()) + " bytes; keep it to a few lines");
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::pair<std::string, std::string> readLabels(const Context& base, const toml::table& step, std::string_view key) {
  const toml::node* n = step.get(key);
  if (!n) return {};
  Context c{base.file, base.folder, std::string(key)};
  const toml::array& a = readArray(c, *n, 2, 2, "[\"label of the step\", \"label of the comparison\"]");
  return {readString(c, a[0]), readString(c, a[1])};
}

// Labels made from the keys a compare table changes: "frame orthonormal" / "frame general".
void autoLabels(const toml::table& compare, const Scene& a, const Scene& b, LessonStep& step) {
  for (const SceneKey& k : sceneKeys()) {
    if (!compare.get(k.name)) continue;
    step.labelA += (step.labelA.empty() ? "" : ", ") + k.describe(a);
    step.labelB += (step.labelB.empty() ? "" : ", ") + k.describe(b);
  }
}

LessonStep readStep(const Context& base, const toml::table& table, const Scene& previous) {
  LessonStep step;
  step.line = lineOf(table);
  step.scene = previous;
  applySceneKeys(base, table, step.scene, kStepOnlyKeys, "a [[step]]");
  checkMapPair(base, table, step.scene, step.line);
  step.caption = readCaption(base, table, "caption");
  step.captionHr = readCaption(base, table, "caption_hr");
  if (const toml::node* animate = table.get("animate")) {  // what starts moving when the step opens
    Context ac{base.file, base.folder, "animate"};
    const toml::array* list = animate->as_array();
    if (!list) fail(ac, *animate, "expected a list such as [\"camera\", \"light\"], got " + typeName(*animate));
    for (const toml::node& item : *list) {
      const std::string what = readString(ac, item);
      if (what == "camera") step.orbitCamera = true;
      else if (what == "light") step.orbitLight = true;
      else fail(ac, item, "unknown motion '" + what + "' (use camera, light)");
    }
  }

  const toml::node* compare = table.get("compare");
  if (const toml::node* picture = table.get("picture")) {
    Context pc{base.file, base.folder, "picture"};
    if (compare) fail(pc, *picture, "a picture step shows no scene, so it compares none: drop compare");
    step.picture = readFileInFolder(pc, *picture, "picture");
    try {
      checkPicture(step.picture);  // a broken chart is the lesson's error, found before the class
    } catch (const ImageError& e) {
      fail(pc, *picture, e.what());
    }
  }
  const toml::node* mode = table.get("compare_mode");
  const toml::node* wipe = table.get("wipe");
  for (std::string_view k : {"compare_mode", "wipe", "labels", "labels_hr"})
    if (!compare && table.get(k))
      throw LessonError(base.file, lineOf(*table.get(k)), std::string(k), "only means something with a compare table");
  if (!compare) return step;

  Context c{base.file, base.folder, "compare"};
  const toml::table* ct = compare->as_table();
  if (!ct) fail(c, *compare, "expected a table such as { method = \"gouraud\" }, got " + typeName(*compare));
  if (ct->empty()) fail(c, *compare, "the comparison changes nothing; name at least one key");
  Scene other = step.scene;
  applySceneKeys(base, *ct, other, {}, "compare");
  checkMapPair(base, *ct, other, lineOf(*compare));
  step.compare = other;
  if (mode) {
    step.mode = readChoice<CompareMode>(
        Context{base.file, base.folder, "compare_mode"}, *mode,
        [](std::string_view k) -> std::optional<CompareMode> {
          if (k == "split") return CompareMode::Split;
          if (k == "wipe") return CompareMode::Wipe;
          if (k == "difference") return CompareMode::Difference;
          return std::nullopt;
        },
        "compare mode", "split|wipe|difference");
  }
  if (wipe) {
    Context wc{base.file, base.folder, "wipe"};
    if (step.mode != CompareMode::Wipe) fail(wc, *wipe, "only for compare_mode = \"wipe\"");
    step.wipe = float(readNumber(wc, *wipe, 0.0, 1.0));
  }
  std::tie(step.labelA, step.labelB) = readLabels(base, table, "labels");
  std::tie(step.labelAHr, step.labelBHr) = readLabels(base, table, "labels_hr");
  if (step.labelA.empty() && step.labelB.empty()) autoLabels(*ct, step.scene, other, step);
  if (step.labelAHr.empty() && step.labelBHr.empty()) {
    step.labelAHr = step.labelA;
    step.labelBHr = step.labelB;
  }
  return step;
}

// The key on a line of TOML, for syntax errors: "method = wood" -> "method".
std::string keyOnLine(std::string_view text, int line) {
  std::size_t start = 0;
  for (int i = 1; i < line && start != std::string_view::npos; ++i) {
    start = text.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos || start >= text.size()) return {};
  std::string_view row = text.substr(start, text.find('\n', start) - start);
  const std::size_t eq = row.find('=');
  if (eq == std::string_view::npos) return {};
  std::string_view key = row.substr(0, eq);
  while (!key.empty() && (key.front() == ' ' || key.front() == '\t')) key.remove_prefix(1);
  while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
  if (key.empty() || key.size() > 64 || key.find_first_of("[]#\"'") != std::string_view::npos) return {};
  return std::string(key);
}

}  // namespace

std::string lessonStepKeyList() { return sceneKeyList() + ", " + joined(kStepOnlyKeys); }

Lesson parseLesson(std::string_view text, const fs::path& file) {
  if (text.size() > kMaxLessonFileBytes)
    throw LessonError(file, 1, "", "file is " + std::to_string(text.size()) + " bytes, over the 1 MiB a lesson may have");
  toml::table doc;
  try {
    doc = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    const int line = int(e.source().begin.line);
    throw LessonError(file, line, keyOnLine(text, line),
                      "not valid TOML (column " + std::to_string(e.source().begin.column) + "): " +
                          std::string(e.description()));
  }
  const Context base{file, file.parent_path().empty() ? fs::path(".") : file.parent_path(), ""};

  for (auto&& [key, node] : doc)
    if (std::find(std::begin(kTopKeys), std::end(kTopKeys), key.str()) == std::end(kTopKeys))
      throw LessonError(file, int(key.source().begin.line), std::string(key.str()),
                        "unknown key at the top of a lesson (known: " + joined(kTopKeys) +
                            "; scene keys go in a [[step]])");

  Lesson lesson;
  lesson.file = file;
  const toml::node* title = doc.get("title");
  if (!title) throw LessonError(file, 1, "title", "missing: every lesson needs a title = \"...\"");
  lesson.title = readString(Context{file, base.folder, "title"}, *title);
  if (const toml::node* hr = doc.get("title_hr")) lesson.titleHr = readString(Context{file, base.folder, "title_hr"}, *hr);

  const toml::node* steps = doc.get("step");
  if (!steps) throw LessonError(file, 1, "step", "the lesson has no steps (add [[step]] tables)");
  const toml::array* list = steps->as_array();
  if (!list || !list->is_array_of_tables())
    throw LessonError(file, lineOf(*steps), "step", "expected [[step]] tables, got " + typeName(*steps));
  if (list->empty()) throw LessonError(file, lineOf(*steps), "step", "the lesson has no steps (add [[step]] tables)");

  Scene scene;  // the first step starts from the default scene
  for (const toml::node& s : *list) {
    lesson.steps.push_back(readStep(base, *s.as_table(), scene));
    scene = lesson.steps.back().scene;
  }
  return lesson;
}

Lesson loadLesson(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw LessonError(file, 0, "", "no such lesson file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw LessonError(file, 0, "", "cannot read: " + ec.message());
  // Checked before reading, so a huge file is never loaded.
  if (size > kMaxLessonFileBytes)
    throw LessonError(file, 1, "", "file is " + std::to_string(size) + " bytes, over the 1 MiB a lesson may have");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw LessonError(file, 0, "", "cannot read the file");
  return parseLesson(text.str(), file);
}

std::vector<fs::path> lessonFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace bumplab
