#include "lessons/runner/tour_command.h"

#include "lessons/runner/turntable_command.h"

#include "lessons/runner/render_command.h"
#include "lessons/runner/scene_options.h"
#include "renderer/data_dir.h"
#include "renderer/image.h"

#include <chrono>
#include <cstdio>

namespace bumplab {
namespace fs = std::filesystem;

CLI::App* addTourCommand(CLI::App& app, TourOptions& o) {
  CLI::App* tour = app.add_subcommand("tour", "render every step of every lesson to DIR, with an index.html handout");
  tour->add_option("--out", o.out, "output folder (created if missing)")->required()->type_name("DIR");
  tour->add_option_function<std::string>(
          "--size", [&o](const std::string& t) { parseSize("--size", t, o.width, o.height); },
          "image size in pixels (default 1280x720)")
      ->type_name("WxH");
  tour->add_option_function<std::string>(
          "--lang",
          [&o](const std::string& t) {
            if (t == "en") o.language = Language::English;
            else if (t == "hr") o.language = Language::Croatian;
            else throw CLI::ValidationError("--lang", "use en or hr, not '" + t + "'");
          },
          "language of the captions and the handout: en (default) or hr")
      ->type_name("en|hr");
  tour->add_option("--lessons", o.lessonsDir, "folder of lesson files (default: the shipped lessons)")
      ->type_name("DIR");
  tour->add_flag("--animate", o.animate, "a short turntable loop (mp4, ffmpeg) beside each step about motion");
  tour->add_option("--max-level", o.maxLevel, "cap every tessellation level (a quick preview)")
      ->check(CLI::Range(1, 256))
      ->type_name("N");
  addBackendOption(*tour, o.backend);
  return tour;
}

std::string stepImageName(const Lesson& lesson, std::size_t index) {
  char number[16];
  std::snprintf(number, sizeof number, "%02zu", index + 1);
  return lesson.name() + "-" + number + ".png";
}

std::string htmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// 9120 -> "9 120": thin groups, as the captions write numbers.
std::string groupedThousands(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

// Caption lines become <br>-separated, after escaping.
std::string htmlLines(std::string_view text) {
  std::string escaped = htmlEscape(text), out;
  for (char c : escaped) out += c == '\n' ? std::string("<br>\n") : std::string(1, c);
  return out;
}

}  // namespace

std::string meshNote(const std::vector<LessonRenderer::LevelDrawn>& levels, const std::vector<std::size_t>& triangles,
                     Language language) {
  const bool hr = language == Language::Croatian;
  std::string note;
  bool anyChosen = false;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (!note.empty()) note += "; ";
    if (levels.size() > 1) note += k == 0 ? "A: " : "B: ";
    note += (hr ? "razina " : "level ") + std::to_string(levels[k].level) + ", " + groupedThousands(triangles[k]) +
            (hr ? " trokuta" : " triangles");
    note += levels[k].chosen ? "*" : "";
    anyChosen = anyChosen || levels[k].chosen;
  }
  if (anyChosen)
    note += hr ? " (*odabrano za pogled: najmanje razine čija tetiva odstupa manje od pola piksela)"
               : " (*chosen for the view: the fewest whose chord error is under half a pixel)";
  return note;
}

