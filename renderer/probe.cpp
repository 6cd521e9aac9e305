#include "renderer/probe.h"

#include "renderer/bump_textures.h"
#include "renderer/image.h"
#include "renderer/renderer.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace bumplab {
namespace {

// ---- The ray through a pixel, and where it meets a triangle ----

struct Ray {
  glm::dvec3 origin, direction;
};

Ray pixelRay(const OrbitCamera& camera, int width, int height, double x, double y) {
  const glm::mat4 inverse = glm::inverse(projectionMatrix(camera, float(width) / float(height)) *
                                         viewMatrix(camera));
  const float ndcX = float((x + 0.5) / width * 2.0 - 1.0);
  const float ndcY = float(1.0 - (y + 0.5) / height * 2.0);
  const glm::vec4 nearPoint = inverse * glm::vec4(ndcX, ndcY, -1.0f, 1.0f);
  const glm::vec4 farPoint = inverse * glm::vec4(ndcX, ndcY, 1.0f, 1.0f);
  const glm::dvec3 origin = glm::dvec3(nearPoint) / double(nearPoint.w);
  return {origin, glm::normalize(glm::dvec3(farPoint) / double(farPoint.w) - origin)};
}

glm::dvec3 corner(const Mesh& mesh, std::size_t triangle, int k) {
  return glm::dvec3(mesh.vertices[mesh.indices[triangle + std::size_t(k)]].position);
}

// Möller–Trumbore. Returns (distance along the ray, barycentric u, v) where the ray meets the
// triangle's plane; `inside` reports whether that point lies within the triangle.
std::optional<glm::dvec3> meetPlane(const Mesh& mesh, std::size_t triangle, const Ray& ray, bool& inside) {
  const glm::dvec3 a = corner(mesh, triangle, 0);
  const glm::dvec3 e1 = corner(mesh, triangle, 1) - a, e2 = corner(mesh, triangle, 2) - a;
  const glm::dvec3 p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const glm::dvec3 s = ray.origin - a, q = glm::cross(s, e1);
  const double u = glm::dot(s, p) / det, v = glm::dot(ray.direction, q) / det;
  inside = u >= 0.0 && v >= 0.0 && u + v <= 1.0;
  return glm::dvec3(glm::dot(e2, q) / det, u, v);
}

glm::vec3 weights(const glm::dvec3& tuv) { return {float(1.0 - tuv.y - tuv.z), float(tuv.y), float(tuv.z)}; }

// The same ray in the mesh's own coordinates. An affine map keeps barycentric weights and the
// ray's parameter, so a hit found there is the hit in the world.
Ray toModel(const Ray& world, const glm::mat4& model) {
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(model));
  return {glm::dvec3(inverse * glm::dvec4(world.origin, 1.0)), glm::dmat3(inverse) * world.direction};
}

// ---- What the vertex stage hands the fragment stage, interpolated at a point of a triangle ----

struct Interpolated {
  glm::vec3 position, normal, tangent, bitangent;  // world space, as shaders/surface.vert outputs them
  glm::vec2 uv;
  float degenerate;
};

Interpolated interpolate(const Mesh& mesh, std::size_t triangle, const glm::vec3& w, const ModelTransform& m) {
  Interpolated f{};
  for (int k = 0; k < 3; ++k) {
    const Vertex& v = mesh.vertices[mesh.indices[triangle + std::size_t(k)]];
    f.position += w[k] * v.position;
    f.normal += w[k] * v.normal;
    f.tangent += w[k] * v.tangent;
    f.bitangent += w[k] * v.bitangent;
    f.uv += w[k] * v.uv;
    f.degenerate += w[k] * v.degenerate;
  }
  f.position = m.point(f.position);
  f.normal = m.normal(f.normal);
  f.tangent = m.vector(f.tangent);
  f.bitangent = m.vector(f.bitangent);
  return f;
}

// ---- The maps, sampled as the GPU samples them ----
//
// The GPU reads the maps with textureGrad (trilinear, GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT), the
// gradients being dFdx/dFdy of st. The probe does the same: it builds the mip chain with the 2x2
// box filter glGenerateMipmap uses (kept in float: that matches llvmpipe's levels better than
// rounding each to 8 bits), takes the gradients from the triangle's own st at the partners in the
// pixel's 2x2 quad (where the GPU takes its derivatives), and picks the level of detail by the GL
// formula λ = log2 max(|∂st/∂x|, |∂st/∂y|) in texels. Small renders read levels 5 to 8 of a
// 512-texel map, where one texel spans many bricks; what differs then is the GPU's rounding of its
// levels and filter weights: measured on llvmpipe, a median 5e-4 on the decoded map normal
// (tests/probe_test.cpp), amplified by depthScale / mapStrength in the bumped normal.

