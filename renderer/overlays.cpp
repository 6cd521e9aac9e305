#include "renderer/overlays.h"

#include "renderer/gl_objects.h"
#include "renderer/renderer.h"
#include "renderer/shader_program.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <unordered_set>

namespace bumplab {
namespace {

// ---- Colours (linear RGB, as the target stores them) ----
constexpr glm::vec3 kRed{0.95f, 0.16f, 0.10f}, kGreen{0.18f, 0.88f, 0.22f}, kBlue{0.30f, 0.55f, 1.00f};
constexpr glm::vec3 kPaleBlue{0.62f, 0.72f, 0.95f};  // the smooth normal beside the bumped one
constexpr glm::vec3 kYellow{1.00f, 0.88f, 0.08f}, kMagenta{1.00f, 0.25f, 0.90f}, kCyan{0.10f, 0.92f, 0.95f};
constexpr glm::vec3 kWhite{0.96f, 0.96f, 0.96f}, kArc{0.80f, 0.80f, 0.82f}, kLeftHanded{1.00f, 0.40f, 0.62f};
constexpr glm::vec3 kSun{1.00f, 0.95f, 0.55f}, kWire{0.92f, 0.94f, 1.00f}, kOutline{0.02f, 0.02f, 0.03f};
constexpr float kWireOpacity = 0.45f;
constexpr float kPi = std::numbers::pi_v<float>;

// Sizes in pixels of a 720-line image.
constexpr float kReferenceLines = 720.0f;
constexpr float kOutlinePx = 1.2f;

struct OverlayVertex {
  glm::vec3 position;
  glm::vec3 colour;
};

// Triangles in layers, drawn in this order: translucent (the wireframe); outlines (dark, never
// hiding what is drawn after them); solid; then, over everything, the probe's marker and the
// vectors' names (outlines, solid), which must stay readable where the surface curves away.
enum Layer { kTranslucent, kOutlineLayer, kSolid, kTopOutline, kTopSolid, kLayerCount };
struct OverlayGeometry {
  std::array<std::vector<OverlayVertex>, kLayerCount> layers;
};

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::optional<glm::vec3> direction(glm::vec3 v) {
  const float l = glm::length(v);
  if (!(l > 1e-12f) || !finite(v)) return std::nullopt;
  return v / l;
}

// Stroke letters on a grid 0.6 wide and 1 high, for the vectors' names.
std::vector<std::array<glm::vec2, 2>> glyph(char c) {
  switch (c) {
    case 'L': return {{{{0, 1}, {0, 0}}}, {{{0, 0}, {0.55f, 0}}}};
    case 'N': return {{{{0, 0}, {0, 1}}}, {{{0, 1}, {0.6f, 0}}}, {{{0.6f, 0}, {0.6f, 1}}}};
    case 'V': return {{{{0, 1}, {0.3f, 0}}}, {{{0.3f, 0}, {0.6f, 1}}}};
    case 'H': return {{{{0, 0}, {0, 1}}}, {{{0.6f, 0}, {0.6f, 1}}}, {{{0, 0.5f}, {0.6f, 0.5f}}}};
    case 'R':
      return {{{{0, 0}, {0, 1}}},          {{{0, 1}, {0.42f, 1}}},          {{{0.42f, 1}, {0.6f, 0.86f}}},
              {{{0.6f, 0.86f}, {0.6f, 0.64f}}}, {{{0.6f, 0.64f}, {0.42f, 0.5f}}}, {{{0.42f, 0.5f}, {0, 0.5f}}},
              {{{0.25f, 0.5f}, {0.6f, 0}}}};
    case '\'': return {{{{-0.05f, 1.05f}, {-0.1f, 0.75f}}}};  // hugs the letter before it
    default: return {};
  }
}

// Turns lines, arrows and markers into camera-facing triangles. Every vertex is pulled toward the
// eye by a few pixels' worth of depth, so what lies on the surface wins the depth test against it;
// moving along the view ray does not move it on screen.
class Builder {
 public:
  Builder(const OrbitCamera& camera, int height, OverlayGeometry& out)
      : eye_(eyePosition(camera)), out_(out), scale_(float(height) / kReferenceLines) {
    forward_ = glm::normalize(camera.target - eye_);
    const glm::mat4 view = viewMatrix(camera);
    right_ = glm::vec3(view[0][0], view[1][0], view[2][0]);
    up_ = glm::vec3(view[0][1], view[1][1], view[2][1]);
    worldPerPixel_ = 2.0f * std::tan(glm::radians(camera.fovYDeg) * 0.5f) / float(height);
  }

