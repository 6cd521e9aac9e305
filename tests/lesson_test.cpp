// Lessons: every shipped lesson parses and every step renders finite; a broken lesson file is
// reported with its file, line and key and crashes nothing; the tour writes one PNG per step
// and a handout; the CPU composition and caption text do what they say.
#include "lessons/runner/caption_text.h"
#include "lessons/runner/lesson.h"
#include "lessons/runner/lesson_render.h"
#include "lessons/runner/tour_command.h"
#include "renderer/renderer.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>

namespace bumplab {
namespace {

namespace fs = std::filesystem;

fs::path shippedDir() { return test::sourceDir() / "lessons"; }

std::vector<Lesson> shippedLessons() {
  std::vector<Lesson> lessons;
  for (const fs::path& f : lessonFiles(shippedDir())) lessons.push_back(loadLesson(f));
  return lessons;
}

std::size_t countLines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

// --- the shipped set ---

TEST(Lessons, ShippedSetParsesInTheSourcesOrder) {
  const std::vector<fs::path> files = lessonFiles(shippedDir());
  ASSERT_GE(files.size(), 11u);
  for (std::size_t i = 0; i < files.size(); ++i) {
    char prefix[8];
    std::snprintf(prefix, sizeof prefix, "%02zu-", i + 1);
    EXPECT_EQ(files[i].filename().string().rfind(prefix, 0), 0u) << files[i] << " should start with " << prefix;
    Lesson lesson;
    ASSERT_NO_THROW(lesson = loadLesson(files[i])) << files[i];
    EXPECT_FALSE(lesson.title.empty()) << files[i];
    EXPECT_GE(lesson.steps.size(), 3u) << files[i];
  }
}

TEST(Lessons, EveryStepHasCaptionsInBothLanguages) {
  std::string missing;  // the steps that would fall back to English, listed for the author
  for (const Lesson& lesson : shippedLessons()) {
    if (lesson.titleHr.empty()) missing += lesson.name() + ": title_hr\n";
    for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
      const LessonStep& s = lesson.steps[i];
      if (s.caption.empty()) missing += stepImageName(lesson, i) + ": caption\n";
      if (s.captionHr.empty()) missing += stepImageName(lesson, i) + ": caption_hr (falls back to English)\n";
      EXPECT_LE(countLines(s.caption), 4u) << stepImageName(lesson, i) << ": keep captions to a few lines";
    }
  }
  EXPECT_EQ(missing, "");
}

TEST(Lessons, TheSetCoversEveryMethodViewAndMapSet) {
  std::set<std::string> methods, views, maps;
  for (const Lesson& lesson : shippedLessons())
    for (const LessonStep& s : lesson.steps)
      for (const Scene* scene : {&s.scene, s.compare ? &*s.compare : nullptr}) {
        if (!scene) continue;
        methods.insert(std::string(methodKey(scene->method)));
        if (usesMaps(scene->method)) {
          views.insert(std::string(debugViewKey(scene->bumps.view)));
          maps.insert(scene->bumps.maps);
        }
      }
  for (const char* m : {"flat", "gouraud", "phong", "normal", "parallax", "offset-limited", "steep", "pom", "relief", "displaced"})
    EXPECT_TRUE(methods.count(m)) << m;
  for (const char* v : {"shaded", "light-tangent", "map-normal", "n-dot-l", "parallax-offset", "layers"})
    EXPECT_TRUE(views.count(v)) << v;
  for (const char* m : {"bricks", "stones", "dent", "bump"}) EXPECT_TRUE(maps.count(m)) << m;
}

TEST(Lessons, EveryStepRendersWithoutNanOrInf) {
  test::headlessContext();
  Renderer renderer(test::sourceDir());
  LessonRenderer lessonRenderer(renderer);
  StepRenderOptions options;
  options.width = 160;
  options.height = 90;
  options.maxLevel = 12;  // the geometry is not what this test is about; keep it fast
  for (const Lesson& lesson : shippedLessons())
    for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
      options.language = i % 2 ? Language::Croatian : Language::English;
      FloatImage image = lessonRenderer.renderStep(lesson, i, options);
      ASSERT_EQ(image.width, 160);
      ASSERT_EQ(image.height, 90);
      ImageStats s = measure(image);
      EXPECT_EQ(s.nanCount, 0) << stepImageName(lesson, i);
      EXPECT_EQ(s.infCount, 0) << stepImageName(lesson, i);
      EXPECT_GT(s.coverage, 0.02) << stepImageName(lesson, i) << ": the surface should be in view";
    }
}