struct Texture {
  struct Level {
    int width, height;
    std::vector<float> texels;  // rows top first, as in the PNG
  };
  int channels = 1;
  std::vector<Level> levels;

  float texel(const Level& l, int x, int y, int c) const {
    x = ((x % l.width) + l.width) % l.width;  // GL_REPEAT
    y = ((y % l.height) + l.height) % l.height;
    return l.texels[(std::size_t(y) * std::size_t(l.width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)];
  }

  // GL_LINEAR within one level. t grows up the image: row 0 is t = 1.
  glm::vec3 bilinear(int level, glm::vec2 st) const {
    const Level& l = levels[std::size_t(level)];
    const float x = st.x * float(l.width) - 0.5f, y = (1.0f - st.y) * float(l.height) - 0.5f;
    const float x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
    glm::vec3 out(0.0f);
    for (int c = 0; c < channels; ++c) {
      auto at = [&](int dx, int dy) { return texel(l, int(x0) + dx, int(y0) + dy, c); };
      out[c] = (1 - fy) * ((1 - fx) * at(0, 0) + fx * at(1, 0)) + fy * ((1 - fx) * at(0, 1) + fx * at(1, 1));
    }
    return out;
  }

  float lod(glm::vec2 dx, glm::vec2 dy) const {
    const glm::vec2 size(float(levels[0].width), float(levels[0].height));
    const float rho = std::max(glm::length(dx * size), glm::length(dy * size));
    return rho > 0.0f ? std::log2(rho) : -1.0f;
  }

  // textureGrad: magnification (λ <= 0) is bilinear on level 0, minification blends two levels.
  glm::vec3 sample(glm::vec2 st, glm::vec2 dx, glm::vec2 dy) const {
    const float lambda = std::min(lod(dx, dy), float(levels.size() - 1));
    if (lambda <= 0.0f) return bilinear(0, st);
    const int lower = int(std::floor(lambda));
    const float f = lambda - float(lower);
    if (lower + 1 >= int(levels.size())) return bilinear(lower, st);
    return (1.0f - f) * bilinear(lower, st) + f * bilinear(lower + 1, st);
  }
};

template <typename Convert>
Texture makeTexture(const Image& image, int channels, Convert convert) {
  Texture t;
  t.channels = channels;
  Texture::Level base{image.width, image.height, {}};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < channels; ++c) base.texels.push_back(convert(image.at(x, y, c)));
  t.levels.push_back(std::move(base));
  while (t.levels.back().width > 1 || t.levels.back().height > 1) {
    const Texture::Level& up = t.levels.back();
    Texture::Level down{std::max(up.width / 2, 1), std::max(up.height / 2, 1), {}};
    for (int y = 0; y < down.height; ++y)
      for (int x = 0; x < down.width; ++x)
        for (int c = 0; c < channels; ++c) {
          auto at = [&](int dx, int dy) {
            return t.texel(up, std::min(2 * x + dx, up.width - 1), std::min(2 * y + dy, up.height - 1), c);
          };
          down.texels.push_back(0.25f * (at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1)));
        }
    t.levels.push_back(std::move(down));
  }
  return t;
}

}  // namespace

struct PixelProber::Maps {
  Texture normal;  // on the 8-bit scale the shader decodes: n = (v·255 − 128) / 127
  Texture depth;
};

ModelTransform::ModelTransform(const Scene& s)
    : model(glm::translate(glm::mat4(1.0f), kTeapotCentre) * glm::scale(glm::mat4(1.0f), s.scale) *
            glm::translate(glm::mat4(1.0f), -kTeapotCentre)),
      normals(s.mistakes.modelMatrixNormals ? glm::mat3(model) : glm::transpose(glm::inverse(glm::mat3(model)))),
      mirrors(s.scale.x * s.scale.y * s.scale.z < 0.0f) {}