  glm::vec3 eye() const { return eye_; }
  glm::vec3 right() const { return right_; }
  glm::vec3 up() const { return up_; }

  // World length of `px` reference pixels at p; width() never under one real pixel, so thin lines
  // do not vanish from small pictures.
  float world(float px, glm::vec3 p) const { return px * scale_ * depth(p) * worldPerPixel_; }
  float width(float px, glm::vec3 p) const { return std::max(px * scale_, 1.0f) * depth(p) * worldPerPixel_; }

  // What follows goes over everything (true) or is depth-tested against the surface (false).
  void onTop(bool top) { top_ = top; }

  void line(glm::vec3 a, glm::vec3 b, glm::vec3 colour, float px) {
    quad(outline(), a, b, px, kOutlinePx, kOutline);
    quad(solid(), a, b, px, 0.0f, colour);
  }
  void wire(glm::vec3 a, glm::vec3 b, float px) { quad(out_.layers[kTranslucent], a, b, px, 0.0f, kWire); }

  // An arrow from base to tip with a flat head facing the camera.
  void arrow(glm::vec3 base, glm::vec3 tip, glm::vec3 colour, float px, float headPx) {
    auto dir = direction(tip - base);
    if (!dir) return;
    const float length = glm::distance(base, tip);
    const float headLength = std::min(world(headPx, tip), 0.5f * length);
    const glm::vec3 neck = tip - *dir * headLength;
    line(base, neck + *dir * (0.3f * headLength), colour, px);
    auto side = facing(*dir, tip);
    if (!side) return;
    const float half = world(0.42f * headPx, tip), o = world(kOutlinePx, tip);
    triangle(outline(), tip + *dir * (2.0f * o), neck - *dir * o + *side * (half + 2.0f * o),
             neck - *dir * o - *side * (half + 2.0f * o), kOutline);
    triangle(solid(), tip, neck + *side * half, neck - *side * half, colour);
  }

  void path(const std::vector<glm::vec3>& points, glm::vec3 colour, float px) {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) line(points[i], points[i + 1], colour, px);
  }

  // Circle of `radius` (world) about c in the plane of the unit vectors e1, e2, from angle a0 to a1.
  static std::vector<glm::vec3> arc(glm::vec3 c, glm::vec3 e1, glm::vec3 e2, float radius, float a0, float a1, int n) {
    std::vector<glm::vec3> points;
    for (int i = 0; i <= n; ++i) {
      const float a = a0 + (a1 - a0) * float(i) / float(n);
      points.push_back(c + radius * (std::cos(a) * e1 + std::sin(a) * e2));
    }
    return points;
  }

  // A filled disc facing the camera, radius in reference pixels.
  void disc(glm::vec3 c, float radiusPx, glm::vec3 colour) {
    const float r = world(radiusPx, c), o = world(kOutlinePx, c);
    constexpr int n = 20;
    for (int i = 0; i < n; ++i) {
      const float a0 = 2.0f * kPi * float(i) / n, a1 = 2.0f * kPi * float(i + 1) / n;
      auto at = [&](float a, float radius) { return c + radius * (std::cos(a) * right_ + std::sin(a) * up_); };
      triangle(outline(), c, at(a0, r + o), at(a1, r + o), kOutline);
      triangle(solid(), c, at(a0, r), at(a1, r), colour);
    }
  }

