#include "lessons/runner/runner_panel.h"

#include "lessons/runner/window_app.h"
#include "renderer/tessellation_level.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace bumplab {
namespace {

const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};

template <typename Enum, size_t N>
bool combo(const char* label, Enum& value, const std::pair<Enum, const char*> (&items)[N]) {
  const char* current = "?";
  for (auto& [v, name] : items)
    if (v == value) current = name;
  bool changed = false;
  if (ImGui::BeginCombo(label, current)) {
    for (auto& [v, name] : items)
      if (ImGui::Selectable(name, v == value)) {
        value = v;
        changed = true;
      }
    ImGui::EndCombo();
  }
  return changed;
}

bool isParallax(Method m) {
  return m == Method::Parallax || m == Method::OffsetLimited || m == Method::Steep ||
         m == Method::Pom || m == Method::Relief;
}

// Bilinear, wrapping: the depth maps tile. (x, y) in texels of the image, rows from the top.
float sampleDepth(const Image& image, glm::vec2 st) {
  const float x = st.x * float(image.width) - 0.5f, y = (1.0f - st.y) * float(image.height) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto at = [&](int i, int j) {
    i = ((i % image.width) + image.width) % image.width;
    j = ((j % image.height) + image.height) % image.height;
    return image.at(i, j, 0);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

}  // namespace

void RunnerPanel::draw(RunnerState& state, Renderer& renderer) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + 10, viewport->WorkPos.y + 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(viewport->WorkSize.x * 0.38f - 20, viewport->WorkSize.y - 20), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.82f);
  ImGui::Begin("bumplab");
  lessonControls(state);
  ImGui::Separator();
  sceneControls(state);
  probeSection(state, renderer);
  if (ImGui::CollapsingHeader("Keys and mouse")) ImGui::TextWrapped("%s", kKeyHelp);
  if (!state.status.empty()) ImGui::TextDisabled("%s", state.status.c_str());
  ImGui::End();
}

void RunnerPanel::lessonControls(RunnerState& s) {
  if (!s.lessonError.empty()) ImGui::TextColored(kErrorColour, "%s", s.lessonError.c_str());
  if (!s.shaderError.empty()) ImGui::TextColored(kErrorColour, "%s", s.shaderError.c_str());
  if (!s.inLesson()) {
    ImGui::TextWrapped("Free scene (no lesson).");
    return;
  }
  const std::string title = lessonTitle(*s.lesson, s.language);
  if (ImGui::BeginCombo("Lesson", title.c_str())) {
    for (std::size_t i = 0; i < s.lessonFiles.size(); ++i)
      if (ImGui::Selectable(s.lessonFiles[i].stem().string().c_str(), i == s.lessonIndex)) {
        s.lessonIndex = i;
        s.lesson.reset();
        loadCurrentLesson(s);
      }
    ImGui::EndCombo();
  }
  if (!s.inLesson()) return;
  if (ImGui::ArrowButton("previous", ImGuiDir_Left)) goToStep(s, s.step == 0 ? 0 : s.step - 1);
  ImGui::SameLine();
  ImGui::Text("Step %zu of %zu", s.step + 1, s.lesson->steps.size());
  ImGui::SameLine();
  if (ImGui::ArrowButton("next", ImGuiDir_Right)) goToStep(s, s.step + 1);
  ImGui::SameLine(0, 30);
  bool croatian = s.language == Language::Croatian;
  if (ImGui::Checkbox("hrvatski", &croatian)) s.language = croatian ? Language::Croatian : Language::English;
  ImGui::Spacing();
  // The panel wraps the caption to its own width: the file's single line breaks become spaces,
  // blank lines stay paragraph breaks.
  std::string caption = stepCaption(*s.currentStep(), s.language);
  for (std::size_t i = 0; i < caption.size(); ++i)
    if (caption[i] == '\n' && (i + 1 >= caption.size() || caption[i + 1] != '\n') && (i == 0 || caption[i - 1] != '\n'))
      caption[i] = ' ';
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(caption.c_str());
  ImGui::PopTextWrapPos();
}

