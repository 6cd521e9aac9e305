#include "lessons/runner/scene_options.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

namespace bumplab {
namespace {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.emplace_back();
  return parts;
}

}  // namespace

float parseFiniteFloat(const std::string& option, const std::string& text) {
  float value = 0.0f;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw CLI::ValidationError(option, "'" + text + "' is not a number");
  if (!std::isfinite(value)) throw CLI::ValidationError(option, "'" + text + "' is not finite");
  return value;
}

LightingTerms parseTerms(const std::string& option, const std::string& text) {
  LightingTerms t{false, false, false};
  if (text == "none") return t;
  for (const std::string& term : splitCommas(text)) {
    if (term == "ambient") t.ambient = true;
    else if (term == "diffuse") t.diffuse = true;
    else if (term == "specular") t.specular = true;
    else
      throw CLI::ValidationError(option, "unknown term '" + term +
                                             "' (use ambient,diffuse,specular or none)");
  }
  return t;
}

OrbitCamera parseCamera(const std::string& option, const std::string& text, OrbitCamera base) {
  auto parts = splitCommas(text);
  if (parts.size() < 2 || parts.size() > 3)
    throw CLI::ValidationError(option, "expected AZ,EL[,DIST] in degrees, got '" + text + "'");
  base.azimuthDeg = parseFiniteFloat(option, parts[0]);
  base.elevationDeg = parseFiniteFloat(option, parts[1]);
  if (std::abs(base.elevationDeg) > 90.0f)
    throw CLI::ValidationError(option, "elevation must be within -90..90 degrees");
  if (parts.size() == 3) {
    base.distance = parseFiniteFloat(option, parts[2]);
    if (base.distance < 1.0f || base.distance > 100.0f)
      throw CLI::ValidationError(option, "distance must be within 1..100");
  }
  return base;
}

glm::vec3 parseVec3(const std::string& option, const std::string& text) {
  auto parts = splitCommas(text);
  if (parts.size() != 3) throw CLI::ValidationError(option, "expected X,Y,Z, got '" + text + "'");
  return {parseFiniteFloat(option, parts[0]), parseFiniteFloat(option, parts[1]),
          parseFiniteFloat(option, parts[2])};
}

void parseSize(const std::string& option, const std::string& text, int& width, int& height) {
  auto x = text.find('x');
  auto toInt = [&](const std::string& s) {
    int v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty())
      throw CLI::ValidationError(option, "expected WxH, got '" + text + "'");
    return v;
  };
  if (x == std::string::npos) throw CLI::ValidationError(option, "expected WxH, got '" + text + "'");
  width = toInt(text.substr(0, x));
  height = toInt(text.substr(x + 1));
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw CLI::ValidationError(option, "size " + text + " is outside 1x1..8192x8192");
}