  // Marks a disc of the picture (radius in reference pixels) as taken, for label().
  void occupy(glm::vec3 p, float radiusPx) { taken_.push_back({screen(p), radiusPx * scale_}); }

  // Letters in the picture's plane, centred on `anchor`, or moved on along `away` (a direction
  // on screen) until they clear what is already taken.
  void label(const std::string& text, glm::vec3 anchor, glm::vec2 away, glm::vec3 colour, float heightPx) {
    const float radius = 0.75f * heightPx * scale_;
    for (int tries = 0; tries < 8; ++tries) {
      const glm::vec2 at = screen(anchor);
      if (std::none_of(taken_.begin(), taken_.end(), [&](const Disc& d) { return glm::distance(at, d.centre) < d.radius + radius; }))
        break;
      anchor += world(0.5f * heightPx, anchor) * (away.x * right_ + away.y * up_);
    }
    taken_.push_back({screen(anchor), radius});
    const float h = world(heightPx, anchor), advance = 0.85f * h;
    const glm::vec3 origin = anchor - right_ * (0.5f * advance * float(text.size()) - 0.15f * h) - up_ * (0.5f * h);
    for (std::size_t k = 0; k < text.size(); ++k)
      for (const auto& stroke : glyph(text[k])) {
        auto at = [&](glm::vec2 g) { return origin + right_ * (advance * float(k) + g.x * h) + up_ * (g.y * h); };
        line(at(stroke[0]), at(stroke[1]), colour, 0.13f * heightPx);
      }
  }

 private:
  float depth(glm::vec3 p) const { return std::max(glm::dot(p - eye_, forward_), 1e-3f); }
  // Real pixels on screen, right and up from the centre.
  glm::vec2 screen(glm::vec3 p) const {
    return glm::vec2(glm::dot(p - eye_, right_), glm::dot(p - eye_, up_)) / (depth(p) * worldPerPixel_);
  }
  std::vector<OverlayVertex>& outline() { return out_.layers[top_ ? kTopOutline : kOutlineLayer]; }
  std::vector<OverlayVertex>& solid() { return out_.layers[top_ ? kTopSolid : kSolid]; }

  // The unit vector across a segment along `dir` at p, in the plane facing the camera.
  std::optional<glm::vec3> facing(glm::vec3 dir, glm::vec3 p) const { return direction(glm::cross(dir, eye_ - p)); }

  // How far p moves toward the eye.
  glm::vec3 bias(glm::vec3 p) const { return glm::normalize(eye_ - p) * world(3.0f, p); }

  void triangle(std::vector<OverlayVertex>& layer, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 colour) {
    if (!finite(a) || !finite(b) || !finite(c)) return;
    layer.insert(layer.end(), {{a + bias(a), colour}, {b + bias(b), colour}, {c + bias(c), colour}});
  }
  // A segment `px` wide plus `extraPx` on every side (for the outline). A segment pointing at
  // the eye covers no width on screen and is skipped. Each end's corners move with that end.
  void quad(std::vector<OverlayVertex>& layer, glm::vec3 a, glm::vec3 b, float px, float extraPx, glm::vec3 colour) {
    auto dir = direction(b - a);
    if (!dir) return;
    auto side = facing(*dir, 0.5f * (a + b));
    if (!side) return;
    const float unitA = world(1.0f, a), unitB = world(1.0f, b);  // one reference pixel at each end
    const float ha = 0.5f * width(px, a) + extraPx * unitA, hb = 0.5f * width(px, b) + extraPx * unitB;
    const glm::vec3 A = a - *dir * (extraPx * unitA) + bias(a), B = b + *dir * (extraPx * unitB) + bias(b);
    const glm::vec3 a0 = A - *side * ha, a1 = A + *side * ha, b0 = B - *side * hb, b1 = B + *side * hb;
    if (!finite(a0) || !finite(a1) || !finite(b0) || !finite(b1)) return;
    layer.insert(layer.end(), {{a0, colour}, {a1, colour}, {b1, colour}, {a0, colour}, {b1, colour}, {b0, colour}});
  }

