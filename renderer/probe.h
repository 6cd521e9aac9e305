// The pixel probe: the surface point behind one pixel, and every number its colour is made of —
// the vectors L, N, R, V (H), each term of the lighting equation and, for the bump methods, the
// tangent-space vectors, the map normal and the parallax offset. It repeats on the CPU, step by
// step, what the method's shader does on the GPU, so the numbers a student reads are the
// numbers the pixel was computed from (tests/probe_test.cpp checks that they are).
#pragma once
#include "renderer/camera.h"
#include "renderer/mesh.h"
#include "renderer/phong_model.h"
#include "renderer/scene.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bumplab {

class Renderer;

// Where the ray through a pixel's centre first meets a mesh: the CPU's stand-in for the
// rasteriser (Möller–Trumbore in double precision, brute force over the triangles).
struct PixelHit {
  std::size_t triangle;   // index of the triangle's first index in mesh.indices
  glm::vec3 barycentric;  // weights of its three vertices: what the GPU interpolates with
  glm::vec3 position;
};
// (x, y) counts pixels from the top left, as images and Overlays::probe do; the mesh is drawn
// through `model`, and `position` is in the world.
std::optional<PixelHit> castPixelRay(const Mesh& mesh, const OrbitCamera& camera, int width,
                                     int height, int x, int y, const glm::mat4& model = glm::mat4(1.0f));

// The scene's model matrix as Renderer::setUniforms sets it: a scale about the teapot's centre.
// Positions and tangents go through it, normals through its inverse transpose (or through the
// matrix itself, the modelMatrixNormals mistake).
struct ModelTransform {
  explicit ModelTransform(const Scene& scene);
  glm::mat4 model;
  glm::mat3 normals;
  bool mirrors;  // det < 0: the renderer turns the front-face winding round with it
  glm::vec3 point(glm::vec3 p) const { return glm::vec3(model * glm::vec4(p, 1.0f)); }
  glm::vec3 vector(glm::vec3 v) const { return glm::mat3(model) * v; }
  glm::vec3 normal(glm::vec3 n) const { return normals * n; }
};

// What the bump methods add: the steps of shaders/tangent_space.glsl and the method's shader.
struct BumpProbe {
  glm::vec2 st{0.0f};           // texture coordinates uv·tiles, before any parallax shift
  bool generalInverse = false;  // the general inverse TBN was used (else Gram–Schmidt + transpose)
  glm::mat3 inverseTBN{1.0f};   // scene -> tangent space
  glm::vec3 Lt{0.0f}, Vt{0.0f}; // light and view vectors in tangent space
  float depth = 0.0f;           // d where the method settled (read at st for parallax, marched for steep/pom/relief)
  glm::vec2 offset{0.0f};       // parallax shift of st; the map normal is read at st + offset
  int layers = 0;               // layers marched (steep, pom, relief; relief adds its refinement steps)
  float shadow = 1.0f;          // self-shadow factor, 0 or 1
  glm::vec3 mapNormal{0.0f};    // n decoded from the normal map
  glm::vec3 bumpedNormal{0.0f}; // N' in scene space, the normal the bumped lighting uses
  float mipLevel = 0.0f;        // level of detail the normal map was read at (0 = full size)
};

struct ProbeResult {
  glm::ivec2 pixel{0};
  Method method = Method::Phong;
  bool hit = false;      // false: the pixel shows the background and nothing below is set
  bool exact = true;     // false where the CPU cannot repeat the GPU's computation (see note)
  std::string note;      // what the numbers are, where that is not obvious (Gouraud, flat, displaced)

  glm::vec3 position{0.0f};  // where the lighting was evaluated: the hit, or the centroid for flat
  glm::vec2 uv{0.0f};        // patch parameters at the hit
  bool frontFacing = true;   // false: the inside of the teapot, seen through its opening
  bool degenerate = false;   // the frame comes (mostly) from a degenerate vertex
  glm::vec3 tangent{0.0f}, bitangent{0.0f};  // interpolated dP/du, dP/dv (as the shaders see them)
  glm::vec3 smoothNormal{0.0f};              // interpolated unit normal, turned toward the viewer

  // Unit vectors in scene space. N is the normal of the diffuse term (the bumped one for the bump
  // methods), R the mirror of L about the normal of the specular term, H = normalize(L + V).
  glm::vec3 L{0.0f}, N{0.0f}, R{0.0f}, V{0.0f}, H{0.0f};
  float lightDistance = 0.0f;
  float LdotN = 0.0f, RdotV = 0.0f, NdotH = 0.0f;

  PhongTerms terms;          // ka·Ia, kd·(L·N)·Ii, ks·(R·V)^n·Ii as the pixel adds them
  glm::vec3 colour{0.0f};    // the pixel's value before 8-bit rounding (a debug view's colour if one is on)
  std::optional<BumpProbe> bump;
};

// Probes pixels of a Scene rendered at width x height. Keeps CPU copies of the maps it reads.
class PixelProber {
 public:
  explicit PixelProber(std::filesystem::path dataDir);
  ~PixelProber();
  // `renderer` gives the mesh drawn and the maps' parameters (strength, tiles). Throws what
  // loading the maps throws.
  ProbeResult probe(Renderer& renderer, const Scene& scene, int width, int height, glm::ivec2 pixel);

 private:
  struct Maps;
  const Maps& maps(const BumpSettings& bumps);
  std::filesystem::path dataDir_;
  std::map<std::string, std::unique_ptr<Maps>> maps_;
};

// One JSON object (no trailing newline), for `render --stats`.
std::string probeJson(const ProbeResult& probe);
// Short lines a panel or a terminal shows, the equation's terms one per line.
std::vector<std::string> probeLines(const ProbeResult& probe);

}  // namespace bumplab
