// Where GL comes from. The renderer draws the same way into any of these contexts; each back end
// loads the glad entry points from its own GetProcAddress, so nothing links libGL directly.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bumplab {

struct GlContextError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual std::string description() const = 0;  // e.g. "OSMesa, 4.5 (Core Profile) Mesa 22.3.6, llvmpipe"
};

enum class HeadlessBackend { OSMesa, EGL };

// An offscreen context, at least OpenGL 3.3 core. Throws GlContextError naming what was found.
std::unique_ptr<GlContext> createHeadlessContext(HeadlessBackend backend = HeadlessBackend::OSMesa);

// After a back end has loaded glad: checks for 3.3 core and returns "VERSION, RENDERER".
// Leaves no GL error behind (a context older than 3.0 answers GL_MAJOR_VERSION with one).
std::string checkGlVersion(const char* backendName);

// The version at the start of a GL_VERSION string: "4.6.0 NVIDIA 535.54.03" -> 4.6,
// "2.1 Mesa 22.3.6" -> 2.1. {0, 0} for anything else, OpenGL ES strings ("OpenGL ES 3.2 ...")
// included: ES is not the desktop OpenGL bumplab draws with.
struct GlVersion {
  int major = 0, minor = 0;
};
GlVersion parseGlVersion(std::string_view versionString);

// The decision checkGlVersion makes, without a context: throws GlContextError
// "<backend> gave OpenGL <found>; bumplab needs OpenGL 3.3 core or newer" below 3.3.
void requireGl33(const char* backendName, GlVersion version, const std::string& found);

}  // namespace bumplab