  struct Disc {
    glm::vec2 centre;
    float radius;
  };
  glm::vec3 eye_, forward_, right_, up_;
  OverlayGeometry& out_;
  bool top_ = false;
  std::vector<Disc> taken_;
  float scale_;          // real pixels per reference pixel
  float worldPerPixel_;  // world size of one real pixel at view depth 1
};

// ---- The mesh layer: wireframe and tangent frames ----

void addWireframe(Builder& b, const Mesh& mesh, const ModelTransform& model) {
  // Each edge of a patch once. Where two patches meet, their edges are two copies of one line:
  // the second fails the depth test instead of darkening the first.
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.indices.size());
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[t + std::size_t(k)], j = mesh.indices[t + std::size_t((k + 1) % 3)];
      edges.push_back(std::uint64_t(std::min(i, j)) << 32 | std::max(i, j));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (std::uint64_t e : edges)
    b.wire(model.point(mesh.vertices[e >> 32].position), model.point(mesh.vertices[e & 0xffffffffu].position), 1.1f);
}

// The vertex attributes at patch parameters (u, v), interpolated over the triangle of the
// level x level grid that holds (u, v), exactly as the rasteriser interpolates them there, and
// taken into the world as shaders/surface.vert takes them.
Vertex atParameter(const Mesh& mesh, const ModelTransform& model, std::size_t patchBase, int level, float u, float v) {
  const int i = std::min(int(u * float(level)), level - 1), j = std::min(int(v * float(level)), level - 1);
  const float fu = u * float(level) - float(i), fv = v * float(level) - float(j);
  auto corner = [&](int di, int dj) -> const Vertex& {
    return mesh.vertices[patchBase + std::size_t((j + dj) * (level + 1) + i + di)];
  };
  // The quad's two triangles, as renderer/mesh.cpp splits it.
  const bool lower = fu >= fv;
  const std::array<const Vertex*, 3> v3 = lower ? std::array{&corner(0, 0), &corner(1, 0), &corner(1, 1)}
                                                : std::array{&corner(0, 0), &corner(1, 1), &corner(0, 1)};
  const glm::vec3 w = lower ? glm::vec3(1 - fu, fu - fv, fv) : glm::vec3(1 - fv, fu, fv - fu);
  Vertex out{};
  for (int k = 0; k < 3; ++k) {
    out.position += w[k] * v3[std::size_t(k)]->position;
    out.normal += w[k] * v3[std::size_t(k)]->normal;
    out.tangent += w[k] * v3[std::size_t(k)]->tangent;
    out.bitangent += w[k] * v3[std::size_t(k)]->bitangent;
    out.degenerate += w[k] * v3[std::size_t(k)]->degenerate;
  }
  out.position = model.point(out.position);
  out.normal = model.normal(out.normal);
  out.tangent = model.vector(out.tangent);
  out.bitangent = model.vector(out.bitangent);
  return out;
}

// Surface area of each patch's triangles, in the world.
std::vector<float> patchAreas(const Mesh& mesh, const ModelTransform& model, std::size_t perPatch) {
  std::vector<float> area(mesh.vertices.size() / perPatch, 0.0f);
  auto at = [&](std::size_t t) { return model.point(mesh.vertices[mesh.indices[t]].position); };
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    area[mesh.indices[t] / perPatch] += 0.5f * glm::length(glm::cross(at(t + 1) - at(t), at(t + 2) - at(t)));
  return area;
}