// --- the format ---

TEST(Lessons, StepsChangeOnlyWhatTheyNameAndComparisonsAreRelative) {
  Lesson l = parseLesson(R"(
title = "t"
[[step]]
method = "gouraud"
level = 5
terms = ["ambient", "diffuse"]
camera = [10, 20, 9]
caption = "first"
[[step]]
shininess = 12
compare = { method = "phong", frame = "orthonormal" }
compare_mode = "wipe"
wipe = 0.25
[[step]]
terms = "none"
probe = [640, 360]
)", "mem/t.toml");
  ASSERT_EQ(l.steps.size(), 3u);
  const Scene& a = l.steps[0].scene;
  EXPECT_EQ(a.method, Method::Gouraud);
  EXPECT_EQ(a.level, 5);
  EXPECT_FALSE(a.terms.specular);
  EXPECT_FLOAT_EQ(a.camera.distance, 9.0f);
  EXPECT_EQ(l.steps[0].line, 3);

  const LessonStep& b = l.steps[1];
  EXPECT_EQ(b.scene.method, Method::Gouraud);  // carried over
  EXPECT_EQ(b.scene.level, 5);
  EXPECT_FLOAT_EQ(b.scene.material.shininess, 12.0f);
  EXPECT_EQ(b.caption, "");  // captions belong to their step
  ASSERT_TRUE(b.compare);
  EXPECT_EQ(b.compare->method, Method::Phong);
  EXPECT_EQ(b.compare->bumps.frame, TbnFrame::Orthonormal);
  EXPECT_FLOAT_EQ(b.compare->material.shininess, 12.0f);  // relative to the step
  EXPECT_EQ(b.mode, CompareMode::Wipe);
  EXPECT_FLOAT_EQ(b.wipe, 0.25f);
  EXPECT_EQ(b.labelA, "gouraud, general inverse TBN");
  EXPECT_EQ(b.labelB, "phong, orthonormal inverse TBN");

  const LessonStep& c = l.steps[2];
  EXPECT_FALSE(c.compare);  // comparisons belong to their step
  EXPECT_FALSE(c.scene.terms.ambient || c.scene.terms.diffuse || c.scene.terms.specular);
  ASSERT_TRUE(c.scene.overlays.probe);
  EXPECT_EQ(*c.scene.overlays.probe, glm::ivec2(640, 360));
}

TEST(Lessons, MapFilesResolveInsideTheLessonsFolder) {
  fs::path dir = test::scratchDir("lesson-maps");
  fs::create_directories(dir / "maps");
  fs::copy_file(test::sourceDir() / "media/maps/bump_normal.png", dir / "maps/n.png");
  fs::copy_file(test::sourceDir() / "media/maps/bump_depth.png", dir / "maps/d.png");
  test::writeFile(dir / "l.toml", "title = \"t\"\n[[step]]\nmethod = \"normal\"\nnormal_map = \"maps/n.png\"\n"
                            "depth_map = \"./maps/../maps/d.png\"\n[[step]]\nmaps = \"dent\"\n");
  Lesson l = loadLesson(dir / "l.toml");
  EXPECT_EQ(fs::path(l.steps[0].scene.bumps.normalMapFile), fs::weakly_canonical(dir / "maps/n.png"));
  EXPECT_TRUE(l.steps[1].scene.bumps.normalMapFile.empty());  // a shipped set replaces them
  EXPECT_EQ(l.steps[1].scene.bumps.maps, "dent");
}

