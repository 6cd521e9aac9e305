#include "lessons/runner/lesson_render.h"

#include "lessons/runner/caption_text.h"

#include <algorithm>
#include <cmath>

namespace bumplab {

const std::string& stepCaption(const LessonStep& step, Language language) {
  return language == Language::Croatian && !step.captionHr.empty() ? step.captionHr : step.caption;
}

const std::string& lessonTitle(const Lesson& lesson, Language language) {
  return language == Language::Croatian && !lesson.titleHr.empty() ? lesson.titleHr : lesson.title;
}

std::string stepHeading(const Lesson& lesson, std::size_t index, Language language) {
  const char* word = language == Language::Croatian ? "korak" : "step";
  return lessonTitle(lesson, language) + " \u2014 " + word + " " + std::to_string(index + 1) + "/" +
         std::to_string(lesson.steps.size());
}

RenderTarget& LessonRenderer::target(int width, int height) {
  auto& t = targets_[{width, height}];
  if (!t) t = std::make_unique<RenderTarget>(width, height);
  return *t;
}

FloatImage LessonRenderer::renderScene(Scene scene, int width, int height, int maxLevel, int supersample) {
  supersample = std::max(1, supersample);
  const bool chosen = scene.level == kAutoLevel;
  scene.level = renderer_.levelFor(scene, width * supersample, height * supersample);
  if (maxLevel > 0) scene.level = std::min(scene.level, maxLevel);
  levelsDrawn_.push_back({scene.level, chosen});
  if (scene.overlays.probe) {
    // Lesson probes are pixels of the 1280x720 lesson frame; the renderer wants this render's.
    const glm::vec2 p = glm::vec2(*scene.overlays.probe) + 0.5f;
    scene.overlays.probe = glm::ivec2(
        std::clamp(int(p.x * float(width * supersample) / float(kLessonFrameWidth)), 0, width * supersample - 1),
        std::clamp(int(p.y * float(height * supersample) / float(kLessonFrameHeight)), 0, height * supersample - 1));
  }
  RenderTarget& t = target(width * supersample, height * supersample);
  renderer_.draw(scene, t);
  return downsample(t.read(), supersample);
}

namespace {

// Pixels across the divider between two pictures: thin, but visible on a projector.
int dividerWidth(int height) { return std::max(1, height / 360); }

void copyColumns(const FloatImage& from, int fromX, FloatImage& to, int toX, int columns) {
  for (int y = 0; y < to.height; ++y)
    std::copy_n(&from.rgba[(std::size_t(y) * std::size_t(from.width) + std::size_t(fromX)) * 4],
                std::size_t(columns) * 4,
                &to.rgba[(std::size_t(y) * std::size_t(to.width) + std::size_t(toX)) * 4]);
}

}  // namespace

void drawDivider(FloatImage& image, int x, int bottom) {
  const int w = dividerWidth(image.height);
  shadeRect(image, x - w / 2, 0, x - w / 2 + w, bottom, glm::vec3(0.92f), 1.0f);
}

int wipeColumn(int width, float position) { return std::clamp(int(std::lround(position * float(width))), 0, width); }

// Over each picture, what it shows: "frame orthonormal" | "frame general".
static void drawComparisonLabels(FloatImage& image, const LessonStep& step, Language language, int seam) {
  const bool hr = language == Language::Croatian;
  const std::string& a = hr ? step.labelAHr : step.labelA;
  const std::string& b = hr ? step.labelBHr : step.labelB;
  const float s = textScale(image.height);
  const float y = 5.0f * s;
  switch (step.mode) {
    case CompareMode::Split:
      drawLabel(image, 0.5f * float(seam), y, a, true);
      drawLabel(image, 0.5f * float(seam + image.width), y, b, true);
      break;
    case CompareMode::Wipe:
      drawLabel(image, float(seam) - 10.0f * s - textWidth(toAscii(a)) * s, y, a);
      drawLabel(image, float(seam) + 10.0f * s, y, b);
      break;
    case CompareMode::Difference:
      drawLabel(image, 0.5f * float(image.width), y, "|A \u2212 B| \u00d7 4,  A: " + a + ",  B: " + b, true);
      break;
  }
}

FloatImage composeSideBySide(const FloatImage& a, const FloatImage& b, int width) {
  FloatImage out{width, a.height, {}};
  out.rgba.assign(std::size_t(width) * std::size_t(a.height) * 4, 0.0f);
  const int left = std::min(a.width, width);
  copyColumns(a, 0, out, 0, left);
  copyColumns(b, 0, out, left, std::min(b.width, width - left));
  return out;
}

FloatImage composeWipe(const FloatImage& a, const FloatImage& b, float position) {
  FloatImage out = a;
  const int edge = wipeColumn(a.width, position);
  copyColumns(b, edge, out, edge, a.width - edge);
  return out;
}

FloatImage composeDifference(const FloatImage& a, const FloatImage& b, float gain) {
  FloatImage out = a;
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) out.rgba[i + c] = std::abs(a.rgba[i + c] - b.rgba[i + c]) * gain;
    out.rgba[i + 3] = std::max(a.rgba[i + 3], b.rgba[i + 3]);
  }
  return out;
}

