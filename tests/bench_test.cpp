// `bumplab bench`: the files a run writes and their shape, and the helpers it is built on (the
// CSV writer, the reference cache).
#include "lessons/runner/measure_support.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace bumplab {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool isPng(const std::filesystem::path& file) {
  const std::string text = test::readFile(file);
  return text.size() > 1000 && text.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// The quick bench, as a user runs it (under two minutes here): its files and their shape. What
// it measures is the bench's to report, not a test's to assert (timings vary with the load).
TEST(Bench, QuickRunWritesTheCsvReportAndCharts) {
  const auto dir = test::scratchDir("bench");
  const test::CommandResult r = test::runBumplab("bench --quick --out " + dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("[  1/"), std::string::npos) << "progress on the terminal";

  std::ifstream csv(dir / "tradeoff.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "method,preset,map,depth_scale,layers,refine,level,frame,resolution,views,ms,triangles,rmse,psnr,ssim");
  int rows = 0;
  std::set<std::string> presets, methods;
  while (std::getline(csv, line)) {
    ++rows;
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), 15u) << line;
    methods.insert(f[0]);
    if (!f[1].empty()) presets.insert(f[1]);
    for (int numeric : {3, 6, 9, 10, 11, 12, 13, 14}) {
      const double v = std::stod(f[size_t(numeric)]);
      EXPECT_TRUE(std::isfinite(v)) << line;
    }
    EXPECT_GT(std::stod(f[10]), 0.0) << "ms: " << line;
    EXPECT_GT(std::stod(f[11]), 0.0) << "triangles: " << line;
    const double ssim = std::stod(f[14]);
    EXPECT_TRUE(ssim > 0.0 && ssim <= 1.0) << line;
  }
  EXPECT_GE(rows, 60);
  EXPECT_EQ(presets, (std::set<std::string>{"peer-pom-8-32", "peer-pom-48", "peer-relief-16-6"}));
  for (const char* m : {"flat", "gouraud", "phong", "normal", "parallax", "offset-limited", "steep", "pom", "relief",
                        "displaced"})
    EXPECT_TRUE(methods.count(m)) << m;

  const std::string report = test::readFile(dir / "report.md");
  for (const char* must : {"Pareto", "peer-pom-8-32", "chord error", "glFinish wall time"})
    EXPECT_NE(report.find(must), std::string::npos) << must;
  EXPECT_TRUE(isPng(dir / "tradeoff.png"));
  EXPECT_TRUE(isPng(dir / "triangles.png"));
}

TEST(Bench, BadArgumentsGiveOneLine) {
  for (const char* args : {"bench", "bench --out /tmp/x --size 0x0", "bench --out /tmp/x --backend vulkan"}) {
    const test::CommandResult r = test::runBumplab(args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << " -> " << r.output;
  }
}

TEST(CsvTable, QuotesOnlyWhatNeedsIt) {
  const auto dir = test::scratchDir("csv");
  CsvTable t({"a", "b"});
  t.add({"plain", "with,comma"});
  t.add({"say \"hi\"", ""});
  EXPECT_THROW(t.add({"one"}), std::logic_error);
  t.write(dir / "t.csv");
  EXPECT_EQ(test::readFile(dir / "t.csv"), "a,b\nplain,\"with,comma\"\n\"say \"\"hi\"\"\",\n");
  EXPECT_EQ(fixed(std::nan(""), 2), "nan");
  EXPECT_EQ(fixed(1.0 / 0.0, 2), "inf");
  EXPECT_EQ(fixed(0.126, 2), "0.13");
}

TEST(ReferenceCache, RendersOnceThenReusesTheSamePixels) {
  test::headlessContext();
  Renderer renderer(test::sourceDir());
  const auto dir = test::scratchDir("refcache");
  Scene scene;
  scene.method = Method::Displaced;
  scene.level = 32;
  ReferenceCache cache(dir);
  const FloatImage first = cache.get(renderer, scene, 64, 36, 2);
  const FloatImage again = ReferenceCache(dir).get(renderer, scene, 64, 36, 2);
  EXPECT_EQ(first.rgba, again.rgba);
  EXPECT_EQ(cache.rendered(), 1);
  scene.bumps.depthScale = 0.2f;  // a different scene is a different file
  cache.get(renderer, scene, 64, 36, 2);
  EXPECT_EQ(cache.rendered(), 2);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);
}

}  // namespace
}  // namespace bumplab