struct Malformed {
  const char* name;
  std::string text;
  int line;
  const char* key;      // nullptr where no key is involved
  const char* mention;  // a part of the reason
};

// Made at run time, not committed: a lesson of exactly 10 MiB whose third line is not TOML.
std::string tenMegabyteLesson() {
  std::string text = "title = \"ten megabytes\"\n[[step]]\nmethod = \"phong\n";
  text.resize(std::size_t(10) << 20, 'x');
  text.back() = '\n';
  return text;
}

std::vector<Malformed> malformedCases() {
  const std::string head = "title = \"broken\"\n[[step]]\n";  // lines 1-2
  return {
      {"bad-toml", head + "method = \"phong\nlevel = 3\n", 3, "method", "not valid TOML"},
      {"unknown-key", head + "method = \"phong\"\ncolour = [1, 0, 0]\n", 4, "colour", "known: method, model"},
      {"wrong-type", head + "level = \"high\"\n", 3, "level", "expected a whole number or \"auto\", got \"high\""},
      {"wrong-type-array", head + "camera = 30\n", 3, "camera", "expected [azimuth, elevation]"},
      {"unknown-method", head + "method = \"wood\"\n", 3, "method", "unknown method 'wood' (use flat|gouraud|phong"},
      {"missing-map", head + "maps = \"marble\"\n", 3, "maps", "unknown map set 'marble' (use bricks|stones"},
      {"negative-shininess", head + "shininess = -3\n", 3, "shininess", "-3 is out of range (use 0..10000)"},
      {"huge-depth", head + "depth_scale = 1e9\n", 3, "depth_scale", "out of range"},
      {"level-zero", head + "level = 0\n", 3, "level", "0 is out of range (use 1..1024)"},
      {"elevation", head + "camera = [0, 95]\n", 3, "camera", "95 is out of range"},
      {"nan", head + "light = [1, nan, 2]\n", 3, "light", "finite"},
      {"unknown-term", head + "terms = [\"ambient\", \"shiny\"]\n", 3, "terms", "unknown term 'shiny'"},
      {"layers-order", head + "layers = [16, 4]\n", 3, "layers", "below min"},
      {"path-escapes", head + "normal_map = \"../../etc/passwd\"\ndepth_map = \"d.png\"\n", 3, "normal_map", "leaves the lesson's folder"},
      {"path-absolute", head + "depth_map = \"/etc/passwd\"\n", 3, "depth_map", "relative to the lesson's folder"},
      {"map-file-missing", head + "normal_map = \"nowhere.png\"\n", 3, "normal_map", "not found"},
      {"map-pair", head + "caption = \"x\"\n[[step]]\nmethod = \"normal\"\nnormal_map = \"l.toml\"\n", 6, "depth_map", "needs depth_map"},
      {"compare-type", head + "compare = \"gouraud\"\n", 3, "compare", "expected a table"},
      {"compare-key", head + "compare = { colour = 1 }\n", 3, "colour", "unknown key in compare"},
      {"compare-mode", head + "compare = { level = 2 }\ncompare_mode = \"blend\"\n", 4, "compare_mode", "unknown compare mode 'blend'"},
      {"mode-alone", head + "compare_mode = \"split\"\n", 3, "compare_mode", "only means something with a compare"},
      {"second-step", head + "level = 4\n[[step]]\nview = \"xray\"\n", 5, "view", "unknown view 'xray'"},
      {"scene-key-on-top", "title = \"t\"\nmethod = \"phong\"\n[[step]]\n", 2, "method", "go in a [[step]]"},
      {"no-title", "[[step]]\nmethod = \"phong\"\n", 1, "title", "needs a title"},
      {"empty", "title = \"nothing here\"\n", 1, "step", "no steps"},
      {"empty-array", "title = \"t\"\nstep = []\n", 2, "step", "expected [[step]] tables"},
      {"too-big", "title = \"t\"\n# " + std::string(kMaxLessonFileBytes, 'x') + "\n", 1, nullptr, "over the 1 MiB"},
      // 10 MiB exactly, broken TOML from its third line: refused from its size, never parsed.
      {"ten-mb", tenMegabyteLesson(), 1, nullptr, "file is 10485760 bytes, over the 1 MiB a lesson may have"},
  };
}