const FloatImage& LessonRenderer::fittedPicture(const std::string& file, int width, int height, int areaHeight,
                                                glm::vec3 background) {
  const auto key = std::make_tuple(file, width, height, areaHeight, background);
  if (key == fittedKey_ && !fitted_.rgba.empty()) return fitted_;
  auto it = pictures_.find(file);
  if (it == pictures_.end()) it = pictures_.emplace(file, loadPng(file, 4096)).first;
  fitted_ = fitPicture(it->second, width, height, areaHeight, background);
  fittedKey_ = key;
  return fitted_;
}

FloatImage fitPicture(const Image& picture, int width, int height, int areaHeight, glm::vec3 background) {
  FloatImage out{width, height, {}};
  out.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    out.rgba[i] = background.r;
    out.rgba[i + 1] = background.g;
    out.rgba[i + 2] = background.b;
    out.rgba[i + 3] = 1.0f;
  }
  const float margin = 0.02f * float(height);
  const float scale = std::min((float(width) - 2 * margin) / float(picture.width),
                               (float(areaHeight) - 2 * margin) / float(picture.height));
  if (scale <= 0.0f) return out;
  const int w = std::max(1, int(float(picture.width) * scale)), h = std::max(1, int(float(picture.height) * scale));
  const int x0 = (width - w) / 2, y0 = std::max(0, (areaHeight - h) / 2);
  // Each output pixel averages the source pixels under it (a box filter: charts have thin lines
  // and small text, which point sampling would break up).
  auto channel = [&](int x, int y, int c) {
    if (picture.channels <= 2) return picture.at(x, y, 0);
    return picture.at(x, y, c);
  };
  for (int y = 0; y < h && y0 + y < height; ++y) {
    const int sy0 = int(float(y) / scale), sy1 = std::max(sy0 + 1, std::min(picture.height, int(float(y + 1) / scale)));
    for (int x = 0; x < w && x0 + x < width; ++x) {
      const int sx0 = int(float(x) / scale), sx1 = std::max(sx0 + 1, std::min(picture.width, int(float(x + 1) / scale)));
      glm::vec3 sum(0.0f);
      for (int sy = sy0; sy < sy1; ++sy)
        for (int sx = sx0; sx < sx1; ++sx) sum += glm::vec3(channel(sx, sy, 0), channel(sx, sy, 1), channel(sx, sy, 2));
      sum /= float((sy1 - sy0) * (sx1 - sx0));
      float* p = &out.rgba[(std::size_t(y0 + y) * std::size_t(width) + std::size_t(x0 + x)) * 4];
      p[0] = sum.r;
      p[1] = sum.g;
      p[2] = sum.b;
    }
  }
  return out;
}

FloatImage LessonRenderer::renderStep(const LessonStep& step, const std::string& heading,
                                      const StepRenderOptions& o) {
  levelsDrawn_.clear();
  FloatImage image;
  int seam = -1;  // the column between the two pictures of a split or wipe
  if (!step.picture.empty()) {
    // Fitted above the caption band, which is measured by drawing it on a scratch frame.
    int areaHeight = o.height;
    if (o.ui) {
      FloatImage scratch{o.width, o.height, std::vector<float>(std::size_t(o.width) * std::size_t(o.height) * 4, 0.0f)};
      areaHeight = drawCaptionBand(scratch, heading, stepCaption(step, o.language));
    }
    image = fittedPicture(step.picture, o.width, o.height, areaHeight, step.scene.background);
  } else if (!step.compare) {
    image = renderScene(step.scene, o.width, o.height, o.maxLevel, o.supersample);
  } else if (step.mode == CompareMode::Split) {
    // Each side is a whole view at half the width, so both teapots are seen entire.
    const int half = (o.width + 1) / 2;
    FloatImage a = renderScene(step.scene, half, o.height, o.maxLevel, o.supersample);
    FloatImage b = renderScene(*step.compare, half, o.height, o.maxLevel, o.supersample);
    image = composeSideBySide(a, b, o.width);
    seam = half;
  } else {
    FloatImage a = renderScene(step.scene, o.width, o.height, o.maxLevel, o.supersample);
    FloatImage b = renderScene(*step.compare, o.width, o.height, o.maxLevel, o.supersample);
    if (step.mode == CompareMode::Wipe) {
      image = composeWipe(a, b, step.wipe);
      seam = wipeColumn(o.width, step.wipe);
    } else {
      image = composeDifference(a, b);
    }
  }
  if (!o.ui) {
    if (seam > 0 && seam < o.width) drawDivider(image, seam, o.height);
    return image;
  }
  // The band first, so the divider stops where it starts and never runs through the text.
  const int bandTop = drawCaptionBand(image, heading, stepCaption(step, o.language));
  if (seam > 0 && seam < o.width) drawDivider(image, seam, bandTop);
  if (step.compare) drawComparisonLabels(image, step, o.language, seam);
  return image;
}

FloatImage LessonRenderer::renderStep(const Lesson& lesson, std::size_t index, const StepRenderOptions& o) {
  return renderStep(lesson.steps.at(index), stepHeading(lesson, index, o.language), o);
}

}  // namespace bumplab
