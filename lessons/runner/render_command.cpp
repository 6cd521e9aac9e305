#include "lessons/runner/render_command.h"

#include "lessons/runner/lesson.h"
#include "lessons/runner/lesson_render.h"
#include "renderer/data_dir.h"
#include "renderer/image.h"
#include "renderer/probe.h"
#include "renderer/renderer.h"

#include <chrono>
#include <cstdio>

namespace bumplab {

void addBackendOption(CLI::App& command, HeadlessBackend& backend) {
  command.add_option_function<std::string>(
             "--backend",
             [&backend](const std::string& b) {
               if (b == "osmesa") backend = HeadlessBackend::OSMesa;
               else if (b == "egl") backend = HeadlessBackend::EGL;
               else throw CLI::ValidationError("--backend", "use osmesa or egl, not '" + b + "'");
             },
             "headless GL: osmesa (default, software) or egl (a real GPU where there is one)")
      ->type_name("osmesa|egl");
}

CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* render = app.add_subcommand("render", "render one still headless (OSMesa) to a PNG");
  const std::size_t before = render->get_options().size();
  addSceneOptions(*render, o.scene);
  // The scene options, by name: with --lesson their callbacks run again on the step's scene, so
  // what the command line says wins over what the lesson says.
  std::vector<std::string> sceneOptions;
  for (const CLI::Option* opt : render->get_options()) sceneOptions.push_back(opt->get_name());
  sceneOptions.erase(sceneOptions.begin(), sceneOptions.begin() + std::ptrdiff_t(before));
  o.applyCommandLine = [&o, render, sceneOptions](Scene& scene) {
    const Scene saved = o.scene.scene;
    o.scene.scene = scene;
    for (const std::string& name : sceneOptions)
      if (CLI::Option* opt = render->get_option_no_throw(name); opt && opt->count() > 0) opt->run_callback();
    scene = o.scene.scene;
    o.scene.scene = saved;
  };
  CLI::Option* lesson = render->add_option("--lesson", o.lesson, "render a step of this lesson file, as the tour shows it")
                            ->type_name("FILE");
  render->add_option("--step", o.step, "the step of --lesson, from 1 (default 1)")
      ->needs(lesson)
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  render->add_flag("--no-ui", o.noUi, "with --lesson: the bare scene, without caption and labels");
  render->add_option("--out", o.out, "output PNG, written atomically")->required()->type_name("FILE.png");
  render->add_flag("--stats", o.stats,
                   "print a JSON object: NaN/Inf counts and coverage of the float target, triangles, time");
  render->add_option("--supersample", o.supersample,
                     "render N x N samples per pixel and average them (antialiasing; references)")
      ->check(CLI::Range(1, 4))
      ->type_name("N");
  addBackendOption(*render, o.backend);
  return render;
}

namespace {

// `render --lesson FILE --step N`: the step as the tour draws it, command-line options on top.
int renderLessonStep(const RenderOptions& o) {
  using Clock = std::chrono::steady_clock;
  const Lesson lesson = loadLesson(o.lesson);
  const std::size_t count = lesson.steps.size();
  if (o.step < 1 || std::size_t(o.step) > count)
    throw LessonError(lesson.file, lesson.steps.back().line, "step",
                      "--step " + std::to_string(o.step) + " is out of range: the lesson has " +
                          std::to_string(count) + " steps (1.." + std::to_string(count) + ")");
  LessonStep step = lesson.steps[std::size_t(o.step) - 1];
  if (o.applyCommandLine) {
    o.applyCommandLine(step.scene);
    if (step.compare) o.applyCommandLine(*step.compare);
  }
  auto context = createHeadlessContext(o.backend);
  Renderer renderer(dataDir());
  LessonRenderer lessonRenderer(renderer);
  StepRenderOptions options;
  options.width = o.scene.width;
  options.height = o.scene.height;
  options.ui = !o.noUi;
  options.supersample = o.supersample;
  const auto start = Clock::now();
  FloatImage image = lessonRenderer.renderStep(step, stepHeading(lesson, std::size_t(o.step) - 1, Language::English), options);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  savePng8(o.out, image.width, image.height, 3, toRgb8(image).data());
  if (o.stats) {
    ImageStats s = measure(image);
    Scene drawn = step.scene;
    drawn.level = lessonRenderer.levelsDrawn().front().level;
    const int level = drawn.level;
    const std::size_t triangles = renderer.triangleCount(drawn, image.width, image.height);
    std::printf(
        "{\"lesson\": \"%s\", \"step\": %d, \"method\": \"%s\", \"model\": \"%s\", \"level\": %d, "
        "\"width\": %d, \"height\": %d, \"triangles\": %zu, \"nan\": %lld, \"inf\": %lld, "
        "\"coverage\": %.6f, \"frame_ms\": %.3f, \"context\": \"%s\"}\n",
        lesson.name().c_str(), o.step, std::string(methodKey(step.scene.method)).c_str(),
        std::string(modelKey(step.scene.model)).c_str(), level, image.width, image.height, triangles, static_cast<long long>(s.nanCount),
        static_cast<long long>(s.infCount), s.coverage, ms, context->description().c_str());
  }
  return 0;
}

}  // namespace

int runRender(const RenderOptions& o) {
  using Clock = std::chrono::steady_clock;
  if (!o.lesson.empty()) return renderLessonStep(o);
  const std::optional<glm::ivec2> probe = o.scene.scene.overlays.probe;
  if (probe && (probe->x >= o.scene.width || probe->y >= o.scene.height))
    throw CLI::ValidationError("--probe", "pixel " + std::to_string(probe->x) + "," + std::to_string(probe->y) +
                                              " is outside the " + std::to_string(o.scene.width) + "x" +
                                              std::to_string(o.scene.height) + " image");
  // Supersampled, the probe is the sample at the centre of its output pixel.
  Scene scene = o.scene.scene;
  if (probe) scene.overlays.probe = *probe * o.supersample + o.supersample / 2;
  auto context = createHeadlessContext(o.backend);
  Renderer renderer(dataDir());
  RenderTarget target(o.scene.width * o.supersample, o.scene.height * o.supersample);
  const auto start = Clock::now();
  renderer.draw(scene, target);
  FloatImage image = target.read();  // waits for the frame: the time includes the whole draw
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  image = downsample(image, o.supersample);
  savePng8(o.out, image.width, image.height, 3, toRgb8(image).data());
  if (o.stats) {
    ImageStats s = measure(image);
    std::printf(
        "{\"method\": \"%s\", \"model\": \"%s\", \"level\": %d, \"width\": %d, \"height\": %d, "
        "\"triangles\": %zu, \"nan\": %lld, \"inf\": %lld, \"coverage\": %.6f, \"frame_ms\": %.3f, "
        "\"context\": \"%s\"",
        std::string(methodKey(o.scene.scene.method)).c_str(),
        std::string(modelKey(o.scene.scene.model)).c_str(), renderer.levelFor(scene, target.width(), target.height()),
        image.width, image.height, renderer.triangleCount(scene, target.width(), target.height()), static_cast<long long>(s.nanCount),
        static_cast<long long>(s.infCount), s.coverage, ms, context->description().c_str());
    if (probe) {
      ProbeResult r = PixelProber(dataDir()).probe(renderer, scene, target.width(), target.height(), *scene.overlays.probe);
      r.pixel = *probe;
      std::printf(", \"probe\": %s", probeJson(r).c_str());
    }
    std::printf("}\n");
  }
  return 0;
}

}  // namespace bumplab
