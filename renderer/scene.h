// Everything one frame depends on. The renderer draws a Scene; lessons and the command line
// build one. Plain data, so a lesson step can change only what differs from the previous step.
#pragma once
#include "renderer/camera.h"
#include "renderer/phong_model.h"

#include <optional>
#include <string>
#include <string_view>

namespace bumplab {

enum class Method {
  Flat, Gouraud, Phong, Blinn,                            // smooth shading
  Normal, Parallax, OffsetLimited, Steep, Pom, Relief,   // bumps faked per pixel
  Displaced,                                             // the real bumpy geometry
};
enum class Model { Teapot, Plane };
enum class TbnFrame { Orthonormal, General };
enum class DebugView { Shaded, LightTangent, MapNormal, NdotL, ParallaxOffset, Layers };

bool usesMaps(Method m);  // every method from Normal on

std::string_view methodKey(Method m);
std::optional<Method> parseMethod(std::string_view key);
std::string_view modelKey(Model m);
std::optional<Model> parseModel(std::string_view key);
std::string methodKeyList();  // "flat|gouraud|...|displaced", for help and error messages
std::string_view frameKey(TbnFrame f);
std::optional<TbnFrame> parseFrame(std::string_view key);
std::string_view debugViewKey(DebugView v);
std::optional<DebugView> parseDebugView(std::string_view key);
std::string debugViewKeyList();

inline constexpr int kMaxLevel = 1024;     // tessellation levels 1..kMaxLevel
inline constexpr int kMaxMeshLevel = 128;  // meshes kept in memory; displaced goes finer, on the GPU
// Level 0: chosen for the view and the image size (renderer/tessellation_level.h): the fewest
// quads whose chord error stays under half a pixel.
inline constexpr int kAutoLevel = 0;

// The maps and the parameters of the bump methods.
struct BumpSettings {
  std::string maps = "bricks";   // a shipped set in media/maps, unless the files below are given
  std::string normalMapFile;     // user-supplied maps (both, or neither)
  std::string depthMapFile;
  bool greenDown = false;        // read the normal map as DirectX (-Y)
  float mapStrength = 0.0f;      // user maps: depth of d = 1 in tile widths (0: the set's own)
  float tiles = 0.0f;            // map repeats per patch (0: the set's own)
  float depthScale = 0.08f;      // s, world units: P' = P - s*d*N
  int minLayers = 8, maxLayers = 32;
  // POM and relief: besides the view angle, no more layers than the offset crosses pixels on
  // screen, one layer per this many pixels (0: by view angle alone, as Tatarchuk 2006). Half a
  // pixel: the ray sampled at twice the pixel rate, the bench's measured balance.
  float pixelsPerLayer = 0.5f;
  int refineSteps = 5;
  TbnFrame frame = TbnFrame::General;
  bool bumpSpecular = true;      // --bumps all (true) or diffuse (false)
  bool selfShadow = true;
  DebugView view = DebugView::Shaded;
};

// The common mistakes, each a switch so a lesson can show it beside the correct result. (Two more
// are plain settings: a flipped green channel is BumpSettings::greenDown on an OpenGL map, the
// transpose instead of the general inverse is TbnFrame::Orthonormal.)
struct Mistakes {
  bool dropHandedness = false;      // B = N x T always, even where the frame is mirrored
  bool skipGramSchmidt = false;     // T and B merely normalised, then transposed as if orthonormal
  bool modelMatrixNormals = false;  // normals through the model matrix, not its inverse transpose
  bool specularLeak = false;        // the highlight not cut where L.N <= 0
};

std::string mistakesKeyList();  // "no-handedness|no-gram-schmidt|model-matrix-normals|specular-leak"
// Sets the mistake named `key`; false when there is no such mistake.
bool setMistake(Mistakes& mistakes, std::string_view key);

// What is drawn over the shaded surface, in 3D (renderer/overlays).
struct Overlays {
  bool tangentFrames = false;  // T red, B green, N blue at a grid of surface points
  int frameDensity = 4;        // frames per patch side
  bool vectors = false;        // L, N, R, V (and H for Blinn) at the probe point
  bool wireframe = false;
  bool light = false;          // the point light's position
  std::optional<glm::ivec2> probe;  // pixel (x, y from the top left) for the vectors and numbers
};

struct Scene {
  Method method = Method::Phong;
  Model model = Model::Teapot;
  int level = kAutoLevel;  // N x N quads per patch, or kAutoLevel
  LightingTerms terms;
  OrbitCamera camera;
  Light light;
  Material material;
  BumpSettings bumps;
  Overlays overlays;
  Mistakes mistakes;
  glm::vec3 scale{1.0f};  // the model matrix: a scale about the teapot's centre (-1 mirrors)
  glm::vec3 background{0.06f, 0.07f, 0.09f};
};

}  // namespace bumplab
