#include "lessons/runner/measure_support.h"

#include "renderer/data_dir.h"
#include "renderer/image.h"
#include "renderer/mesh.h"
#include "renderer/teapot.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <malloc.h>
#include <sstream>

namespace bumplab {

FloatImage renderImage(Renderer& renderer, const Scene& scene, int width, int height, int supersample) {
  RenderTarget target(width * supersample, height * supersample);
  return renderImage(renderer, scene, target, supersample);
}

FloatImage renderImage(Renderer& renderer, const Scene& scene, RenderTarget& samples, int supersample) {
  renderer.draw(scene, samples);
  return downsample(samples.read(), supersample);
}

// --- timing ---

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

double medianOf(Renderer& renderer, const Scene& scene, RenderTarget& target, GpuTimer& timer, int frames) {
  renderer.draw(scene, target);  // warm-up: compiles the program, builds the mesh, uploads maps
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    timer.begin();
    renderer.draw(scene, target);
    ms.push_back(timer.endMs());
  }
  return median(ms);
}

}  // namespace

void FrameTimer::calibrate(Renderer& renderer, const Scene& heavy, int width, int height) {
  RenderTarget target(width, height);
  GpuTimer query(true), wall(false);
  if (query.source() != TimerSource::Query) {
    note_ = "the driver has no GL_TIME_ELAPSED counter bits";
    return;
  }
  const double q = medianOf(renderer, heavy, target, query, 3);
  const double w = medianOf(renderer, heavy, target, wall, 3);
  char text[256];
  std::snprintf(text, sizeof text, "calibration frame (%s, %dx%d): timer query %.2f ms, glFinish wall %.2f ms",
                std::string(methodKey(heavy.method)).c_str(), width, height, q, w);
  note_ = text;
  // A real GPU's query is the GPU's own time, a little under the wall time; llvmpipe's counts
  // only the queueing of the draw, a small fraction of it.
  useQuery_ = q >= 0.6 * w;
  if (!useQuery_) note_ += ": the query misses most of the frame here, so wall time is used";
}

double FrameTimer::frameMs(Renderer& renderer, const Scene& scene, RenderTarget& target) {
  if (!timer_) timer_ = std::make_unique<GpuTimer>(useQuery_);
  timer_->begin();
  renderer.draw(scene, target);
  return timer_->endMs();
}

// --- reference cache ---

namespace {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Everything the reference pixels depend on besides the scene: the displaced method's shaders
// (and what they include), the teapot, the maps. Editing another method's shader keeps the cache.
std::uint64_t inputsHash() {
  static const std::uint64_t hash = [] {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (const char* shader : {"displaced.vert", "displaced.frag", "bezier_patch.glsl", "bump_lighting.glsl",
                               "phong_model.glsl"})
      files.push_back(dataDir() / "shaders" / shader);
    for (const auto& e : fs::directory_iterator(dataDir() / "media" / "maps"))
      if (e.is_regular_file()) files.push_back(e.path());
    files.push_back(dataDir() / "media" / "utah-teapot.txt");
    std::sort(files.begin(), files.end());
    std::uint64_t h = fnv1a("bumplab-reference-v1");
    for (const fs::path& f : files) h = fnv1a(fileText(f), fnv1a(f.filename().string(), h));
    return h;
  }();
  return hash;
}

std::string sceneKey(const Scene& s, int width, int height, int supersample) {
  std::ostringstream k;
  k.precision(9);
  auto v3 = [&](glm::vec3 v) { k << v.x << ',' << v.y << ',' << v.z << ';'; };
  const BumpSettings& b = s.bumps;
  k << methodKey(s.method) << ';' << modelKey(s.model) << ';' << s.level << ';' << s.terms.ambient
    << s.terms.diffuse << s.terms.specular << ';';
  k << s.camera.azimuthDeg << ',' << s.camera.elevationDeg << ',' << s.camera.distance << ','
    << s.camera.fovYDeg << ';';
  v3(s.camera.target);
  v3(s.light.position);
  v3(s.light.Ii);
  v3(s.light.Ia);
  k << int(s.light.attenuation) << ',' << s.light.referenceDistance << ';';
  v3(s.material.ka);
  v3(s.material.kd);
  k << s.material.ks << ',' << s.material.shininess << ';';
  v3(s.background);
  k << b.maps << ';' << b.normalMapFile << ';' << b.depthMapFile << ';' << b.greenDown << ';'
    << b.mapStrength << ';' << b.tiles << ';' << b.depthScale << ';' << b.bumpSpecular << ';';
  k << width << 'x' << height << 'x' << supersample;
  return k.str();
}

}  // namespace