void RunnerPanel::sceneControls(RunnerState& s) {
  Scene& scene = s.scene;
  static const std::pair<Method, const char*> kMethods[] = {
      {Method::Flat, "flat"},       {Method::Gouraud, "gouraud"},   {Method::Phong, "phong"},
      {Method::Blinn, "blinn"},     {Method::Normal, "normal"},     {Method::Parallax, "parallax"},
      {Method::OffsetLimited, "offset-limited"}, {Method::Steep, "steep"}, {Method::Pom, "pom"},
      {Method::Relief, "relief"},   {Method::Displaced, "displaced"}};
  combo("Method", scene.method, kMethods);
  ImGui::Checkbox("ambient (A)", &scene.terms.ambient);
  ImGui::SameLine();
  ImGui::Checkbox("diffuse (D)", &scene.terms.diffuse);
  ImGui::SameLine();
  ImGui::Checkbox("specular (S)", &scene.terms.specular);
  ImGui::Checkbox("frames (T)", &scene.overlays.tangentFrames);
  ImGui::SameLine();
  ImGui::Checkbox("L N R V (V)", &scene.overlays.vectors);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe (W)", &scene.overlays.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("light", &scene.overlays.light);
  ImGui::Checkbox("orbit camera (O)", &s.orbitCamera);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("°/s##camera", &s.cameraSpeed, -90.0f, 90.0f, "%.0f");
  ImGui::Checkbox("circle light (L)", &s.orbitLight);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("°/s##light", &s.lightSpeed, -180.0f, 180.0f, "%.0f");
  bool autoLevel = scene.level == kAutoLevel;
  if (ImGui::Checkbox("auto level", &autoLevel)) scene.level = autoLevel ? kAutoLevel : std::max(s.levelDrawn, 1);
  ImGui::SameLine();
  if (autoLevel)
    ImGui::Text("level %d: chord error < %.1f px", s.levelDrawn, kChordBoundPixels);
  else
    ImGui::SliderInt("level", &scene.level, 1, scene.method == Method::Displaced ? 512 : 64);
  ImGui::SliderFloat("shininess n", &scene.material.shininess, 1.0f, 200.0f, "%.0f");
  if (!usesMaps(scene.method)) return;
  BumpSettings& b = scene.bumps;
  static const char* kMaps[] = {"bricks", "stones", "dent", "bump", "fine"};
  if (ImGui::BeginCombo("maps", b.maps.c_str())) {
    for (const char* m : kMaps)
      if (ImGui::Selectable(m, b.maps == m)) b.maps = m;
    ImGui::EndCombo();
  }
  ImGui::SliderFloat("depth scale s", &b.depthScale, 0.0f, 0.3f, "%.3f");
  static const std::pair<TbnFrame, const char*> kFrames[] = {{TbnFrame::General, "general inverse TBN"},
                                                             {TbnFrame::Orthonormal, "orthonormal (transpose)"}};
  combo("frame", b.frame, kFrames);
  ImGui::Checkbox("bumps on specular", &b.bumpSpecular);
  ImGui::SameLine();
  ImGui::Checkbox("green down (DirectX)", &b.greenDown);
  if (isParallax(scene.method)) {
    ImGui::DragIntRange2("layers", &b.minLayers, &b.maxLayers, 0.2f, 1, 256);
    if (scene.method == Method::Relief) ImGui::SliderInt("refine", &b.refineSteps, 0, 16);
    if (scene.method == Method::Pom || scene.method == Method::Relief)
      ImGui::SliderFloat("pixels per layer", &b.pixelsPerLayer, 0.0f, 8.0f, b.pixelsPerLayer > 0.0f ? "%.1f" : "off");
    ImGui::Checkbox("self-shadow", &b.selfShadow);
  }
  static const std::pair<DebugView, const char*> kViews[] = {
      {DebugView::Shaded, "shaded"},         {DebugView::LightTangent, "light in tangent space"},
      {DebugView::MapNormal, "map normal"},  {DebugView::NdotL, "N·L"},
      {DebugView::ParallaxOffset, "parallax offset"}, {DebugView::Layers, "layers marched"}};
  combo("view", b.view, kViews);
}