std::optional<PixelHit> castPixelRay(const Mesh& mesh, const OrbitCamera& camera, int width,
                                     int height, int x, int y, const glm::mat4& model) {
  const Ray world = pixelRay(camera, width, height, x, y), ray = toModel(world, model);
  std::optional<PixelHit> best;
  double bestT = 1e30;
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    bool inside = false;
    auto tuv = meetPlane(mesh, i, ray, inside);
    if (!tuv || !inside || tuv->x <= 0.0 || tuv->x >= bestT) continue;
    bestT = tuv->x;
    best = PixelHit{i, weights(*tuv), glm::vec3(world.origin + tuv->x * world.direction)};
  }
  return best;
}

PixelProber::PixelProber(std::filesystem::path dataDir) : dataDir_(std::move(dataDir)) {}
PixelProber::~PixelProber() = default;

const PixelProber::Maps& PixelProber::maps(const BumpSettings& b) {
  const bool user = !b.normalMapFile.empty();
  const std::string key = user ? b.normalMapFile + "|" + b.depthMapFile : b.maps;
  auto it = maps_.find(key);
  if (it != maps_.end()) return *it->second;
  const std::filesystem::path dir = dataDir_ / "media" / "maps";
  const Image normal = loadPng(user ? std::filesystem::path(b.normalMapFile) : dir / (b.maps + "_normal.png"));
  const Image depth = loadPng(user ? std::filesystem::path(b.depthMapFile) : dir / (b.maps + "_depth.png"));
  auto m = std::make_unique<Maps>();
  // As renderer/bump_textures.cpp uploads them: 16-bit normals re-expressed on the 8-bit scale.
  const bool wide = normal.bitDepth == 16;
  m->normal = makeTexture(normal, 3, [wide](float v) {
    return wide ? (128.0f + 127.0f * (v * 65535.0f - 32768.0f) / 32767.0f) / 255.0f : v;
  });
  m->depth = makeTexture(depth, 1, [](float v) { return v; });
  return *maps_.emplace(key, std::move(m)).first->second;
}

namespace {

// The parts of shaders/tangent_space.glsl, bump_lighting.glsl and layer_march.glsl a bump
// method's pixel runs through, in the same order and in float as the GPU computes.
struct BumpPixel {
  const Scene& scene;
  const Texture& normalMap;
  const Texture& depthMap;
  glm::vec2 dx, dy;  // ∂st/∂x, ∂st/∂y

  float depthAt(glm::vec2 st) const { return depthMap.sample(st, dx, dy).x; }
  glm::vec3 mapNormal(glm::vec2 st) const {
    glm::vec3 n = (normalMap.sample(st, dx, dy) * 255.0f - 128.0f) / 127.0f;
    if (scene.bumps.greenDown) n.y = -n.y;
    return n;
  }

  struct March {
    glm::vec2 st, previousSt;
    float depth = 0.0f, previousDepth = 0.0f;
    int layers = 0;
  };
  March linearSearch(glm::vec2 st, glm::vec2 shift, int layers) const {
    const float step = 1.0f / float(layers);
    March h{st, st};
    float mapDepth = depthAt(st);
    for (int i = 0; i < 256 && i < layers && h.depth < mapDepth; ++i) {
      h.previousSt = h.st;
      h.previousDepth = h.depth;
      h.st += shift * step;
      h.depth += step;
      ++h.layers;
      mapDepth = depthAt(h.st);
    }
    return h;
  }

