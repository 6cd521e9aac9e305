// What `bumplab bench` and `bumplab stability` share: images rendered the way references are
// made, frame timing, a disk cache of references, CSV tables, the tessellation level a view
// needs, and the chart script.
#pragma once
#include "renderer/gpu_timer.h"
#include "renderer/image_metrics.h"
#include "renderer/renderer.h"
#include "renderer/tessellation_level.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace bumplab {

// Renders at supersample x the size and box-filters down: references and error images alike.
FloatImage renderImage(Renderer& renderer, const Scene& scene, int width, int height, int supersample);
// The same into a target kept by the caller (supersample x the output size), for long runs.
FloatImage renderImage(Renderer& renderer, const Scene& scene, RenderTarget& samples, int supersample);
inline ImageView viewOf(const FloatImage& image) { return {image.width, image.height, 4, image.rgba.data()}; }

// Time per frame. On a real GPU the GL_TIME_ELAPSED query is the GPU's time; llvmpipe's query
// only sees the draw being queued (its rasteriser threads run after it), so calibrate() checks
// the query against glFinish wall time on a heavy frame (large, many layers: a real GPU needs a
// few milliseconds for it) and keeps the query only when it accounts for most of the wall time.
class FrameTimer {
 public:
  void calibrate(Renderer& renderer, const Scene& heavy, int width, int height);
  double frameMs(Renderer& renderer, const Scene& scene, RenderTarget& target);  // one frame
  std::string source() const { return useQuery_ ? "GL_TIME_ELAPSED timer query" : "glFinish wall time"; }
  std::string note() const { return note_; }  // why this source, with the calibration numbers
  void release() { timer_.reset(); }  // before its context goes; the next frame makes a new one

 private:
  bool useQuery_ = false;
  std::unique_ptr<GpuTimer> timer_;
  std::string note_;
};
double median(std::vector<double> values);  // NaN for none

// Reference images on disk, so a second run (or the stability sweeps after the bench) does not
// pay for them again. The key covers every scene field the displaced image depends on and the
// text of the shaders that draw it, so an edited shader renders afresh.
class ReferenceCache {
 public:
  explicit ReferenceCache(std::filesystem::path dir) : dir_(std::move(dir)) {}
  FloatImage get(Renderer& renderer, const Scene& reference, int width, int height, int supersample);
  int rendered() const { return rendered_; }
  int reused() const { return reused_; }

 private:
  std::filesystem::path dir_;
  int rendered_ = 0, reused_ = 0;
};

// A CSV table, written atomically. Fields are quoted only when they need it.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(std::vector<std::string> row);
  void write(const std::filesystem::path& file) const;
  std::size_t size() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};
std::string fixed(double value, int decimals);  // "nan" for NaN, "inf" for infinity

// The level a scene needs at this image size (what `render --level auto` draws): the chord rule
// for every method, the micropolygon rule for displaced (which alone goes past kMaxMeshLevel).
int autoLevel(Renderer& renderer, const Scene& scene, int width, int height);

// Runs tools/charts.py with the system python (Debian's matplotlib); false when it failed, with
// the reason printed.
bool runCharts(const std::vector<std::string>& arguments);

// Resident memory of this process now and at its peak, in MiB (Linux; 0 elsewhere).
double residentMiB();
double peakResidentMiB();
// Long runs allocate many large, short-lived buffers (read-backs, images); glibc would keep them
// in its heaps (its mmap threshold grows after each free), so the bench's memory would creep up
// by hundreds of MiB. This fixes the threshold at 1 MiB, and trims the heap on request.
void returnLargeBuffersToTheSystem();
void trimHeap();

// Writes text atomically (temporary file, then rename).
void writeText(const std::filesystem::path& file, const std::string& text);

}  // namespace bumplab