TEST(Lessons, MalformedFilesNameFileLineAndKey) {
  const fs::path dir = test::scratchDir("lesson-malformed");
  test::writeFile(dir / "l.toml", "not a map, but a file that exists\n");
  for (const Malformed& m : malformedCases()) {
    const fs::path file = dir / (std::string(m.name) + ".toml");
    test::writeFile(file, m.text);
    try {
      loadLesson(file);
      ADD_FAILURE() << m.name << ": no error";
    } catch (const LessonError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(file.string() + ":" + std::to_string(m.line) + ": ", 0), 0u) << m.name << ": " << what;
      if (m.key) EXPECT_NE(what.find("key '" + std::string(m.key) + "'"), std::string::npos) << m.name << ": " << what;
      EXPECT_NE(what.find(m.mention), std::string::npos) << m.name << ": " << what;
      EXPECT_EQ(e.line(), m.line) << m.name;
      EXPECT_EQ(what.find('\n'), std::string::npos) << m.name << ": one line";
    }
  }
  fs::remove_all(dir);  // the 1 MiB and 10 MiB files
}

TEST(Lessons, AMissingFileIsNamed) {
  const fs::path file = test::scratchDir("lesson-missing") / "nowhere.toml";
  try {
    loadLesson(file);
    ADD_FAILURE() << "no error";
  } catch (const LessonError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": no such lesson file");
  }
}

