// bumplab_bench: tessellation time per level and time per frame per shading method.
// On a software rasteriser only the ratios between methods in one run mean anything.
#include "renderer/data_dir.h"
#include "renderer/gl_context.h"
#include "renderer/renderer.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace bumplab;

void BM_Tessellate(benchmark::State& state) {
  BezierSurface teapot = loadTeapot(dataDir() / "media" / "utah-teapot.txt");
  const int level = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(tessellate(teapot, level));
  state.counters["triangles"] = double(tessellate(teapot, level).triangleCount());
}
BENCHMARK(BM_Tessellate)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

struct FrameFixture {
  std::unique_ptr<GlContext> context = createHeadlessContext();
  Renderer renderer{dataDir()};
  RenderTarget target{1280, 720};
};
FrameFixture& fixture() {
  static FrameFixture f;
  return f;
}

void BM_Frame(benchmark::State& state) {
  FrameFixture& f = fixture();
  Scene scene;
  scene.method = Method(state.range(0));
  scene.level = int(state.range(1));
  state.SetLabel(std::string(methodKey(scene.method)));
  f.renderer.draw(scene, f.target);  // warm-up: compile, upload
  glFinish();
  for (auto _ : state) {
    f.renderer.draw(scene, f.target);
    glFinish();
  }
  state.counters["triangles"] = double(f.renderer.triangleCount(scene, f.target.width(), f.target.height()));
}
// Every method at level 8 (4 032 triangles) and at the level the default 1280x720 view chooses
// (kAutoLevel: chord error under half a pixel); displaced, the true surface, at the level a
// 1280x720 view of the whole teapot needs (see the README's measurement of where its image stops
// changing).
BENCHMARK(BM_Frame)
    ->ArgsProduct({{int(Method::Flat), int(Method::Gouraud), int(Method::Phong), int(Method::Blinn),
                    int(Method::Normal), int(Method::Parallax), int(Method::OffsetLimited),
                    int(Method::Steep), int(Method::Pom), int(Method::Relief)},
                   {8, kAutoLevel}})
    ->Args({int(Method::Displaced), 512})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