void RunnerPanel::probeSection(RunnerState& s, Renderer& renderer) {
  if (!ImGui::CollapsingHeader("Probe (click the teapot)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (!s.probe) {
    ImGui::TextDisabled("Click a pixel to see the numbers behind it.");
    return;
  }
  ImGui::SetWindowFontScale(0.85f);  // the probe's lines are long: vectors with three components
  for (const std::string& line : probeLines(*s.probe)) ImGui::TextUnformatted(line.c_str());
  ImGui::SetWindowFontScale(1.0f);
  if (s.probe->hit && s.probe->bump && isParallax(s.scene.method)) depthProfile(s, renderer);
}

const Image* RunnerPanel::depthMap(const BumpSettings& b) {
  const std::string file = b.depthMapFile.empty() ? (dataDir_ / "media" / "maps" / (b.maps + "_depth.png")).string()
                                                  : b.depthMapFile;
  auto it = depthMaps_.find(file);
  if (it == depthMaps_.end()) {
    try {
      it = depthMaps_.emplace(file, loadPng(file)).first;
    } catch (const ImageError&) {
      return nullptr;
    }
  }
  return &it->second;
}

// The depth map along the view ray under the probed pixel, as the parallax methods see it: the
// ray enters at depth 0 and reaches depth 1 after a shift of −s·V.xy/V.z in texture space. Drawn:
// the depth profile, the ray, the layers marched, where the method settled, and the true
// intersection (the first crossing, found by fine sampling).
void RunnerPanel::depthProfile(const RunnerState& s, Renderer&) {
  const BumpProbe& b = *s.probe->bump;
  const Image* map = depthMap(s.scene.bumps);
  if (!map || b.Vt.z <= 0.0f) return;
  const glm::vec2 shift = -s.scene.bumps.depthScale * glm::vec2(b.Vt) / std::max(b.Vt.z, 1e-4f);
  constexpr int kSamples = 256;
  float profile[kSamples + 1];
  float truth = 1.0f;
  for (int i = 0; i <= kSamples; ++i) {
    const float t = float(i) / kSamples;
    profile[i] = sampleDepth(*map, b.st + t * shift);
    if (truth == 1.0f && profile[i] <= t) truth = t;
  }
  ImGui::Text("Depth under the view ray (down = deeper)");
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 160.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  auto point = [&](float t, float depth) { return ImVec2(origin.x + t * size.x, origin.y + depth * size.y); };
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(20, 20, 24, 255));
  for (int i = 0; i < kSamples; ++i)  // the surface, filled below
    draw->AddQuadFilled(point(float(i) / kSamples, profile[i]), point(float(i + 1) / kSamples, profile[i + 1]),
                        point(float(i + 1) / kSamples, 1.0f), point(float(i) / kSamples, 1.0f),
                        IM_COL32(150, 95, 50, 255));
  draw->AddLine(point(0, 0), point(1, 1), IM_COL32(255, 255, 255, 200), 2.0f);  // the view ray
  const int layers = std::max(s.scene.bumps.maxLayers, 1);
  if (b.layers > 0)
    for (int i = 0; i <= std::min(b.layers, layers); ++i)
      draw->AddCircleFilled(point(float(i) / layers, float(i) / layers), 3.0f, IM_COL32(120, 200, 255, 255));
  draw->AddCircleFilled(point(b.depth, b.depth), 6.0f, IM_COL32(255, 220, 0, 255));  // where it settled
  draw->AddCircle(point(truth, truth), 9.0f, IM_COL32(80, 255, 120, 255), 0, 2.0f);  // the truth
  ImGui::Dummy(size);
  ImGui::TextWrapped("blue: layers marched; yellow: where %s settled (depth %.3f); green ring: the true "
                     "intersection (depth %.3f)",
                     std::string(methodKey(s.scene.method)).c_str(), b.depth, truth);
}

}  // namespace bumplab
