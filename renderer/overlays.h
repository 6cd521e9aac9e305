// What is drawn over the shaded surface, in 3D and depth-tested against it (Scene::overlays):
//   - tangent frames at a grid of surface points: T = ∂P/∂u red, B = ∂P/∂v green, N blue; a grey
//     arc from T to B shows the turning sense (counter-clockwise seen from N: right-handed; a
//     left-handed frame, on a mirrored teapot, draws it pink); degenerate frames get a yellow
//     ring; the frames are the ones the shaders use (turned with N on the inside, B = N × T under
//     the dropHandedness mistake, through the model matrix);
//   - the vectors of the lighting equation at the probe pixel (the image centre when none is set):
//     L yellow, N blue, R magenta, H cyan (Blinn), V white — V points at the viewer, so it shows
//     as ⊙, the sign for an arrow coming out of the picture; the bump methods add the smooth
//     normal, pale blue, beside the bumped N';
//   - the light's position, a small sun;
//   - the wireframe of the triangles drawn, thin and translucent.
// Everything is built on the CPU as camera-facing triangles with a thin dark outline, sized in
// pixels of a 720-line image so it reads the same at any resolution, and drawn by a two-line
// shader (shaders/overlay.vert, overlay.frag) with alpha 1.
#pragma once
#include "renderer/probe.h"
#include "renderer/render_target.h"
#include "renderer/scene.h"

#include <filesystem>
#include <memory>

namespace bumplab {

class Renderer;

class OverlayPass {
 public:
  explicit OverlayPass(std::filesystem::path dataDir);
  ~OverlayPass();

  // Draws scene.overlays into `target` over what it holds, depth-tested against it. Renderer::draw
  // already calls this after the surface: call it yourself only for overlays without a surface
  // (tests/overlays_test.cpp). Does nothing when every overlay is off. Needs a current context.
  void draw(Renderer& renderer, const Scene& scene, const RenderTarget& target);

 private:
  struct Gpu;
  std::filesystem::path dataDir_;
  PixelProber prober_;
  std::unique_ptr<Gpu> gpu_;  // made on first draw: the pass may be built before any context
};

}  // namespace bumplab