// One frame: T and B keep their directions (the angle between them is the skew the general
// inverse TBN undoes) and their ratio of lengths (the stretch), scaled to about `size`.
// markSize: the degenerate marker's, the same on every patch so it reads.
void addFrame(Builder& b, const Vertex& f, float size, float markSize, bool dropHandedness) {
  const glm::vec3 P = f.position;
  // Seen from inside, the shaders turn the frame with the normal (B and N flipped): draw that one.
  const float side = glm::dot(f.normal, b.eye() - P) < 0.0f ? -1.0f : 1.0f;
  auto T = direction(f.tangent), B = direction(side * f.bitangent), N = direction(side * f.normal);
  if (!N) return;
  if (dropHandedness && T) B = direction(glm::cross(*N, *T));  // the mistake, as the shaders make it
  b.arrow(P, P + size * *N, kBlue, 2.2f, 9.0f);
  if (T && B) {
    const float ratio = std::clamp(std::sqrt(glm::length(f.tangent) / glm::length(f.bitangent)), 0.5f, 2.0f);
    b.arrow(P, P + size * ratio * *T, kRed, 2.2f, 9.0f);
    b.arrow(P, P + size / ratio * *B, kGreen, 2.2f, 9.0f);
    // The turning sense from T to B.
    if (auto across = direction(*B - *T * glm::dot(*T, *B))) {
      const float angle = std::acos(std::clamp(glm::dot(*T, *B), -1.0f, 1.0f));
      const bool right = glm::dot(glm::cross(*T, *B), *N) > 0.0f;
      const auto arc = Builder::arc(P, *T, *across, 0.32f * size, 0.15f * angle, 0.85f * angle, 8);
      const glm::vec3 colour = right ? kArc : kLeftHanded;
      const float px = right ? 1.4f : 2.2f;  // the rare left-handed frame stands out
      b.path({arc.begin(), arc.end() - 1}, colour, px);
      b.arrow(arc[arc.size() - 2], arc.back(), colour, px, 5.0f);
    }
  }
  if (f.degenerate > 0.5f) {  // the frame was taken from a neighbouring parameter value
    const glm::vec3 e1 = T ? *T - *N * glm::dot(*N, *T) : glm::cross(*N, glm::vec3(1, 0, 0));
    if (auto u = direction(e1))
      b.path(Builder::arc(P, *u, glm::cross(*N, *u), markSize, 0.0f, 2.0f * kPi, 24), kYellow, 2.5f);
  }
}

void addTangentFrames(Builder& b, const Mesh& mesh, const ModelTransform& model, int level, int density,
                      bool dropHandedness) {
  const std::size_t perPatch = std::size_t(level + 1) * std::size_t(level + 1);
  const std::size_t patches = mesh.vertices.size() / perPatch;
  if (patches == 0 || density < 1) return;
  // Each patch's frames as long as about half its grid spacing (small patches, small frames: the
  // knob and the spout tip stay legible), within a factor of two of the average.
  const std::vector<float> area = patchAreas(mesh, model, perPatch);
  float total = 0.0f;
  for (float a : area) total += a;
  const float average = 0.45f * std::sqrt(total / float(patches)) / float(density);
  // Frames at the corners of a density x density grid per patch; a point shared by patches
  // (their edges, the poles) gets one frame, the first patch's.
  std::unordered_set<std::uint64_t> drawn;
  for (std::size_t p = 0; p < patches; ++p)
    for (int j = 0; j <= density; ++j)
      for (int i = 0; i <= density; ++i) {
        const Vertex f = atParameter(mesh, model, p * perPatch, level, float(i) / float(density), float(j) / float(density));
        const glm::ivec3 key = glm::ivec3(glm::round(f.position * 1e3f));
        if (!drawn.insert(std::uint64_t(key.x & 0xfffff) << 40 | std::uint64_t(key.y & 0xfffff) << 20 |
                          std::uint64_t(key.z & 0xfffff)).second)
          continue;
        const float size = std::clamp(0.45f * std::sqrt(area[p]) / float(density), 0.5f * average, 2.0f * average);
        addFrame(b, f, size, 0.8f * average, dropHandedness);
      }
}

// ---- The probe layer: the lighting equation's vectors and the light ----