namespace {

int parseInt(const std::string& option, const std::string& text) {
  int v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw CLI::ValidationError(option, "'" + text + "' is not a whole number");
  return v;
}

void addBumpOptions(CLI::App& command, BumpSettings& b) {
  command.add_option("--maps", b.maps, "shipped map set: bricks (default), stones, dent, bump, fine")
      ->type_name("NAME");
  command.add_option("--normal-map", b.normalMapFile, "your own normal map (PNG, 8 or 16 bit RGB)")
      ->type_name("FILE");
  command.add_option("--depth-map", b.depthMapFile, "your own depth map (PNG, 8 or 16 bit grey)")
      ->type_name("FILE");
  command.add_option_function<std::string>(
             "--green",
             [&b](const std::string& t) {
               if (t == "opengl") b.greenDown = false;
               else if (t == "directx") b.greenDown = true;
               else throw CLI::ValidationError("--green", "use opengl (+Y) or directx (-Y), not '" + t + "'");
             },
             "normal map green channel: opengl (+Y, default) or directx (-Y)")
      ->type_name("opengl|directx");
  command.add_option_function<std::string>(
             "--frame",
             [&b](const std::string& t) {
               auto f = parseFrame(t);
               if (!f) throw CLI::ValidationError("--frame", "use orthonormal or general, not '" + t + "'");
               b.frame = *f;
             },
             "inverse TBN: general (rows BxN, NxT, TxB over det; default) or orthonormal (transpose)")
      ->type_name("orthonormal|general");
  command.add_option_function<std::string>(
             "--bumps",
             [&b](const std::string& t) {
               if (t == "all") b.bumpSpecular = true;
               else if (t == "diffuse") b.bumpSpecular = false;
               else throw CLI::ValidationError("--bumps", "use diffuse or all, not '" + t + "'");
             },
             "bumps on the diffuse term only, or on diffuse and specular (default)")
      ->type_name("diffuse|all");
  command.add_option_function<std::string>(
             "--depth-scale",
             [&b](const std::string& t) {
               float s = parseFiniteFloat("--depth-scale", t);
               if (s < 0.0f || s > 10.0f) throw CLI::ValidationError("--depth-scale", "must be within 0..10 (world units)");
               b.depthScale = s;
             },
             "s: world depth of the deepest point of the depth map")
      ->type_name("S");
  command.add_option_function<std::string>(
             "--layers",
             [&b](const std::string& t) {
               auto comma = t.find(',');
               if (comma == std::string::npos) throw CLI::ValidationError("--layers", "expected MIN,MAX, got '" + t + "'");
               int lo = parseInt("--layers", t.substr(0, comma)), hi = parseInt("--layers", t.substr(comma + 1));
               if (lo < 1 || hi < lo || hi > 256) throw CLI::ValidationError("--layers", "need 1 <= MIN <= MAX <= 256");
               b.minLayers = lo;
               b.maxLayers = hi;
             },
             "layer counts for steep (MAX), POM and relief (MIN..MAX by view angle)")
      ->type_name("MIN,MAX");
  command.add_option_function<std::string>(
             "--pixels-per-layer",
             [&b](const std::string& t) {
               float p = parseFiniteFloat("--pixels-per-layer", t);
               if (p < 0.0f || p > 64.0f) throw CLI::ValidationError("--pixels-per-layer", "must be within 0..64");
               b.pixelsPerLayer = p;
             },
             "POM and relief: at most one layer per P pixels the offset crosses on screen (0: by view angle alone)")
      ->type_name("P");
  command.add_option_function<std::string>(
             "--refine",
             [&b](const std::string& t) {
               int n = parseInt("--refine", t);
               if (n < 0 || n > 16) throw CLI::ValidationError("--refine", "must be within 0..16");
               b.refineSteps = n;
             },
             "relief mapping's binary refinement steps")
      ->type_name("N");
  command.add_option_function<std::string>(
             "--shadows",
             [&b](const std::string& t) {
               if (t == "on") b.selfShadow = true;
               else if (t == "off") b.selfShadow = false;
               else throw CLI::ValidationError("--shadows", "use on or off, not '" + t + "'");
             },
             "self-shadowing for steep, pom and relief (default on)")
      ->type_name("on|off");
  command.add_option_function<std::string>(
             "--view",
             [&b](const std::string& t) {
               auto v = parseDebugView(t);
               if (!v) throw CLI::ValidationError("--view", "unknown view '" + t + "' (use " + debugViewKeyList() + ")");
               b.view = *v;
             },
             "debug view: " + debugViewKeyList())
      ->type_name("KEY");
  command.add_option_function<std::string>(
             "--tiles",
             [&b](const std::string& t) {
               float n = parseFiniteFloat("--tiles", t);
               if (n <= 0.0f || n > 64.0f) throw CLI::ValidationError("--tiles", "must be within 0..64");
               b.tiles = n;
             },
             "map repeats per patch (default: the map set's own)")
      ->type_name("N");
  command.add_option_function<std::string>(
             "--map-strength",
             [&b](const std::string& t) {
               float k = parseFiniteFloat("--map-strength", t);
               if (k <= 0.0f || k > 10.0f) throw CLI::ValidationError("--map-strength", "must be within 0..10");
               b.mapStrength = k;
             },
             "your normal map's depth of d = 1 in tile widths (default: the set's own, 0.02 for your maps)")
      ->type_name("K");
}

// --overlay tbn,vectors,wireframe,light (or none): which overlays are on.
void setOverlays(const std::string& text, Overlays& o) {
  o.tangentFrames = o.vectors = o.wireframe = o.light = false;
  if (text == "none") return;
  for (const std::string& name : splitCommas(text)) {
    if (name == "tbn") o.tangentFrames = true;
    else if (name == "vectors") o.vectors = true;
    else if (name == "wireframe") o.wireframe = true;
    else if (name == "light") o.light = true;
    else throw CLI::ValidationError("--overlay", "unknown overlay '" + name + "' (use tbn,vectors,wireframe,light or none)");
  }
}

void addOverlayOptions(CLI::App& command, Overlays& o) {
  command.add_option_function<std::string>(
             "--overlay", [&o](const std::string& t) { setOverlays(t, o); },
             "draw over the surface: any of tbn (tangent frames), vectors (L, N, R, V at the probe), "
             "wireframe, light; or none")
      ->type_name("LIST");
  command.add_option_function<std::string>(
             "--frame-density",
             [&o](const std::string& t) {
               int n = parseInt("--frame-density", t);
               if (n < 1 || n > 32) throw CLI::ValidationError("--frame-density", "must be within 1..32");
               o.frameDensity = n;
             },
             "tangent frames per patch side (default 4)")
      ->type_name("N");
  command.add_option_function<std::string>(
             "--probe",
             [&o](const std::string& t) {
               auto parts = splitCommas(t);
               if (parts.size() != 2) throw CLI::ValidationError("--probe", "expected X,Y in pixels, got '" + t + "'");
               glm::ivec2 p(parseInt("--probe", parts[0]), parseInt("--probe", parts[1]));
               if (p.x < 0 || p.y < 0) throw CLI::ValidationError("--probe", "pixels count from 0 at the top left");
               o.probe = p;
             },
             "the pixel (from the top left) whose numbers --stats prints and where --overlay vectors "
             "draws the arrows (default: the image centre)")
      ->type_name("X,Y");
}

}  // namespace

