#include "renderer/renderer.h"

#include "renderer/tessellation_level.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bumplab {

// Assumed for user maps unless --map-strength says otherwise.
constexpr float kUserMapStrength = 0.02f;

Renderer::Renderer(std::filesystem::path dataDir)
    : dataDir_(std::move(dataDir)),
      teapot_(loadTeapot(dataDir_ / "media" / "utah-teapot.txt")),
      plane_(planeSurface()) {}

Renderer::Geometry& Renderer::geometry(Model model, int level) {
  if (level < 1 || level > kMaxMeshLevel)
    throw std::invalid_argument("tessellation level " + std::to_string(level) + " is outside 1.." +
                                std::to_string(kMaxMeshLevel) + " (only displaced goes finer, on the GPU)");
  auto key = std::make_pair(model, level);
  auto it = geometry_.find(key);
  if (it == geometry_.end()) {
    Geometry g;
    g.cpu = tessellate(surface(model), level);
    g.gpu = std::make_unique<GpuMesh>(g.cpu);
    it = geometry_.emplace(key, std::move(g)).first;
  }
  return it->second;
}

const Mesh& Renderer::cpuMesh(Model model, int level) { return geometry(model, level).cpu; }

std::size_t Renderer::triangleCount(const Scene& scene, int width, int height) {
  return bumplab::triangleCount(surface(scene.model), levelFor(scene, width, height));
}

int Renderer::levelFor(const Scene& scene, int width, int height) {
  if (scene.level != kAutoLevel) return scene.level;
  const bool displaced = scene.method == Method::Displaced;
  int texelsPerPatch = 0;
  if (displaced) {
    const BumpTextures& t = maps(scene.bumps);
    texelsPerPatch = int(std::lround(float(t.depthSize) * (scene.bumps.tiles > 0.0f ? scene.bumps.tiles : t.tiles)));
  }
  const OrbitCamera& c = scene.camera;
  const LevelKey key{scene.model, texelsPerPatch, width, height, c.azimuthDeg, c.elevationDeg, c.distance,
                     c.fovYDeg, c.target.x, c.target.y, c.target.z, c.shiftX};
  if (key == lastLevelKey_) return lastLevel_;
  lastLevelKey_ = key;
  lastLevel_ = displaced ? chooseDisplacedLevel(surface(scene.model), c, width, height, texelsPerPatch)
                         : chooseLevel(surface(scene.model), c, width, height);
  return lastLevel_;
}

void Renderer::drawPatchesOnGpu(const ShaderProgram& p, Model model, int level) {
  const BezierSurface& s = surface(model);
  auto it = controlPoints_.find(model);
  if (it == controlPoints_.end()) {
    it = controlPoints_.emplace(model, GlTexture()).first;
    std::vector<glm::vec3> texels;
    for (const BezierPatch& patch : s.patches) texels.insert(texels.end(), patch.p.begin(), patch.p.end());
    glBindTexture(GL_TEXTURE_2D, it->second.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, 16, GLsizei(s.patches.size()), 0, GL_RGB, GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, it->second.id());
  glActiveTexture(GL_TEXTURE0);
  p.set("controlPoints", 2);
  p.set("level", level);
  // One strip per row of quads; the vertex shader derives patch, row and column from the index.
  const GLsizei strips = GLsizei(s.patches.size()) * level, perStrip = 2 * (level + 1);
  std::vector<GLint> first(static_cast<size_t>(strips), 0);
  std::vector<GLsizei> count(size_t(strips), perStrip);
  for (GLsizei i = 0; i < strips; ++i) first[size_t(i)] = i * perStrip;
  glBindVertexArray(noAttributes_.id());
  glMultiDrawArrays(GL_TRIANGLE_STRIP, first.data(), count.data(), strips);
  glBindVertexArray(0);
}

std::vector<ShaderStage> Renderer::stagesOf(Method method) const {
  const std::filesystem::path dir = dataDir_ / "shaders";
  // Each method is one fragment shader named after its key (offset-limited -> offset_limited).
  std::string name(methodKey(method));
  std::replace(name.begin(), name.end(), '-', '_');
  std::vector<ShaderStage> stages;
  switch (method) {
    case Method::Flat:
      stages = {{GL_VERTEX_SHADER, dir / "surface.vert"}, {GL_GEOMETRY_SHADER, dir / "flat.geom"}};
      break;
    case Method::Gouraud:
    case Method::Displaced:
      stages = {{GL_VERTEX_SHADER, dir / (name + ".vert")}};
      break;
    default:
      stages = {{GL_VERTEX_SHADER, dir / "surface.vert"}};
      break;
  }
  stages.push_back({GL_FRAGMENT_SHADER, dir / (name + ".frag")});
  return stages;
}

const ShaderProgram& Renderer::program(Method method) {
  auto it = programs_.find(method);
  if (it != programs_.end()) return *it->second;
  return *programs_.emplace(method, std::make_unique<ShaderProgram>(stagesOf(method))).first->second;
}

std::string Renderer::reloadShaders() {
  std::string errors;
  for (auto& [method, current] : programs_) {
    try {
      current = std::make_unique<ShaderProgram>(stagesOf(method));
    } catch (const ShaderError& e) {
      errors += e.what();  // the program that compiled last keeps running
    }
  }
  return errors;
}

const BumpTextures& Renderer::maps(const BumpSettings& b) {
  const bool user = !b.normalMapFile.empty() || !b.depthMapFile.empty();
  if (user && (b.normalMapFile.empty() || b.depthMapFile.empty()))
    throw std::invalid_argument("user maps need both a normal map and a depth map");
  const std::string key = user ? b.normalMapFile + "|" + b.depthMapFile : b.maps;
  auto it = maps_.find(key);
  if (it == maps_.end()) {
    auto t = std::make_unique<BumpTextures>(
        user ? loadUserMaps(b.normalMapFile, b.depthMapFile, kUserMapStrength, 2.0f)
             : loadShippedMaps(dataDir_ / "media" / "maps", b.maps));
    it = maps_.emplace(key, std::move(t)).first;
  }
  return *it->second;
}

void Renderer::bindMaps(const ShaderProgram& p, const BumpSettings& b) {
  const BumpTextures& t = maps(b);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, t.normal.id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, t.depth.id());
  glActiveTexture(GL_TEXTURE0);
  p.set("normalMap", 0);
  p.set("depthMap", 1);
  p.set("tiles", b.tiles > 0.0f ? b.tiles : t.tiles);
  p.set("mapStrength", b.mapStrength > 0.0f ? b.mapStrength : t.strength);
  p.set("depthScale", b.depthScale);
  p.set("greenDown", int(b.greenDown));
  p.set("generalFrame", int(b.frame == TbnFrame::General));
  p.set("bumpSpecular", int(b.bumpSpecular));
  p.set("selfShadowOn", int(b.selfShadow));
  p.set("minLayers", b.minLayers);
  p.set("maxLayers", b.maxLayers);
  p.set("refineSteps", b.refineSteps);
  p.set("pixelsPerLayer", b.pixelsPerLayer);
  p.set("debugView", int(b.view));
}

