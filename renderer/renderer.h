// Draws a Scene into a float render target. Owns the meshes (one per model and level, built on
// first use) and the shader programs (one per method, compiled on first use).
#pragma once
#include "renderer/bump_textures.h"
#include "renderer/gpu_mesh.h"
#include "renderer/overlays.h"
#include "renderer/render_target.h"
#include "renderer/scene.h"
#include "renderer/shader_program.h"

#include <filesystem>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

namespace bumplab {

class Renderer {
 public:
  explicit Renderer(std::filesystem::path dataDir);

  void draw(const Scene& scene, RenderTarget& target);
  std::size_t triangleCount(const Scene& scene, int width, int height);
  // The scene's level, or for kAutoLevel the one chosen for its view at this image size.
  int levelFor(const Scene& scene, int width, int height);
  const Mesh& cpuMesh(Model model, int level);  // the exact mesh drawn, for probes and tests
  // Recompiles every program built so far from the files as they are now. A program that fails
  // keeps its previous version running; the returned text holds the failures' logs (empty: all
  // compiled).
  std::string reloadShaders();
  // The maps a scene uses, loaded on first use. Throws ImageError / std::invalid_argument.
  const BumpTextures& maps(const BumpSettings& bumps);

 private:
  struct Geometry {
    Mesh cpu;
    std::unique_ptr<GpuMesh> gpu;
  };
  Geometry& geometry(Model model, int level);
  const ShaderProgram& program(Method method);
  std::vector<ShaderStage> stagesOf(Method method) const;
  void setUniforms(const ShaderProgram& p, const Scene& scene, float aspect) const;
  void bindMaps(const ShaderProgram& p, const BumpSettings& bumps);

  const BezierSurface& surface(Model model) const { return model == Model::Teapot ? teapot_ : plane_; }
  // The displaced surface is evaluated on the GPU from its control points (shaders/bezier_patch.glsl).
  void drawPatchesOnGpu(const ShaderProgram& p, Model model, int level);

  // The last automatic choice, so that a still scene does not measure its chord error each frame.
  using LevelKey = std::tuple<Model, int, int, int, float, float, float, float, float, float, float, float>;
  LevelKey lastLevelKey_{};
  int lastLevel_ = 0;

  std::filesystem::path dataDir_;
  BezierSurface teapot_, plane_;
  std::map<Model, GlTexture> controlPoints_;
  GlVertexArray noAttributes_;  // core profile draws need a vertex array, even an empty one
  std::map<std::pair<Model, int>, Geometry> geometry_;
  std::map<Method, std::unique_ptr<ShaderProgram>> programs_;
  std::map<std::string, std::unique_ptr<BumpTextures>> maps_;
  OverlayPass overlays_{dataDir_};  // frames, vectors, light, wireframe over the surface
};

}  // namespace bumplab