  float selfShadow(glm::vec2 st, float depth, glm::vec3 Lt, int layers) const {
    if (Lt.z <= 0.0f) return 0.0f;
    if (depth <= 0.0f) return 1.0f;
    const int steps = std::max(int(float(layers) * depth), 1);
    const float step = depth / float(steps);
    const glm::vec2 shift = scene.bumps.depthScale * glm::vec2(Lt) / Lt.z * step;
    float rayDepth = depth;
    for (int i = 0; i < steps && i < 256; ++i) {
      st += shift;
      rayDepth -= step;
      if (depthAt(st) < rayDepth - 0.5f * step) return 0.0f;
    }
    return 1.0f;
  }
};

// The source's inverse of [T B N]: rows B×N, N×T, T×B over det = T·(B×N).
glm::mat3 generalInverseTBN(glm::vec3 T, glm::vec3 B, glm::vec3 N) {
  const float det = glm::dot(T, glm::cross(B, N));
  return glm::transpose(glm::mat3(glm::cross(B, N), glm::cross(N, T), glm::cross(T, B))) / det;
}

glm::mat3 orthonormalInverseTBN(glm::vec3 T, glm::vec3 B, glm::vec3 N, bool skipGramSchmidt) {
  const float handedness = glm::dot(glm::cross(T, B), N) < 0.0f ? -1.0f : 1.0f;
  if (skipGramSchmidt) return glm::transpose(glm::mat3(glm::normalize(T), glm::normalize(B), N));  // the mistake
  glm::vec3 Tn = T - N * glm::dot(N, T);
  Tn = glm::dot(Tn, Tn) > 1e-20f ? glm::normalize(Tn)
                                 : glm::normalize(glm::cross(N, std::abs(N.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 Bn = handedness * glm::cross(N, Tn);
  const float l = std::sqrt(glm::length(T) * glm::length(B));
  return glm::transpose(glm::mat3(Tn / l, Bn / l, N));
}

// shaders/layer_march.glsl's layerCount: by view angle, capped at the pixels the offset crosses.
int layerCount(const BumpSettings& b, glm::vec3 N, glm::vec3 V, glm::vec2 shift, glm::vec2 dx, glm::vec2 dy) {
  const float a = std::clamp(glm::dot(N, V), 0.0f, 1.0f);
  const int byAngle = int(float(b.maxLayers) + (float(b.minLayers) - float(b.maxLayers)) * a);  // GLSL mix, then int()
  const float det = dx.x * dy.y - dx.y * dy.x;
  if (b.pixelsPerLayer <= 0.0f || std::abs(det) < 1e-12f) return byAngle;
  const glm::vec2 pixels = glm::vec2(dy.y * shift.x - dy.x * shift.y, dx.x * shift.y - dx.y * shift.x) / det;
  return std::min(byAngle, std::max(int(std::ceil(glm::length(pixels) / b.pixelsPerLayer)), 2));
}

// Fills the vectors and their dot products. Nd: normal of the diffuse term, Ns: of the specular.
void setVectors(ProbeResult& r, glm::vec3 P, glm::vec3 Nd, glm::vec3 Ns, const Scene& s) {
  r.position = P;
  r.L = glm::normalize(s.light.position - P);
  r.V = glm::normalize(eyePosition(s.camera) - P);
  r.lightDistance = glm::distance(s.light.position, P);
  r.N = Nd;
  r.R = 2.0f * glm::dot(r.L, Ns) * Ns - r.L;
  r.H = glm::normalize(r.L + r.V);
  r.LdotN = glm::dot(r.L, Nd);
  r.RdotV = glm::dot(r.R, r.V);
  r.NdotH = glm::dot(Ns, r.H);
}

// The equation's terms with normal N; under the specularLeak mistake the highlight is kept where
// the light is behind the surface, as shaders/phong_model.glsl then keeps it.
PhongTerms phongAt(const Scene& s, glm::vec3 N, const ProbeResult& r, bool blinn = false) {
  PhongTerms t = evaluatePhong(s.light, s.material, s.terms, N, r.L, r.V, r.lightDistance, blinn);
  if (s.mistakes.specularLeak && s.terms.specular && glm::dot(r.L, N) <= 0.0f) {
    const float specularDot = blinn ? glm::dot(N, r.H) : glm::dot(2.0f * glm::dot(r.L, N) * N - r.L, r.V);
    t.specular = s.light.Ii * s.material.ks * std::pow(std::max(specularDot, 0.0f), s.material.shininess);
  }
  return t;
}

// A debug view's colour, as debugOrShaded in shaders/bump_lighting.glsl.
glm::vec3 debugColour(const Scene& s, const ProbeResult& r, const BumpProbe& b) {
  switch (s.bumps.view) {
    case DebugView::LightTangent: return 0.5f + 0.5f * glm::normalize(b.Lt);
    case DebugView::MapNormal: return 0.5f + 0.5f * b.mapNormal;
    case DebugView::NdotL: return glm::vec3(std::max(glm::dot(b.bumpedNormal, r.L), 0.0f));
    case DebugView::ParallaxOffset: return {0.5f + 10.0f * b.offset.x, 0.5f + 10.0f * b.offset.y, 0.5f};
    case DebugView::Layers: return glm::vec3(float(b.layers) / float(s.bumps.maxLayers));
    case DebugView::Shaded: break;
  }
  return r.terms.sum();
}

// The bump methods' pixel: shaders/tangent_space.glsl's surfacePixel, the method's shift of st,
// the map normal there, and bumpedColour.
void probeBump(ProbeResult& r, const Scene& s, const BumpTextures& textures, const Texture& normalMap,
               const Texture& depthMap, const Mesh& mesh, const ModelTransform& model, const PixelHit& hit,
               const Interpolated& f, int width, int height) {
  const float tiles = s.bumps.tiles > 0.0f ? s.bumps.tiles : textures.tiles;
  const float strength = s.bumps.mapStrength > 0.0f ? s.bumps.mapStrength : textures.strength;
  // st at the partners in the pixel's 2x2 quad, on this triangle's plane: the GPU's dFdx, dFdy.
  // Quads are aligned in GL window coordinates, whose y runs up.
  auto stAt = [&](int x, int y) {
    bool inside = false;
    auto tuv = meetPlane(mesh, hit.triangle, toModel(pixelRay(s.camera, width, height, x, y), model.model), inside);
    return tuv ? interpolate(mesh, hit.triangle, weights(*tuv), model).uv * tiles : f.uv * tiles;
  };
  const int windowY = height - 1 - r.pixel.y, quadX = r.pixel.x & ~1, quadY = windowY & ~1;
  const glm::vec2 dx = stAt(quadX + 1, r.pixel.y) - stAt(quadX, r.pixel.y);
  const glm::vec2 dy = stAt(r.pixel.x, height - 1 - (quadY + 1)) - stAt(r.pixel.x, height - 1 - quadY);
  const BumpPixel px{s, normalMap, depthMap, dx, dy};

  BumpProbe b;
  const glm::vec3 N = r.smoothNormal;
  const glm::vec3 T = f.tangent / tiles;  // ∂P/∂s = (∂P/∂u) / tiles
  glm::vec3 B = r.bitangent / tiles;
  if (s.mistakes.dropHandedness) {  // the mistake: B = N × T, whatever the frame's handedness
    B = glm::length(B) * glm::normalize(glm::cross(N, T));
    r.bitangent = B * tiles;
  }
  b.st = f.uv * tiles;
  const float det = glm::dot(T, glm::cross(B, N));
  const bool usable = std::abs(det) > 1e-12f * glm::length(T) * glm::length(B) &&
                      glm::length(T) * glm::length(B) > 1e-20f;
  b.generalInverse = s.bumps.frame == TbnFrame::General && usable;
  b.inverseTBN = b.generalInverse ? generalInverseTBN(T, B, N) : orthonormalInverseTBN(T, B, N, s.mistakes.skipGramSchmidt);
  setVectors(r, f.position, N, N, s);
  b.Lt = b.inverseTBN * r.L;
  b.Vt = b.inverseTBN * r.V;

  const glm::vec2 shift = -s.bumps.depthScale * glm::vec2(b.Vt) / std::max(b.Vt.z, 1e-4f);
  glm::vec2 st = b.st;
  switch (s.method) {
    case Method::Parallax:
    case Method::OffsetLimited:
      b.depth = px.depthAt(b.st);
      b.offset = s.method == Method::Parallax ? b.depth * shift : -s.bumps.depthScale * b.depth * glm::vec2(b.Vt);
      st = b.st + b.offset;
      break;
    case Method::Steep: {
      const auto h = px.linearSearch(b.st, shift, s.bumps.maxLayers);
      st = h.st;
      b.depth = h.depth;
      b.layers = h.layers;
      b.offset = st - b.st;
      if (s.bumps.selfShadow) b.shadow = px.selfShadow(st, b.depth, b.Lt, s.bumps.maxLayers);
      break;
    }
    case Method::Pom: {
      const int layers = layerCount(s.bumps, N, r.V, shift, dx, dy);
      const auto h = px.linearSearch(b.st, shift, layers);
      const float after = px.depthAt(h.st) - h.depth, before = px.depthAt(h.previousSt) - h.previousDepth;
      const float w = before - after > 1e-6f ? before / (before - after) : 1.0f;
      st = h.previousSt + w * (h.st - h.previousSt);
      b.depth = h.previousDepth + w * (h.depth - h.previousDepth);
      b.layers = h.layers;
      b.offset = st - b.st;
      if (s.bumps.selfShadow) b.shadow = px.selfShadow(st, b.depth, b.Lt, layers);
      break;
    }
    case Method::Relief: {
      const int layers = layerCount(s.bumps, N, r.V, shift, dx, dy);
      const auto h = px.linearSearch(b.st, shift, layers);
      glm::vec2 above = h.previousSt, below = h.st;
      float aboveDepth = h.previousDepth, belowDepth = h.depth;
      for (int i = 0; i < std::min(s.bumps.refineSteps, 16); ++i) {
        const glm::vec2 mid = 0.5f * (above + below);
        const float midDepth = 0.5f * (aboveDepth + belowDepth);
        if (px.depthAt(mid) <= midDepth) {
          below = mid;
          belowDepth = midDepth;
        } else {
          above = mid;
          aboveDepth = midDepth;
        }
      }
      st = below;
      b.depth = belowDepth;
      b.layers = h.layers + s.bumps.refineSteps;
      b.offset = st - b.st;
      if (s.bumps.selfShadow) b.shadow = px.selfShadow(st, b.depth, b.Lt, layers);
      break;
    }
    default: break;  // normal mapping: st as it is
  }
  b.mapNormal = px.mapNormal(st);
  b.mipLevel = std::max(normalMap.lod(dx, dy), 0.0f);
  const glm::vec3 g(s.bumps.depthScale / strength * glm::vec2(b.mapNormal), b.mapNormal.z);
  b.bumpedNormal = glm::normalize(glm::transpose(b.inverseTBN) * g);

  // bumpedColour: the bumped normal for diffuse (and specular unless bumps are on diffuse only);
  // nothing but ambient where the light is below the smooth surface.
  const glm::vec3 Ns = s.bumps.bumpSpecular ? b.bumpedNormal : N;
  setVectors(r, f.position, b.bumpedNormal, Ns, s);
  const PhongTerms bumped = phongAt(s, b.bumpedNormal, r), smooth = phongAt(s, N, r);
  const float lit = b.shadow * (glm::dot(N, r.L) > 0.0f || s.mistakes.specularLeak ? 1.0f : 0.0f);
  r.terms.ambient = bumped.ambient;
  r.terms.diffuse = lit * bumped.diffuse;
  r.terms.specular = lit * (s.bumps.bumpSpecular ? bumped.specular : smooth.specular);
  r.bump = b;
}

}  // namespace

ProbeResult PixelProber::probe(Renderer& renderer, const Scene& s, int width, int height, glm::ivec2 pixel) {
  ProbeResult r;
  r.pixel = pixel;
  r.method = s.method;
  // The displaced surface is probed on its smooth mesh (below), which stops at kMaxMeshLevel.
  const Mesh& mesh = renderer.cpuMesh(s.model, std::min(renderer.levelFor(s, width, height), kMaxMeshLevel));
  const ModelTransform model(s);
  const std::optional<PixelHit> hit = castPixelRay(mesh, s.camera, width, height, pixel.x, pixel.y, model.model);
  if (!hit) return r;
  r.hit = true;
  const Interpolated f = interpolate(mesh, hit->triangle, hit->barycentric, model);
  const glm::vec3 eye = eyePosition(s.camera);
  // The triangle's corners in the world, with the normals the vertex stage hands on.
  std::array<glm::vec3, 3> corner, cornerNormal;
  for (int k = 0; k < 3; ++k) {
    const Vertex& v = mesh.vertices[mesh.indices[hit->triangle + std::size_t(k)]];
    corner[std::size_t(k)] = model.point(v.position);
    cornerNormal[std::size_t(k)] = model.normal(v.normal);
  }
  const glm::vec3 faceNormal = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
  // gl_FrontFacing: counter-clockwise on screen (clockwise where the renderer mirrors), i.e. the
  // face's winding normal toward the eye.
  r.frontFacing = (glm::dot(faceNormal, eye - corner[0]) > 0.0f) != model.mirrors;
  r.uv = f.uv;
  r.degenerate = f.degenerate > 0.5f;
  r.tangent = f.tangent;
  r.bitangent = r.frontFacing ? f.bitangent : -f.bitangent;
  r.smoothNormal = glm::normalize(f.normal) * (r.frontFacing ? 1.0f : -1.0f);

  switch (s.method) {
    case Method::Flat: {  // shaders/flat.geom: the face normal, once, at the centroid
      glm::vec3 N = glm::normalize(faceNormal);
      if (glm::dot(N, cornerNormal[0] + cornerNormal[1] + cornerNormal[2]) < 0.0f) N = -N;
      const glm::vec3 centroid = (corner[0] + corner[1] + corner[2]) / 3.0f;
      if (glm::dot(N, eyePosition(s.camera) - centroid) < 0.0f) N = -N;  // the inside, lit from inside
      setVectors(r, centroid, N, N, s);
      r.terms = phongAt(s, N, r);
      r.note = "flat: evaluated once per triangle, at its centroid, with the face normal";
      break;
    }
    case Method::Gouraud: {  // shaders/gouraud.vert: per vertex, the colours interpolated
      const glm::vec3 N = r.smoothNormal;
      const float side = r.frontFacing ? 1.0f : -1.0f;  // the inside takes the back colours
      setVectors(r, hit->position, N, N, s);
      for (int k = 0; k < 3; ++k) {
        ProbeResult atCorner;
        const glm::vec3 Nk = side * glm::normalize(cornerNormal[std::size_t(k)]);
        setVectors(atCorner, corner[std::size_t(k)], Nk, Nk, s);
        const PhongTerms t = phongAt(s, atCorner.N, atCorner);
        r.terms.ambient += hit->barycentric[k] * t.ambient;
        r.terms.diffuse += hit->barycentric[k] * t.diffuse;
        r.terms.specular += hit->barycentric[k] * t.specular;
      }
      r.note = "gouraud: each term is the three vertices' terms interpolated; the vectors are the "
               "interpolated normal's, for comparison";
      break;
    }
    case Method::Phong:
    case Method::Blinn: {
      setVectors(r, hit->position, r.smoothNormal, r.smoothNormal, s);
      r.terms = phongAt(s, r.smoothNormal, r, s.method == Method::Blinn);
      break;
    }
    case Method::Displaced: {
      setVectors(r, hit->position, r.smoothNormal, r.smoothNormal, s);
      r.terms = phongAt(s, r.smoothNormal, r);
      r.exact = false;
      r.note = "displaced: the geometry is moved on the GPU; these are the smooth surface's numbers";
      break;
    }
    default: {
      const Maps& m = maps(s.bumps);
      probeBump(r, s, renderer.maps(s.bumps), m.normal, m.depth, mesh, model, *hit, f, width, height);
      break;
    }
  }
  r.colour = r.bump ? debugColour(s, r, *r.bump) : r.terms.sum();
  return r;
}

// ---- Printing ----

namespace {

std::string number(float v) {
  if (!std::isfinite(v)) return "null";  // JSON has no NaN
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", double(v));
  return text;
}
template <int N>
std::string array(const glm::vec<N, float>& v) {
  std::string out = "[";
  for (int i = 0; i < N; ++i) out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}
std::string fixed(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", double(v));
  return text;
}
template <int N>
std::string tuple(const glm::vec<N, float>& v) {
  std::string out = "(";
  for (int i = 0; i < N; ++i) out += (i ? ", " : "") + fixed(v[i]);
  return out + ")";
}

}  // namespace

std::string probeJson(const ProbeResult& r) {
  std::string j = "{\"pixel\": [" + std::to_string(r.pixel.x) + ", " + std::to_string(r.pixel.y) +
                  "], \"method\": \"" + std::string(methodKey(r.method)) + "\", \"hit\": " + (r.hit ? "true" : "false");
  if (!r.hit) return j + "}";
  j += ", \"exact\": " + std::string(r.exact ? "true" : "false");
  if (!r.note.empty()) j += ", \"note\": \"" + r.note + "\"";
  j += ", \"position\": " + array(r.position) + ", \"uv\": " + array(r.uv) +
       ", \"front_facing\": " + (r.frontFacing ? "true" : "false") +
       ", \"degenerate\": " + (r.degenerate ? "true" : "false") + ", \"T\": " + array(r.tangent) +
       ", \"B\": " + array(r.bitangent) + ", \"L\": " + array(r.L) + ", \"N\": " + array(r.N) + ", \"N_smooth\": " + array(r.smoothNormal) +
       ", \"R\": " + array(r.R) + ", \"V\": " + array(r.V) + ", \"H\": " + array(r.H) +
       ", \"light_distance\": " + number(r.lightDistance) + ", \"L_dot_N\": " + number(r.LdotN) +
       ", \"R_dot_V\": " + number(r.RdotV) + ", \"N_dot_H\": " + number(r.NdotH) +
       ", \"ambient\": " + array(r.terms.ambient) + ", \"diffuse\": " + array(r.terms.diffuse) +
       ", \"specular\": " + array(r.terms.specular) + ", \"sum\": " + array(r.terms.sum()) +
       ", \"colour\": " + array(r.colour);
  if (r.bump) {
    const BumpProbe& b = *r.bump;
    j += ", \"bump\": {\"st\": " + array(b.st) + ", \"frame\": \"" +
         (b.generalInverse ? "general" : "orthonormal") + "\", \"inverse_tbn_rows\": [" +
         array(glm::row(b.inverseTBN, 0)) + ", " + array(glm::row(b.inverseTBN, 1)) + ", " +
         array(glm::row(b.inverseTBN, 2)) + "], \"L_tangent\": " + array(b.Lt) +
         ", \"V_tangent\": " + array(b.Vt) + ", \"depth\": " + number(b.depth) +
         ", \"offset\": " + array(b.offset) + ", \"layers\": " + std::to_string(b.layers) +
         ", \"shadow\": " + number(b.shadow) + ", \"map_normal\": " + array(b.mapNormal) +
         ", \"bumped_normal\": " + array(b.bumpedNormal) + ", \"mip_level\": " + number(b.mipLevel) + "}";
  }
  return j + "}";
}

std::vector<std::string> probeLines(const ProbeResult& r) {
  std::vector<std::string> lines;
  const std::string where = "pixel " + std::to_string(r.pixel.x) + "," + std::to_string(r.pixel.y);
  if (!r.hit) return {where + ": background"};
  lines.push_back(where + ": " + std::string(methodKey(r.method)) + " at P = " + tuple(r.position) +
                  ", uv " + tuple(r.uv) + (r.frontFacing ? "" : " (inside)") +
                  (r.degenerate ? " (degenerate frame)" : ""));
  if (!r.note.empty()) lines.push_back(r.note);
  lines.push_back("L = " + tuple(r.L) + (r.bump ? "   N' = " : "   N = ") + tuple(r.N));
  lines.push_back("R = " + tuple(r.R) + "   V = " + tuple(r.V));
  const bool blinn = r.method == Method::Blinn;
  lines.push_back("L·N = " + fixed(r.LdotN) + (blinn ? "   N·H = " + fixed(r.NdotH) : "   R·V = " + fixed(r.RdotV)) +
                  "   H = " + tuple(r.H));
  if (r.bump) {
    const BumpProbe& b = *r.bump;
    lines.push_back(std::string(b.generalInverse ? "general" : "orthonormal") + " inverse TBN:  L_t = " +
                    tuple(b.Lt) + "   V_t = " + tuple(b.Vt));
    lines.push_back("map normal n = " + tuple(b.mapNormal) + " at st " + tuple(b.st + b.offset) +
                    " (mip " + fixed(b.mipLevel) + ")");
    if (r.method != Method::Normal)
      lines.push_back("parallax offset = " + tuple(b.offset) + "   d = " + fixed(b.depth) +
                      (b.layers ? "   layers " + std::to_string(b.layers) : "") +
                      (b.shadow < 1.0f ? "   in shadow" : ""));
    lines.push_back("N' is the bumped normal; the smooth one N = " + tuple(r.smoothNormal));
  }
  // Padded by hand: '·' is one column but two bytes.
  lines.push_back("ambient   ka·Ia          = " + tuple(r.terms.ambient));
  lines.push_back("diffuse   kd·(L·N)·Ii    = " + tuple(r.terms.diffuse));
  lines.push_back(std::string(blinn ? "specular  ks·(N·H)^n·Ii  = " : "specular  ks·(R·V)^n·Ii  = ") +
                  tuple(r.terms.specular));
  lines.push_back("sum       I              = " + tuple(r.terms.sum()));
  if (r.colour != r.terms.sum()) lines.push_back("pixel     (debug view)   = " + tuple(r.colour));
  return lines;
}

}  // namespace bumplab
