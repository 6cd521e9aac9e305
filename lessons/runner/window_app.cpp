#include "lessons/runner/window_app.h"

#include "lessons/runner/runner_panel.h"
#include "lessons/runner/runner_state.h"
#include "renderer/data_dir.h"
#include "renderer/image.h"
#include "renderer/renderer.h"
#include "renderer/window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace bumplab {

const char* const kKeyHelp =
    "Keys: Right / Page Down / Space next step; Left / Page Up / Shift+Space previous step; "
    "A ambient, D diffuse, S specular (toggle each term); T tangent frames; V the L, N, R, V "
    "arrows; W wireframe; O orbit the camera; L circle the light; H hide the panel; P screenshot; "
    "F11 fullscreen; Esc quit. "
    "Mouse: click the teapot to probe a pixel; drag to orbit; scroll to zoom; Shift+drag moves "
    "the light.";

CLI::App* addRunCommand(CLI::App& app, RunOptions& o) {
  CLI::App* run = app.add_subcommand("run", std::string("open the lesson window (the default). ") + kKeyHelp);
  addSceneOptions(*run, o.scene);
  run->add_option("--lesson", o.lesson, "lesson file (default: the first in lessons/)")->type_name("FILE");
  run->add_option("--step", o.step, "start at this step, from 1")->check(CLI::PositiveNumber);
  run->add_option("--lang", o.language, "captions: en or hr")->check(CLI::IsMember({"en", "hr"}));
  run->add_option("--frames", o.frames, "draw N frames, then exit (for tests)")->check(CLI::NonNegativeNumber);
  run->add_option("--keys", o.keys, "tests: keys pressed one per frame, e.g. A,D,Right,click:640:360")
      ->type_name("LIST");
  run->add_flag("--print-state", o.printState, "tests: print the final state as JSON");
  run->callback([run, &o] { o.freeScene = run->count("--method") > 0 && o.lesson.empty(); });
  return run;
}

namespace {

constexpr float kPanelWidth = 0.38f;  // of the window's width

// One app per window: the GLFW callbacks find it through the window's user pointer.
struct App {
  RunnerState state;
  Window* window = nullptr;
};

App& appOf(GLFWwindow* w) { return *static_cast<App*>(glfwGetWindowUserPointer(w)); }

int keyByName(const std::string& name) {
  static const std::pair<const char*, int> kNames[] = {
      {"Right", GLFW_KEY_RIGHT}, {"Left", GLFW_KEY_LEFT}, {"PageDown", GLFW_KEY_PAGE_DOWN},
      {"PageUp", GLFW_KEY_PAGE_UP}, {"Space", GLFW_KEY_SPACE}, {"F11", GLFW_KEY_F11}};
  for (auto& [n, key] : kNames)
    if (name == n) return key;
  if (name.size() == 1 && std::isalnum(static_cast<unsigned char>(name[0])))
    return std::toupper(static_cast<unsigned char>(name[0]));  // GLFW letter and digit keys are ASCII
  return GLFW_KEY_UNKNOWN;
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
  pressKey(appOf(w).state, key, (mods & GLFW_MOD_SHIFT) != 0);
}

void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  RunnerState& s = appOf(w).state;
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  if (action == GLFW_PRESS) {
    if (ImGui::GetIO().WantCaptureMouse) return;
    s.pressed = true;
    s.dragged = false;
    s.movingLight = (mods & GLFW_MOD_SHIFT) != 0;
    glfwGetCursorPos(w, &s.pressX, &s.pressY);
    s.lastX = s.pressX;
    s.lastY = s.pressY;
  } else if (s.pressed) {
    s.pressed = false;
    if (!s.dragged) {  // a click: the frame loop turns it into a probe pixel
      int ww = 1, wh = 1;
      glfwGetWindowSize(w, &ww, &wh);
      s.click = glm::dvec2(s.pressX / ww, s.pressY / wh);
    }
  }
}

void onCursor(GLFWwindow* w, double x, double y) {
  RunnerState& s = appOf(w).state;
  if (!s.pressed) return;
  if (std::abs(x - s.pressX) + std::abs(y - s.pressY) > 3.0) s.dragged = true;
  const float dx = float(x - s.lastX), dy = float(y - s.lastY);
  s.lastX = x;
  s.lastY = y;
  if (!s.dragged) return;
  if (s.movingLight) {
    // Orbit the light about the vertical axis through the teapot, and raise or lower it.
    glm::vec3& p = s.scene.light.position;
    const float angle = glm::radians(dx * 0.4f), c = std::cos(angle), si = std::sin(angle);
    p = {c * p.x + si * p.z, std::clamp(p.y - dy * 0.03f, -10.0f, 15.0f), -si * p.x + c * p.z};
  } else {
    s.scene.camera.azimuthDeg -= dx * 0.3f;
    s.scene.camera.elevationDeg = std::clamp(s.scene.camera.elevationDeg + dy * 0.3f, -89.0f, 89.0f);
  }
}