void addSceneOptions(CLI::App& command, SceneOptions& o) {
  command.add_option_function<std::string>(
             "--method",
             [&o](const std::string& key) {
               auto m = parseMethod(key);
               if (!m)
                 throw CLI::ValidationError("--method", "unknown method '" + key + "' (use " +
                                                            methodKeyList() + ")");
               o.scene.method = *m;
             },
             "shading method: " + methodKeyList())
      ->type_name("KEY");
  command.add_option_function<std::string>(
             "--model",
             [&o](const std::string& key) {
               auto m = parseModel(key);
               if (!m) throw CLI::ValidationError("--model", "unknown model '" + key + "' (use teapot|plane)");
               o.scene.model = *m;
             },
             "surface: teapot (default) or plane, the flat test patch")
      ->type_name("teapot|plane");
  command.add_option_function<std::string>(
             "--level",
             [&o](const std::string& t) {
               if (t == "auto") {
                 o.scene.level = kAutoLevel;
                 return;
               }
               const int n = parseInt("--level", t);
               if (n < 1 || n > kMaxLevel)
                 throw CLI::ValidationError("--level", "must be auto or within 1.." + std::to_string(kMaxLevel));
               o.scene.level = n;
             },
             "tessellation level: N x N quads per patch, or auto (default): the fewest whose chord error "
             "stays under half a pixel for this view and size")
      ->type_name("N|auto");
  command.add_option_function<std::string>(
             "--terms", [&o](const std::string& t) { o.scene.terms = parseTerms("--terms", t); },
             "lighting terms on: any of ambient,diffuse,specular, or none")
      ->type_name("LIST");
  command.add_option_function<std::string>(
             "--camera",
             [&o](const std::string& t) { o.scene.camera = parseCamera("--camera", t, o.scene.camera); },
             "orbit: azimuth (0 = from +z), elevation (+ = from above) in degrees, distance")
      ->type_name("AZ,EL[,DIST]");
  command.add_option_function<std::string>(
             "--light", [&o](const std::string& t) { o.scene.light.position = parseVec3("--light", t); },
             "point light position in world space (y up)")
      ->type_name("X,Y,Z");
  command.add_option_function<std::string>(
             "--shininess",
             [&o](const std::string& t) {
               float n = parseFiniteFloat("--shininess", t);
               if (n < 0.0f || n > 10000.0f)
                 throw CLI::ValidationError("--shininess", "must be within 0..10000");
               o.scene.material.shininess = n;
             },
             "specular exponent n")
      ->type_name("N");
  command.add_option_function<std::string>(
             "--attenuation",
             [&o](const std::string& t) {
               if (t == "none") o.scene.light.attenuation = Attenuation::None;
               else if (t == "d") o.scene.light.attenuation = Attenuation::Distance;
               else if (t == "d2") o.scene.light.attenuation = Attenuation::DistanceSquared;
               else throw CLI::ValidationError("--attenuation", "use none, d or d2, not '" + t + "'");
             },
             "divide the diffuse term by the distance to the light: none, d or d2")
      ->type_name("none|d|d2");
  addBumpOptions(command, o.scene.bumps);
  command.add_option_function<std::string>(
             "--mistake",
             [&o](const std::string& list) {
               std::stringstream ss(list);
               for (std::string m; std::getline(ss, m, ',');)
                 if (!setMistake(o.scene.mistakes, m))
                   throw CLI::ValidationError("--mistake", "unknown mistake '" + m + "' (use " + mistakesKeyList() + ")");
             },
             "show a common mistake: " + mistakesKeyList() + " (comma-separated)")
      ->type_name("LIST");
  command.add_option_function<std::string>(
             "--scale",
             [&o](const std::string& t) {
               glm::vec3 s = parseVec3("--scale", t);
               if (glm::any(glm::lessThan(glm::abs(s), glm::vec3(0.05f))) || glm::any(glm::greaterThan(glm::abs(s), glm::vec3(20.0f))))
                 throw CLI::ValidationError("--scale", "each factor must be within 0.05..20 in size (negative mirrors)");
               o.scene.scale = s;
             },
             "model matrix: scale about the teapot's centre, e.g. 1,0.5,1 (non-uniform) or -1,1,1 (mirror)")
      ->type_name("X,Y,Z");
  addOverlayOptions(command, o.scene.overlays);
  command.add_option_function<std::string>(
             "--size", [&o](const std::string& t) { parseSize("--size", t, o.width, o.height); },
             "image size in pixels (default 1280x720)")
      ->type_name("WxH");
}

}  // namespace bumplab