FloatImage ReferenceCache::get(Renderer& renderer, const Scene& reference, int width, int height,
                               int supersample) {
  const std::string key = sceneKey(reference, width, height, supersample);
  char name[64];
  std::snprintf(name, sizeof name, "ref-%016llx.f32",
                static_cast<unsigned long long>(fnv1a(key, inputsHash())));
  const std::filesystem::path file = dir_ / name;
  const std::string header = "bumplab-f32 " + std::to_string(width) + " " + std::to_string(height) + "\n";
  const size_t bytes = size_t(width) * size_t(height) * 4 * sizeof(float);
  if (std::string text = fileText(file); text.size() == header.size() + bytes && text.starts_with(header)) {
    FloatImage image{width, height, std::vector<float>(size_t(width) * size_t(height) * 4)};
    std::memcpy(image.rgba.data(), text.data() + header.size(), bytes);
    ++reused_;
    return image;
  }
  FloatImage image = renderImage(renderer, reference, width, height, supersample);
  std::filesystem::create_directories(dir_);
  std::string text = header;
  text.append(reinterpret_cast<const char*>(image.rgba.data()), bytes);
  writeFileAtomically(file, text);
  ++rendered_;
  return image;
}

// --- CSV ---

namespace {

std::string csvField(const std::string& f) {
  if (f.find_first_of(",\"\n") == std::string::npos) return f;
  std::string q = "\"";
  for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csvField(fields[i]);
  return line + "\n";
}

}  // namespace

void CsvTable::add(std::vector<std::string> row) {
  if (row.size() != header_.size())
    throw std::logic_error("CSV row has " + std::to_string(row.size()) + " fields, the header " +
                           std::to_string(header_.size()));
  rows_.push_back(std::move(row));
}

void CsvTable::write(const std::filesystem::path& file) const {
  std::string text = csvLine(header_);
  for (const auto& row : rows_) text += csvLine(row);
  writeText(file, text);
}

std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  writeFileAtomically(file, text);
}

// --- the level a view needs ---

int autoLevel(Renderer& renderer, const Scene& scene, int width, int height) {
  Scene s = scene;
  s.level = kAutoLevel;
  return renderer.levelFor(s, width, height);
}

// --- memory ---

namespace {
double statusKiB(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.starts_with(field)) return std::atof(line.c_str() + std::strlen(field));
  return 0.0;
}
}  // namespace

void returnLargeBuffersToTheSystem() {
#ifdef M_MMAP_THRESHOLD
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

void trimHeap() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

double residentMiB() { return statusKiB("VmRSS:") / 1024.0; }
double peakResidentMiB() { return statusKiB("VmHWM:") / 1024.0; }

// --- charts ---

bool runCharts(const std::vector<std::string>& arguments) {
  const char* python = "/usr/bin/python3";  // Debian's, with python3-matplotlib; not a pyenv one
  if (!std::filesystem::exists(python)) {
    std::fprintf(stderr, "bumplab: no %s: charts not drawn (the CSV files are written)\n", python);
    return false;
  }
  auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string command = std::string(python) + " " + quote((dataDir() / "tools" / "charts.py").string());
  for (const std::string& a : arguments) command += " " + quote(a);
  const int status = std::system(command.c_str());
  if (status != 0) std::fprintf(stderr, "bumplab: tools/charts.py failed (status %d)\n", status);
  return status == 0;
}

}  // namespace bumplab