std::string handoutHtml(const std::vector<Lesson>& lessons, Language language, bool videos,
                        const std::vector<std::vector<std::string>>& meshNotes) {
  const bool hr = language == Language::Croatian;
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"";
  h += hr ? "hr" : "en";
  h += "\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  h += hr ? "bumplab: prikaz površinskih neravnina" : "bumplab: displaying bumpy surfaces";
  h += "</title>\n<style>\n"
       "body{font-family:'DejaVu Sans',sans-serif;max-width:1320px;margin:2em auto;padding:0 1em;"
       "background:#15171c;color:#e8e8e8;line-height:1.45}\n"
       "h1{font-weight:600}h2{border-bottom:1px solid #444;padding-bottom:.2em;margin-top:2.5em}\n"
       "figure{margin:1.5em 0}img{max-width:100%;height:auto;border:1px solid #333}\n"
       "figcaption{margin-top:.5em;font-size:1.05em}\n"
       ".step{color:#f0c060;font-weight:600}.mesh{color:#999;font-size:.9em}a{color:#8cf}nav li{margin:.2em 0}\n"
       "</style>\n</head>\n<body>\n<h1>";
  h += hr ? "Prikaz površinskih neravnina" : "Displaying bumpy surfaces";
  h += "</h1>\n<p>";
  h += hr ? "Lekcije bumplaba redom, korak po korak. Neravnine se bolje vide u pokretu nego na slikama: "
            "pokrenite <code>bumplab run --lesson DATOTEKA</code> i okrećite čajnik."
          : "The bumplab lessons in order, step by step. Bumps read far better in motion than in stills: "
            "run <code>bumplab run --lesson FILE</code> and turn the teapot.";
  h += "</p>\n<nav><ol>\n";
  for (const Lesson& l : lessons)
    h += "<li><a href=\"#" + htmlEscape(l.name()) + "\">" + htmlEscape(lessonTitle(l, language)) + "</a> (" +
         std::to_string(l.steps.size()) + (hr ? " koraka" : " steps") + ")</li>\n";
  h += "</ol></nav>\n";
  for (const Lesson& l : lessons) {
    h += "<section id=\"" + htmlEscape(l.name()) + "\">\n<h2>" + htmlEscape(lessonTitle(l, language)) + "</h2>\n";
    for (std::size_t i = 0; i < l.steps.size(); ++i) {
      const std::string image = htmlEscape(stepImageName(l, i));
      const bool moving = videos && (l.steps[i].orbitCamera || l.steps[i].orbitLight);
      h += "<figure>\n<img src=\"" + image + "\" alt=\"" + htmlEscape(lessonTitle(l, language)) + ", " +
           (hr ? "korak " : "step ") + std::to_string(i + 1) + "\" loading=\"lazy\">\n";
      if (moving)
        h += "<video src=\"" + htmlEscape(fs::path(stepImageName(l, i)).replace_extension(".mp4").string()) +
             "\" autoplay loop muted playsinline width=\"640\"></video>\n";
      h += std::string("<figcaption><span class=\"step\">") +
           (hr ? "Korak " : "Step ") + std::to_string(i + 1) + ".</span> " + htmlLines(stepCaption(l.steps[i], language));
      const std::size_t li = std::size_t(&l - lessons.data());
      if (li < meshNotes.size() && i < meshNotes[li].size() && !meshNotes[li][i].empty())  // none for a picture
        h += "<br>\n<span class=\"mesh\">" + htmlEscape(meshNotes[li][i]) + "</span>";
      h += "</figcaption>\n</figure>\n";
    }
    h += "</section>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

int runTour(const TourOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const fs::path dir = o.lessonsDir.empty() ? dataDir() / "lessons" : fs::path(o.lessonsDir);
  const std::vector<fs::path> files = lessonFiles(dir);
  if (files.empty()) throw std::runtime_error("no lesson files (*.toml) in " + dir.string());

  // Every lesson is checked before anything is drawn: a broken file is reported with its line
  // and key, and no half-finished handout is left behind.
  std::vector<Lesson> lessons;
  std::size_t total = 0;
  for (const fs::path& f : files) {
    lessons.push_back(loadLesson(f));
    total += lessons.back().steps.size();
  }

  fs::create_directories(o.out);
  auto context = createHeadlessContext(o.backend);
  Renderer renderer(dataDir());
  LessonRenderer lessonRenderer(renderer);
  StepRenderOptions options;
  options.width = o.width;
  options.height = o.height;
  options.language = o.language;
  options.maxLevel = o.maxLevel;

  const bool videos = o.animate && ffmpegAvailable();
  if (o.animate && !videos)
    std::fprintf(stderr, "bumplab: ffmpeg not found, so no loops (install it: sudo apt-get install ffmpeg); the stills follow\n");
  std::size_t done = 0;
  std::vector<std::vector<std::string>> meshNotes;
  for (const Lesson& lesson : lessons) {
    meshNotes.emplace_back();
    for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
      const auto t0 = Clock::now();
      FloatImage image = lessonRenderer.renderStep(lesson, i, options);
      std::vector<std::size_t> triangles;
      for (const LessonRenderer::LevelDrawn& drawn : lessonRenderer.levelsDrawn()) {
        const LessonStep& step = lesson.steps[i];
        Scene scene = triangles.empty() || !step.compare ? step.scene : *step.compare;
        scene.level = drawn.level;
        triangles.push_back(renderer.triangleCount(scene, o.width, o.height));
      }
      meshNotes.back().push_back(meshNote(lessonRenderer.levelsDrawn(), triangles, o.language));
      const fs::path png = fs::path(o.out) / stepImageName(lesson, i);
      savePng8(png, image.width, image.height, 3, toRgb8(image).data());
      const LessonStep& step = lesson.steps[i];
      if (videos && (step.orbitCamera || step.orbitLight)) {
        // 3 s at 24 frames per second, half size: a handout loop, not a film.
        const int w = (o.width / 2) & ~1, h = (o.height / 2) & ~1, count = 72;
        const Orbit orbit = step.orbitCamera ? Orbit::Camera : Orbit::Light;
        encodeVideo(fs::path(png).replace_extension(".mp4"), w, h, 24, count, [&](int k) {
          return toRgb8(lessonRenderer.renderScene(turntableFrame(step.scene, orbit, k, count), w, h, o.maxLevel));
        });
      }
      std::fprintf(stderr, "[%2zu/%zu] %s  %.2f s  %s\n", ++done, total, png.string().c_str(),
                   std::chrono::duration<double>(Clock::now() - t0).count(), meshNotes.back().back().c_str());
    }
  }
  const std::string html = handoutHtml(lessons, o.language, videos, meshNotes);
  writeFileAtomically(fs::path(o.out) / "index.html", html);
  std::fprintf(stderr, "wrote %zu images and %s in %.1f s\n", total, (fs::path(o.out) / "index.html").string().c_str(),
               std::chrono::duration<double>(Clock::now() - start).count());
  return 0;
}

}  // namespace bumplab