void addVectors(Builder& b, const ProbeResult& r, float length) {
  if (!r.hit) return;
  const glm::vec3 P = r.position;
  struct Named {
    glm::vec3 dir, colour;
    const char* name;
  };
  std::vector<Named> vectors{{r.L, kYellow, "L"}};
  if (r.bump) vectors.push_back({r.smoothNormal, kPaleBlue, "N"});
  vectors.push_back({r.N, kBlue, r.bump ? "N'" : "N"});
  vectors.push_back({r.R, kMagenta, "R"});
  if (r.method == Method::Blinn) vectors.push_back({r.H, kCyan, "H"});

  // V points at the eye: on screen it is ⊙, the sign for an arrow coming out of the picture.
  b.onTop(true);
  b.path(Builder::arc(P, b.right(), b.up(), b.world(9.0f, P), 0.0f, 2.0f * kPi, 20), kWhite, 2.5f);
  b.disc(P, 2.5f, kWhite);
  b.occupy(P, 12.0f);
  b.label("V", P + b.world(22.0f, P) * (-0.7f * b.right() - 0.7f * b.up()), {-0.7f, -0.7f}, kWhite, 17.0f);
  b.onTop(false);
  for (const Named& v : vectors) {
    b.arrow(P, P + length * v.dir, v.colour, 4.0f, 18.0f);
    b.occupy(P + length * v.dir, 8.0f);
  }
  // Each name just past its tip, along the arrow as seen on screen, moved on if names collide.
  b.onTop(true);
  for (const Named& v : vectors) {
    const glm::vec3 tip = P + length * v.dir;
    glm::vec2 away(glm::dot(v.dir, b.right()), glm::dot(v.dir, b.up()));
    away = glm::length(away) > 0.05f ? glm::normalize(away) : glm::vec2(0.7f, 0.7f);
    b.label(v.name, tip + b.world(17.0f, tip) * (away.x * b.right() + away.y * b.up()), away, v.colour, 17.0f);
  }
  b.onTop(false);
}

void addLight(Builder& b, glm::vec3 light) {
  b.disc(light, 7.0f, kSun);
  for (int k = 0; k < 8; ++k) {
    const float a = kPi * float(k) / 4.0f;
    const glm::vec3 ray = std::cos(a) * b.right() + std::sin(a) * b.up();
    b.line(light + b.world(10.0f, light) * ray, light + b.world(16.0f, light) * ray, kSun, 2.2f);
  }
}

// ---- GPU side ----

// One buffer holding a geometry's layers one after the other.
struct Batch {
  GlVertexArray vertexArray;
  GlBuffer buffer;
  std::array<GLint, kLayerCount + 1> first{};  // where each layer starts, and the end

  void upload(const OverlayGeometry& g) {
    std::vector<OverlayVertex> all;
    for (std::size_t k = 0; k < kLayerCount; ++k) {
      first[k] = GLint(all.size());
      all.insert(all.end(), g.layers[k].begin(), g.layers[k].end());
    }
    first[kLayerCount] = GLint(all.size());
    glBindVertexArray(vertexArray.id());
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(all.size() * sizeof(OverlayVertex)), all.data(), GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), reinterpret_cast<const void*>(offsetof(OverlayVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), reinterpret_cast<const void*>(offsetof(OverlayVertex, colour)));
    glBindVertexArray(0);
  }
  void draw(Layer layer) const {
    const GLsizei count = first[std::size_t(layer) + 1] - first[std::size_t(layer)];
    if (count == 0) return;
    glBindVertexArray(vertexArray.id());
    glDrawArrays(GL_TRIANGLES, first[std::size_t(layer)], count);
  }
};

// What the mesh layer depends on: it is rebuilt only when one of these changes.
struct MeshLayerKey {
  Model model;
  int level, density, height;
  bool frames, wireframe, modelMatrixNormals, dropHandedness;
  glm::vec3 scale;
  float azimuth, elevation, distance, fov;
  glm::vec3 target;
  bool operator==(const MeshLayerKey&) const = default;
};

}  // namespace