TEST(Lessons, BrokenLessonsFailCleanlyOnTheCommandLine) {
  const fs::path dir = test::scratchDir("lesson-cli");
  const fs::path out = dir / "out.png";
  for (const Malformed& m : malformedCases()) {
    if (std::string(m.name) == "too-big" || std::string(m.name) == "map-pair") continue;  // covered above
    const fs::path file = dir / (std::string(m.name) + ".toml");
    test::writeFile(file, m.text);
    test::CommandResult r = test::runBumplab("render --lesson " + file.string() + " --size 64x36 --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << m.name << ": " << r.output;  // an error, not a crash (a signal gives -1)
    EXPECT_NE(r.output.find(file.string() + ":" + std::to_string(m.line) + ":"), std::string::npos) << m.name << ": " << r.output;
    EXPECT_EQ(countLines(r.output), 1u) << m.name << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST(Lessons, StepOutOfRangeNamesTheLessonAndItsSteps) {
  const fs::path lesson = shippedDir() / "01-phong-terms.toml";
  const std::size_t steps = loadLesson(lesson).steps.size();
  test::CommandResult r = test::runBumplab("render --lesson " + lesson.string() + " --step 99 --out /tmp/never.png");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find(lesson.string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'step'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--step 99 is out of range: the lesson has " + std::to_string(steps) + " steps"), std::string::npos)
      << r.output;
  r = test::runBumplab("render --lesson " + lesson.string() + " --step 0 --out /tmp/never.png");
  EXPECT_EQ(r.exitCode, 2) << r.output;  // rejected by the option's own check
  r = test::runBumplab("render --step 2 --out /tmp/never.png");
  EXPECT_EQ(r.exitCode, 2) << r.output;  // --step needs --lesson
  EXPECT_NE(r.output.find("--lesson"), std::string::npos) << r.output;
}

TEST(Lessons, RenderLessonStepTakesCommandLineOverrides) {
  const fs::path dir = test::scratchDir("lesson-render");
  test::writeFile(dir / "l.toml", "title = \"t\"\n[[step]]\nmethod = \"gouraud\"\nlevel = 5\ncaption = \"c\"\n"
                            "[[step]]\ncompare = { terms = [\"ambient\"] }\n");
  test::CommandResult r = test::runBumplab("render --lesson " + (dir / "l.toml").string() +
                                           " --step 2 --method flat --size 128x72 --no-ui --stats --out " +
                                           (dir / "a.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"method\": \"flat\""), std::string::npos) << r.output;  // the option wins
  EXPECT_NE(r.output.find("\"level\": 5"), std::string::npos) << r.output;          // the lesson's
  EXPECT_NE(r.output.find("\"nan\": 0"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "a.png"));
}

// --- the tour ---

TEST(Tour, WritesOnePngPerStepAndAHandout) {
  const fs::path lessons = test::scratchDir("tour-lessons"), out = test::scratchDir("tour-out") / "new";
  // Two short lessons of the shipped set and one made here, with HTML to escape.
  for (const char* name : {"01-phong-terms.toml", "04-reading-normal-maps.toml"})
    fs::copy_file(shippedDir() / name, lessons / name);
  test::writeFile(lessons / "99-escape.toml", "title = \"A <b>bold</b> & 'quoted' lesson\"\n[[step]]\n"
                                        "caption = \"I = Iₐ·kₐ <script>\"\ncaption_hr = \"čćšžđ\"\n");
  test::CommandResult r = test::runBumplab("tour --out " + out.string() + " --lessons " + lessons.string() +
                                           " --size 160x90");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::size_t steps = 0;
  for (const fs::path& f : lessonFiles(lessons)) {
    Lesson l = loadLesson(f);
    for (std::size_t i = 0; i < l.steps.size(); ++i, ++steps)
      EXPECT_TRUE(fs::exists(out / stepImageName(l, i))) << stepImageName(l, i);
  }
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(out)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, steps);
  EXPECT_NE(r.output.find("[" + std::to_string(steps) + "/" + std::to_string(steps) + "]"), std::string::npos) << r.output;

  std::ifstream in(out / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
  EXPECT_NE(html.find("A &lt;b&gt;bold&lt;/b&gt; &amp; &#39;quoted&#39; lesson"), std::string::npos);
  EXPECT_NE(html.find("I = Iₐ·kₐ &lt;script&gt;"), std::string::npos);  // the real Unicode
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("src=\"01-phong-terms-01.png\""), std::string::npos);
  // In order: lesson 1's steps before lesson 4's.
  EXPECT_LT(html.find("01-phong-terms-07.png"), html.find("04-reading-normal-maps-01.png"));
}

TEST(Tour, CroatianHandoutAndABrokenLessonStopsItBeforeAnyOutput) {
  const fs::path lessons = test::scratchDir("tour-hr"), out = test::scratchDir("tour-hr-out") / "o";
  test::writeFile(lessons / "01-a.toml", "title = \"Light\"\ntitle_hr = \"Svjetlo\"\n[[step]]\ncaption = \"en\"\ncaption_hr = \"hr\"\n");
  test::CommandResult r = test::runBumplab("tour --out " + out.string() + " --lessons " + lessons.string() +
                                           " --size 96x54 --lang hr");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(out / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("lang=\"hr\""), std::string::npos);
  EXPECT_NE(html.find("Svjetlo"), std::string::npos);
  EXPECT_NE(html.find("Korak 1.</span> hr"), std::string::npos);

  const fs::path out2 = test::scratchDir("tour-broken") / "o";
  test::writeFile(lessons / "02-b.toml", "title = \"b\"\n[[step]]\nmethod = \"wood\"\n");
  r = test::runBumplab("tour --out " + out2.string() + " --lessons " + lessons.string() + " --size 96x54");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("02-b.toml:3: key 'method'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out2));
}

// --- composition and text, on the CPU ---

FloatImage solid(int w, int h, float value, float alpha = 1.0f) {
  FloatImage image{w, h, {}};
  for (int i = 0; i < w * h; ++i) image.rgba.insert(image.rgba.end(), {value, value, value, alpha});
  return image;
}

TEST(Composition, SideBySideWipeAndDifference) {
  FloatImage a = solid(5, 4, 0.25f), b = solid(5, 4, 0.75f, 0.0f);
  FloatImage split = composeSideBySide(a, b, 9);
  ASSERT_EQ(split.width, 9);
  EXPECT_FLOAT_EQ(split.pixel(4, 2)[0], 0.25f);
  EXPECT_FLOAT_EQ(split.pixel(5, 2)[0], 0.75f);  // b starts at a's width, cropped to 9
  EXPECT_FLOAT_EQ(split.pixel(8, 2)[0], 0.75f);

  FloatImage wiped = composeWipe(a, b, 0.4f);
  EXPECT_EQ(wipeColumn(5, 0.4f), 2);
  EXPECT_FLOAT_EQ(wiped.pixel(1, 0)[0], 0.25f);
  EXPECT_FLOAT_EQ(wiped.pixel(2, 0)[0], 0.75f);

  FloatImage diff = composeDifference(a, b);
  EXPECT_FLOAT_EQ(diff.pixel(3, 3)[0], 2.0f);  // |0.25 - 0.75| x 4, clamped only when written
  EXPECT_FLOAT_EQ(diff.pixel(3, 3)[3], 1.0f);  // covered where either is

  drawDivider(split, 5, 2);
  EXPECT_GT(split.pixel(5, 0)[0], 0.9f);
  EXPECT_FLOAT_EQ(split.pixel(5, 3)[0], 0.75f);  // stops at `bottom`
}

TEST(CaptionText, TransliteratesWhatTheFontCannotDraw) {
  EXPECT_EQ(toAscii("I = Iₐ·kₐ + Iᵢ·(k_d·(L·N) + k_s·(R·V)ⁿ)"), "I = I_a.k_a + I_i.(k_d.(L.N) + k_s.(R.V)^n)");
  EXPECT_EQ(toAscii("cos θ, Ω, 0.985²⁰⁰, M⁻¹, 2×, a − b, ≤ ≥ → ÷"), "cos theta, Omega, 0.985^200, M^-1, 2x, a - b, <= >= -> /");
  EXPECT_EQ(toAscii("preslikavanje paralakse, čćšžđ ČĆŠŽĐ"), "preslikavanje paralakse, ccszdj CCSZDj");
  EXPECT_EQ(toAscii("tab\there\nline"), "tab here\nline");
  EXPECT_EQ(toAscii("\xff bad \xe2\x82"), "? bad ??");  // malformed UTF-8 never reaches the font
  EXPECT_EQ(toAscii("\x01\x7f"), "");
}

TEST(CaptionText, WrapsToTheWidth) {
  const std::string text = "one two three four five six seven";
  const float width = textWidth("one two three");
  for (const std::string& line : wrapText(text, width)) EXPECT_LE(textWidth(line), width) << line;
  EXPECT_EQ(wrapText("a\n\nb", 1000.0f), (std::vector<std::string>{"a", "", "b"}));
}

TEST(CaptionText, BandDarkensTheBottomAndDrawsLightText) {
  FloatImage image = solid(640, 360, 0.5f);
  const int top = drawCaptionBand(image, "Lesson \u2014 step 1/3", "A caption that is long enough to wrap onto a second line of the band.");
  EXPECT_GT(top, 180);  // at most half the picture
  EXPECT_LT(top, 340);
  EXPECT_FLOAT_EQ(image.pixel(320, 40)[0], 0.5f);  // above the band: untouched
  float darkest = 1.0f, brightest = 0.0f;
  for (int y = top + 2; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      darkest = std::min(darkest, image.pixel(x, y)[0]);
      brightest = std::max(brightest, image.pixel(x, y)[0]);
    }
  EXPECT_LT(darkest, 0.2f);
  EXPECT_GT(brightest, 0.8f);
}

TEST(Handout, EscapesEveryText) {
  EXPECT_EQ(htmlEscape("<a href=\"x\">&'</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
}

}  // namespace
}  // namespace bumplab