void Renderer::setUniforms(const ShaderProgram& p, const Scene& s, float aspect) const {
  // The model matrix scales about the teapot's centre. Normals need its inverse transpose:
  // under a non-uniform scale the model matrix itself tilts them (a lesson's mistake switch).
  const glm::mat4 model = glm::translate(glm::mat4(1.0f), kTeapotCentre) * glm::scale(glm::mat4(1.0f), s.scale) *
                          glm::translate(glm::mat4(1.0f), -kTeapotCentre);
  p.set("model", model);
  p.set("normalMatrix", s.mistakes.modelMatrixNormals ? glm::mat3(model) : glm::mat3(glm::transpose(glm::inverse(model))));
  p.set("viewProjection", projectionMatrix(s.camera, aspect) * viewMatrix(s.camera));
  p.set("specularLeak", int(s.mistakes.specularLeak));
  p.set("dropHandedness", int(s.mistakes.dropHandedness));
  p.set("skipGramSchmidt", int(s.mistakes.skipGramSchmidt));
  p.set("Ia", s.light.Ia);
  p.set("Ii", s.light.Ii);
  p.set("ka", s.material.ka);
  p.set("kd", s.material.kd);
  p.set("ks", s.material.ks);
  p.set("shininess", s.material.shininess);
  p.set("ambientOn", int(s.terms.ambient));
  p.set("diffuseOn", int(s.terms.diffuse));
  p.set("specularOn", int(s.terms.specular));
  p.set("attenuation", int(s.light.attenuation));
  p.set("referenceDistance", s.light.referenceDistance);
  p.set("lightPosition", s.light.position);
  p.set("eyePosition", eyePosition(s.camera));
  }

void Renderer::draw(const Scene& scene, RenderTarget& target) {
  const ShaderProgram& p = program(scene.method);

  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
  glViewport(0, 0, target.width(), target.height());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // the teapot is open at the lid: its inside shows
  // A mirroring model matrix turns counter-clockwise triangles clockwise: keep "front" outside.
  glFrontFace(scene.scale.x * scene.scale.y * scene.scale.z < 0.0f ? GL_CW : GL_CCW);
  glDisable(GL_BLEND);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  p.use();
  setUniforms(p, scene, float(target.width()) / float(target.height()));
  if (usesMaps(scene.method)) bindMaps(p, scene.bumps);
  const int level = levelFor(scene, target.width(), target.height());
  if (scene.method == Method::Displaced)
    drawPatchesOnGpu(p, scene.model, level);
  else
    geometry(scene.model, level).gpu->draw();
  overlays_.draw(*this, scene, target);
  glUseProgram(0);
  glFrontFace(GL_CCW);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  reportGlError("Renderer::draw");
}

}  // namespace bumplab