struct OverlayPass::Gpu {
  ShaderProgram program;
  Batch meshLayer, probeLayer;
  std::optional<MeshLayerKey> meshKey;
};

OverlayPass::OverlayPass(std::filesystem::path dataDir) : dataDir_(dataDir), prober_(std::move(dataDir)) {}
OverlayPass::~OverlayPass() = default;

void OverlayPass::draw(Renderer& renderer, const Scene& scene, const RenderTarget& target) {
  const Overlays& o = scene.overlays;
  if (!o.tangentFrames && !o.vectors && !o.wireframe && !o.light) return;
  if (!gpu_) {
    const std::filesystem::path dir = dataDir_ / "shaders";
    gpu_.reset(new Gpu{ShaderProgram({{GL_VERTEX_SHADER, dir / "overlay.vert"}, {GL_FRAGMENT_SHADER, dir / "overlay.frag"}}), {}, {}, {}});
  }
  const OrbitCamera& c = scene.camera;
  // Over the displaced surface, the frames and wireframe are the smooth mesh's (at most kMaxMeshLevel).
  const int level = std::min(renderer.levelFor(scene, target.width(), target.height()), kMaxMeshLevel);
  const MeshLayerKey key{scene.model, level, o.frameDensity, target.height(), o.tangentFrames, o.wireframe,
                         scene.mistakes.modelMatrixNormals, scene.mistakes.dropHandedness, scene.scale,
                         c.azimuthDeg, c.elevationDeg, c.distance, c.fovYDeg, c.target};
  if (gpu_->meshKey != key) {
    OverlayGeometry g;
    Builder b(c, target.height(), g);
    const Mesh& mesh = renderer.cpuMesh(scene.model, level);
    const ModelTransform model(scene);
    if (o.wireframe) addWireframe(b, mesh, model);
    if (o.tangentFrames) addTangentFrames(b, mesh, model, level, o.frameDensity, scene.mistakes.dropHandedness);
    gpu_->meshLayer.upload(g);
    gpu_->meshKey = key;
  }
  {  // the probe layer is a few hundred triangles: rebuilt every frame
    OverlayGeometry g;
    Builder b(c, target.height(), g);
    if (o.vectors) {
      const glm::ivec2 pixel = o.probe.value_or(glm::ivec2(target.width() / 2, target.height() / 2));
      addVectors(b, prober_.probe(renderer, scene, target.width(), target.height(), pixel), 0.2f * c.distance);
    }
    if (o.light) addLight(b, scene.light.position);
    gpu_->probeLayer.upload(g);
  }

  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
  glViewport(0, 0, target.width(), target.height());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_DEPTH_CLAMP);  // the light may lie beyond the far plane: keep it on screen
  glDepthMask(GL_TRUE);
  gpu_->program.use();
  gpu_->program.set("viewProjection", projectionMatrix(c, float(target.width()) / float(target.height())) * viewMatrix(c));
  auto drawLayer = [this](Layer layer) {
    gpu_->meshLayer.draw(layer);
    gpu_->probeLayer.draw(layer);
  };
  // Translucent: colour blended by a constant opacity, alpha written as 1 (the shader's).
  glEnable(GL_BLEND);
  glBlendColor(0.0f, 0.0f, 0.0f, kWireOpacity);
  glBlendFuncSeparate(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_ONE, GL_ZERO);
  drawLayer(kTranslucent);
  glDisable(GL_BLEND);
  // Outlines leave the depth buffer alone, so no outline hides a line drawn after it.
  glDepthMask(GL_FALSE);
  drawLayer(kOutlineLayer);
  glDepthMask(GL_TRUE);
  drawLayer(kSolid);
  glDisable(GL_DEPTH_TEST);
  drawLayer(kTopOutline);
  drawLayer(kTopSolid);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
  glDisable(GL_DEPTH_CLAMP);
  glUseProgram(0);
  reportGlError("OverlayPass::draw");
}

}  // namespace bumplab
