// The command line as users and lessons call it: good calls work, bad ones give one line that
// names the argument, and a non-zero exit.
#include "renderer/image.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

namespace bumplab {
namespace {

struct BadCall {
  const char* arguments;
  const char* mustMention;
};

TEST(Cli, BadArgumentsGiveOneLineNamingTheArgument) {
  const BadCall cases[] = {
      {"render --method wood --out /tmp/x.png", "--method"},
      {"render --level 0 --out /tmp/x.png", "--level"},
      {"render --level abc --out /tmp/x.png", "--level"},
      {"render --terms ambient,shiny --out /tmp/x.png", "--terms"},
      {"render --camera 10 --out /tmp/x.png", "--camera"},
      {"render --camera 10,95 --out /tmp/x.png", "--camera"},
      {"render --light 1,2 --out /tmp/x.png", "--light"},
      {"render --light 1,nan,2 --out /tmp/x.png", "--light"},
      {"render --shininess inf --out /tmp/x.png", "--shininess"},
      {"render --shininess -3 --out /tmp/x.png", "--shininess"},
      {"render --size 0x0 --out /tmp/x.png", "--size"},
      {"render --size 100000x100000 --out /tmp/x.png", "--size"},
      {"render --size 640 --out /tmp/x.png", "--size"},
      {"render --attenuation cubic --out /tmp/x.png", "--attenuation"},
      {"render --method phong", "--out"},
  };
  for (const BadCall& c : cases) {
    test::CommandResult r = test::runBumplab(c.arguments);
    EXPECT_NE(r.exitCode, 0) << c.arguments;
    EXPECT_NE(r.output.find(c.mustMention), std::string::npos) << c.arguments << " -> " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.arguments << " -> " << r.output;
  }
}

TEST(Cli, RenderWritesAPngAndStatsJson) {
  auto dir = test::scratchDir("cli");
  auto out = dir / "still.png";
  test::CommandResult r = test::runBumplab(
      "render --method gouraud --level 5 --terms ambient,diffuse --camera 45,20,9 --light 3,6,4 "
      "--shininess 8 --size 320x200 --out " + out.string() + " --stats");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_NE(r.output.find("\"nan\": 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"inf\": 0"), std::string::npos) << r.output;
  auto at = r.output.find("\"coverage\": ");
  ASSERT_NE(at, std::string::npos);
  double coverage = std::stod(r.output.substr(at + 12));
  EXPECT_GT(coverage, 0.1);
  EXPECT_LT(coverage, 0.6);
}

// The EGL back end (how the bench reaches a real GPU) draws what OSMesa draws: here both are
// Mesa's llvmpipe, so the images are the same to the bit.
TEST(Cli, EglBackendDrawsWhatOsmesaDraws) {
  auto dir = test::scratchDir("cli-egl");
  const std::string scene = "render --method pom --maps stones --size 160x90 --stats --out ";
  // Mesa's EGL driver is dlclose'd before LeakSanitizer looks, leaving its allocations without
  // symbols to suppress by (as GLX under Xvfb, tests/CMakeLists.txt); leaks are checked by
  // every other test, the OSMesa run below included.
  test::CommandResult egl = test::runShell("ASAN_OPTIONS=detect_leaks=0 " + test::bumplabBinary() + " " + scene +
                                           (dir / "egl.png").string() + " --backend egl");
  ASSERT_EQ(egl.exitCode, 0) << egl.output;
  EXPECT_NE(egl.output.find("\"context\": \"EGL"), std::string::npos) << egl.output;
  test::CommandResult osmesa = test::runBumplab(scene + (dir / "osmesa.png").string());
  ASSERT_EQ(osmesa.exitCode, 0) << osmesa.output;
  EXPECT_EQ(loadPng(dir / "egl.png").pixels, loadPng(dir / "osmesa.png").pixels);
}

TEST(Cli, HelpListsTheKeys) {
  test::CommandResult r = test::runBumplab("--help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("A ambient"), std::string::npos);
  EXPECT_NE(r.output.find("render"), std::string::npos);
}

}  // namespace
}  // namespace bumplab

namespace bumplab {
namespace {

std::string mapsDir() { return (test::sourceDir() / "media" / "maps").string(); }

TEST(Cli, UserMapsThatCannotBeUsedAreRefusedNamingThePath) {
  auto dir = test::scratchDir("usermaps");
  const std::string depth = mapsDir() + "/bricks_depth.png", normal = mapsDir() + "/bricks_normal.png";
  // A truncated copy of a real PNG, and a PNG claiming an absurd size.
  {
    std::ifstream in(normal, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream((dir / "truncated.png").string(), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  {
    std::ofstream((dir / "notpng.png").string(), std::ios::binary) << "\xFF\xD8\xFF\xE0 JFIF this is a jpeg";
  }
  struct Case {
    std::string normal, depth, mention;
  };
  const Case cases[] = {
      {(dir / "missing.png").string(), depth, "missing.png"},
      {(dir / "truncated.png").string(), depth, "truncated"},
      {(dir / "notpng.png").string(), depth, "JPEG"},
      {depth, depth, "needs RGB"},               // a grey image as the normal map
      {normal, normal, "must be grey"},          // an RGB image as the depth map
      {dir.string(), depth, dir.string()},       // a directory
  };
  for (const Case& c : cases) {
    test::CommandResult r = test::runBumplab("render --method normal --normal-map " + c.normal +
                                             " --depth-map " + c.depth + " --size 64x36 --out " +
                                             (dir / "out.png").string());
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(c.mention), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

TEST(Cli, UserMapsRenderLikeTheShippedSetAndDirectXGreenFlips) {
  auto dir = test::scratchDir("usermaps2");
  auto render = [&](const std::string& extra, const std::string& name) {
    test::CommandResult r = test::runBumplab("render --method pom --size 96x54 --out " +
                                             (dir / name).string() + " " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return test::runBumplab("compare " + (dir / "shipped.png").string() + " " + (dir / name).string());
  };
  render("--maps bricks", "shipped.png");
  const std::string user = "--depth-map " + mapsDir() + "/bricks_depth.png --map-strength 0.06 --tiles 2 ";
  test::CommandResult same = render(user + "--normal-map " + mapsDir() + "/bricks_normal.png", "user.png");
  EXPECT_NE(same.output.find("RMSE 0.000000"), std::string::npos) << same.output;
  test::CommandResult dx = render(user + "--normal-map " + mapsDir() + "/bricks_normal_dx.png --green directx", "dx.png");
  EXPECT_NE(dx.output.find("RMSE 0.000000"), std::string::npos) << dx.output;
  test::CommandResult wrong = render(user + "--normal-map " + mapsDir() + "/bricks_normal_dx.png", "wrong.png");
  EXPECT_EQ(wrong.output.find("RMSE 0.000000"), std::string::npos) << wrong.output;
}

}  // namespace
}  // namespace bumplab
