// `bumplab tour --out DIR`: every step of every lesson as a PNG, DIR/<lesson>-<step>.png, and
// DIR/index.html, a handout that shows them in order with their captions.
#pragma once
#include "lessons/runner/lesson.h"
#include "lessons/runner/lesson_render.h"
#include "renderer/gl_context.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace bumplab {

struct TourOptions {
  std::string out;
  std::string lessonsDir;  // empty: the shipped lessons (dataDir()/lessons)
  int width = kLessonFrameWidth, height = kLessonFrameHeight;
  Language language = Language::English;
  int maxLevel = 0;        // > 0: cap tessellation levels (a quick preview)
  bool animate = false;    // a short loop beside each still of a step about motion (`animate`)
  HeadlessBackend backend = HeadlessBackend::OSMesa;
};

CLI::App* addTourCommand(CLI::App& app, TourOptions& options);
int runTour(const TourOptions& options);

// The PNG of a step: "01-phong-terms-02.png" (steps counted from 1, two digits so they sort).
std::string stepImageName(const Lesson& lesson, std::size_t index);

// The handout: UTF-8 HTML, every text escaped, images by their file names.
// With `videos`, steps that animate get their loop, "<image stem>.mp4", beside the still.
// meshNotes[lesson][step]: the level and triangles each step was drawn with (meshNote), shown
// under its caption.
std::string handoutHtml(const std::vector<Lesson>& lessons, Language language, bool videos = false,
                        const std::vector<std::vector<std::string>>& meshNotes = {});
// "level 12, 9 120 triangles (chosen: ...)" for a step drawn at `levels` (two for a comparison).
std::string meshNote(const std::vector<LessonRenderer::LevelDrawn>& levels, const std::vector<std::size_t>& triangles,
                     Language language);
std::string htmlEscape(std::string_view text);

}  // namespace bumplab
