// Helpers shared by the GL tests: one headless context for the whole test binary, and running
// the bumplab binary itself.
#pragma once
#include "renderer/gl_context.h"
#include "renderer/render_target.h"

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace bumplab::test {

// The OSMesa context, created on first use and kept for the process.
GlContext& headlessContext();

struct CommandResult {
  int exitCode;
  std::string output;  // stdout and stderr together
};
CommandResult runBumplab(const std::string& arguments);

std::filesystem::path sourceDir();
std::string readFile(const std::filesystem::path& file);  // its bytes; "" when it cannot be read
void writeFile(const std::filesystem::path& file, std::string_view bytes);  // plainly, not atomically
std::filesystem::path scratchDir(const std::string& name);  // fresh, under the temp directory

// --- Read-only and full targets (issue 6, "nothing lost"), for root too ---
//
// Root writes into read-only directories and reads mode-000 files, and CI runs as root; a
// size limit binds everyone. A restricted run is a forked child that first applies these.

// The uid and gid a restricted child takes when the tests run as root: nobody.
inline constexpr unsigned kUnprivilegedId = 65534;

struct Restrictions {
  // When root: setgroups({}), setgid and setuid to kUnprivilegedId, so permissions bind.
  // (A non-root child keeps its uid: permissions bind it already.)
  bool unprivileged = false;
  // RLIMIT_FSIZE in bytes, -1 for none: a "full disk" that binds root too. SIGXFSZ is
  // ignored, so a write past it fails with EFBIG instead of killing the process.
  long long maxFileBytes = -1;
};

// Runs `body` in a forked child under `restrictions` and returns what it returned. A child that
// cannot be restricted, throws or dies returns a string starting with "child: ". `body` must
// not use gtest assertions (they would be lost with the child) nor GL.
std::string inRestrictedChild(const Restrictions& restrictions, const std::function<std::string()>& body);

// runBumplab(arguments) in a restricted child (the binary is exec'd after the restrictions).
// A child killed by a signal gives exitCode -1 and "<killed by signal N>" after its output.
CommandResult runBumplabRestricted(const std::string& arguments, const Restrictions& restrictions);

// `/bin/sh -c command`, stdout and stderr together, like runBumplab but any command line.
CommandResult runShell(const std::string& command);

std::string bumplabBinary();  // the bumplab that runBumplab runs

}  // namespace bumplab::test

#include "renderer/camera.h"
#include "renderer/mesh.h"

#include <optional>

namespace bumplab::test {

// Where the ray through a pixel's centre first meets the mesh: an independent CPU stand-in for
// the rasteriser, so the tests can know the geometry behind each pixel.
struct RayHit {
  std::size_t triangle;      // index of the first index of the triangle in mesh.indices
  glm::vec3 barycentric;     // weights of the triangle's three vertices
  glm::vec3 position;
};
std::optional<RayHit> castPixelRay(const Mesh& mesh, const OrbitCamera& camera, int width,
                                   int height, int x, int y);

// True when the pixel and its 8 neighbours are all covered (not on a silhouette).
bool interiorPixel(const FloatImage& image, int x, int y);

}  // namespace bumplab::test