void onScroll(GLFWwindow* w, double, double dy) {
  if (ImGui::GetIO().WantCaptureMouse) return;
  OrbitCamera& c = appOf(w).state.scene.camera;
  c.distance = std::clamp(c.distance * float(std::pow(0.9, dy)), 3.0f, 40.0f);
}

std::filesystem::file_time_type newestShader(const std::filesystem::path& dir) {
  std::filesystem::file_time_type newest{};
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    newest = std::max(newest, entry.last_write_time(ec));
  return newest;
}

// Live reload: a changed lesson file is parsed again (an error keeps the last good lesson on
// screen), changed shaders are recompiled (a failure keeps the previous program running).
void reloadChanged(RunnerState& s, Renderer& renderer, const std::filesystem::path& shaderDir) {
  std::error_code ec;
  if (s.inLesson() || !s.lessonError.empty()) {
    auto t = std::filesystem::last_write_time(s.lessonFiles[s.lessonIndex], ec);
    if (!ec && t != s.lessonTime) {
      loadCurrentLesson(s);
      s.status = s.lessonError.empty() ? "lesson reloaded" : "lesson has an error; showing the last good version";
    }
  }
  auto t = newestShader(shaderDir);
  if (t != s.shaderTime) {
    s.shaderTime = t;
    s.shaderError = renderer.reloadShaders();
    s.status = s.shaderError.empty() ? "shaders reloaded" : "a shader failed; the previous program keeps running";
  }
}

// A screenshot of what the window shows, panel included, written atomically.
void saveScreenshot(RunnerState& s, int width, int height) {
  std::vector<std::uint8_t> rgb(size_t(width) * size_t(height) * 3), flipped(rgb.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  for (int y = 0; y < height; ++y)
    std::copy_n(&rgb[size_t(height - 1 - y) * size_t(width) * 3], size_t(width) * 3, &flipped[size_t(y) * size_t(width) * 3]);
  const auto stamp = std::chrono::system_clock::now().time_since_epoch().count();
  const std::string name = "bumplab-screenshot-" + std::to_string(stamp / 1000000) + ".png";
  try {
    savePng8(name, width, height, 3, flipped.data());
    s.status = "saved " + name;
  } catch (const std::exception& e) {
    s.status = e.what();
  }
}

void loadFonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  // Latin with the Croatian letters, Greek, sub- and superscripts, arrows and the mathematical
  // operators the captions' equations use.
  static const ImWchar kRanges[] = {0x0020, 0x024F, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2070, 0x209F,
                                    0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::filesystem::exists(font))
    io.Fonts->AddFontFromFileTTF(font, 20.0f * scale, nullptr, kRanges);
  else
    std::fprintf(stderr, "bumplab: %s missing (install fonts-dejavu-core); captions use ImGui's ASCII font\n", font);
}

void printState(const RunnerState& s) {
  const Scene& c = s.scene;
  std::printf("{\"lesson\": \"%s\", \"step\": %zu, \"method\": \"%s\", \"ambient\": %s, \"diffuse\": %s, "
              "\"specular\": %s, \"frames\": %s, \"vectors\": %s, \"wireframe\": %s, \"panel\": %s, "
              "\"lesson_error\": \"%s\"}\n",
              s.inLesson() ? s.lesson->name().c_str() : "", s.step + 1,
              std::string(methodKey(c.method)).c_str(), c.terms.ambient ? "true" : "false",
              c.terms.diffuse ? "true" : "false", c.terms.specular ? "true" : "false",
              c.overlays.tangentFrames ? "true" : "false", c.overlays.vectors ? "true" : "false",
              c.overlays.wireframe ? "true" : "false", s.panelVisible ? "true" : "false",
              s.lessonError.empty() ? "" : "yes");
}

}  // namespace

