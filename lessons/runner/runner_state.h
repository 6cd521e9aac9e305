// Everything the lesson window knows, in one struct (as Dear ImGui's backends keep theirs): the
// lesson and step, the scene on screen, the probe, the reload watch and the input state.
#pragma once
#include "lessons/runner/lesson.h"
#include "lessons/runner/lesson_render.h"
#include "renderer/probe.h"
#include "renderer/scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bumplab {

struct RunnerState {
  // The lesson: the last version that parsed, and the error of the newest one if it did not.
  std::vector<std::filesystem::path> lessonFiles;
  std::size_t lessonIndex = 0;
  std::optional<Lesson> lesson;
  std::size_t step = 0;
  std::filesystem::file_time_type lessonTime{};
  std::string lessonError;

  Scene scene;  // what is on screen: the step's scene plus the presenter's toggles
  int levelDrawn = 0;  // the tessellation level of the last frame (the chosen one when auto)

  // Motion: bumps read far better in motion than in stills. Degrees per second.
  bool orbitCamera = false, orbitLight = false;
  float cameraSpeed = 20.0f, lightSpeed = 45.0f;
  Language language = Language::English;
  bool panelVisible = true;

  std::filesystem::file_time_type shaderTime{};
  std::string shaderError;  // the newest shader's log; the previous program keeps running

  std::optional<ProbeResult> probe;
  std::string status;  // one line: the last screenshot, a reload

  // Mouse: a press that does not move is a probe click, a drag orbits (Shift: moves the light).
  bool pressed = false, dragged = false, movingLight = false;
  double pressX = 0, pressY = 0, lastX = 0, lastY = 0;
  std::optional<glm::dvec2> click;  // a probe click, as a fraction of the window (0..1)
  bool screenshotRequested = false;
  bool fullscreenRequested = false;

  bool inLesson() const { return lesson && !lesson->steps.empty(); }
  const LessonStep* currentStep() const { return inLesson() ? &lesson->steps[step] : nullptr; }
};

// Moves to step `index` of the lesson (clamped), taking that step's scene.
void goToStep(RunnerState& state, std::size_t index);
// Reads lessonFiles[lessonIndex]; on an error keeps the last good lesson and records the error.
void loadCurrentLesson(RunnerState& state);
// Turns the camera and the light by what `seconds` of their orbits covers.
void advanceMotion(RunnerState& state, float seconds);
// Applies one key press (GLFW key code, shift held or not) to the state.
void pressKey(RunnerState& state, int key, bool shift);

}  // namespace bumplab