int runWindow(const RunOptions& o) {
  Window window(o.scene.width, o.scene.height, "bumplab");
  App app;
  app.window = &window;
  RunnerState& s = app.state;
  s.language = o.language == "hr" ? Language::Croatian : Language::English;
  const std::filesystem::path data = dataDir();
  if (o.freeScene) {
    s.scene = o.scene.scene;
  } else {
    s.lessonFiles = o.lesson.empty() ? lessonFiles(data / "lessons") : std::vector<std::filesystem::path>{o.lesson};
    loadCurrentLesson(s);
    if (!s.lessonError.empty() && !s.lesson) std::fprintf(stderr, "bumplab: %s\n", s.lessonError.c_str());
    goToStep(s, std::size_t(o.step - 1));
  }

  glfwSetWindowUserPointer(window.handle(), &app);
  glfwSetKeyCallback(window.handle(), onKey);
  glfwSetMouseButtonCallback(window.handle(), onMouseButton);
  glfwSetCursorPosCallback(window.handle(), onCursor);
  glfwSetScrollCallback(window.handle(), onScroll);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // nothing written behind the teacher's back
  float scaleX = 1, scaleY = 1;
  glfwGetWindowContentScale(window.handle(), &scaleX, &scaleY);
  loadFonts(std::max(1.0f, scaleX));
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);  // chains to the callbacks above
  ImGui_ImplOpenGL3_Init("#version 330 core");

  Renderer renderer(data);
  LessonRenderer lessonRenderer(renderer);
  RunnerPanel panel(data);
  PixelProber prober(data);
  s.shaderTime = newestShader(data / "shaders");
  std::unique_ptr<RenderTarget> target;
  GlTexture composed;  // comparisons are composed on the CPU and shown through this texture
  std::vector<std::string> keys;
  std::stringstream keyList(o.keys);
  for (std::string k; std::getline(keyList, k, ',');) keys.push_back(k);
  int reloadCountdown = 0;
  double lastTime = glfwGetTime();

  for (int frame = 0; !window.shouldClose() && (o.frames == 0 || frame < o.frames); ++frame) {
    glfwPollEvents();
    const double now = glfwGetTime();
    // Tests step time by a fixed 1/60 s, so their frames are the same on any machine.
    advanceMotion(s, o.frames > 0 ? 1.0f / 60.0f : float(std::min(now - lastTime, 0.1)));
    lastTime = now;
    if (size_t(frame) < keys.size()) {
      const std::string& k = keys[size_t(frame)];
      int x = 0, y = 0;
      if (std::sscanf(k.c_str(), "click:%d:%d", &x, &y) == 2) {  // a click at window pixel x, y
        int ww = 1, wh = 1;
        glfwGetWindowSize(window.handle(), &ww, &wh);
        s.click = glm::dvec2(double(x) / ww, double(y) / wh);
      } else {
        pressKey(s, keyByName(k), false);
      }
    }
    if (s.fullscreenRequested) {
      window.toggleFullscreen();
      s.fullscreenRequested = false;
    }
    if (--reloadCountdown <= 0) {  // about twice a second at 60 frames per second
      reloadChanged(s, renderer, data / "shaders");
      reloadCountdown = 30;
    }
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    if (w <= 0 || h <= 0) continue;  // minimised
    if (!target || target->width() != w || target->height() != h) target = std::make_unique<RenderTarget>(w, h);

    // Where the picture goes: beside the panel. A single scene is drawn full size with its image
    // shifted right; a comparison is composed at the size of the free area.
    // A picture step (a chart) is composed the same way.
    const LessonStep* step = s.currentStep();
    const LessonStep* comparing = step && (step->compare || !step->picture.empty()) ? step : nullptr;
    const int freeLeft = s.panelVisible ? int(float(w) * kPanelWidth) : 0;
    if (s.click) {  // window fraction -> lesson-frame pixel of the picture under the cursor
      glm::dvec2 f = *s.click;
      if (comparing) f.x = (f.x * w - freeLeft) / double(w - freeLeft);
      s.scene.overlays.probe = glm::ivec2(int(f.x * kLessonFrameWidth), int(f.y * kLessonFrameHeight));
      s.scene.overlays.vectors = true;
      s.click.reset();
    }
    Scene scene = s.scene;
    if (!comparing) scene.camera.shiftX = 0.5f * float(freeLeft) / float(w);
    const int pictureWidth = comparing ? w - freeLeft : w;
    if (scene.overlays.probe)
      scene.overlays.probe = glm::ivec2(*scene.overlays.probe * glm::ivec2(pictureWidth, h) /
                                        glm::ivec2(kLessonFrameWidth, kLessonFrameHeight));
    try {
      if (comparing) {
        LessonStep shown = *comparing;
        shown.scene = s.scene;
        FloatImage image = lessonRenderer.renderStep(shown, "", StepRenderOptions{pictureWidth, h, false, s.language});
        glBindTexture(GL_TEXTURE_2D, composed.id());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, image.width, image.height, 0, GL_RGBA, GL_FLOAT, image.rgba.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        s.levelDrawn = lessonRenderer.levelsDrawn().front().level;
      } else {
        renderer.draw(scene, *target);
        window.present(*target);
        s.levelDrawn = renderer.levelFor(scene, target->width(), target->height());
      }
      // The probe's CPU ray cast is too slow for every frame: on a new pixel, else a few times
      // a second (the scene may have changed under it).
      if (scene.overlays.probe && (!s.probe || s.probe->pixel != *scene.overlays.probe || frame % 10 == 0))
        s.probe = prober.probe(renderer, scene, pictureWidth, h, *scene.overlays.probe);
      else if (!scene.overlays.probe)
        s.probe.reset();
    } catch (const std::exception& e) {
      s.status = e.what();
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (comparing) {  // the image's rows run top-down, as the texture's do
      const ImVec2 display = ImGui::GetIO().DisplaySize;
      ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), display, IM_COL32(15, 18, 23, 255));
      ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(composed.id())),
                                               ImVec2(display.x * float(freeLeft) / float(w), 0), display);
    }
    if (s.panelVisible) panel.draw(s, renderer);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (s.screenshotRequested) {
      saveScreenshot(s, w, h);
      s.screenshotRequested = false;
    }
    glfwSwapBuffers(window.handle());
    reportGlError("lesson window frame");
  }
  if (o.printState) printState(s);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace bumplab
