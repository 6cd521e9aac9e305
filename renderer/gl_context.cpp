#include "renderer/gl_context.h"

#include "renderer/gl.h"

#include <GL/osmesa.h>

#include <array>
#include <cstdint>

namespace bumplab {

namespace {

void drainGlErrors() {
  // Bounded: a lost context may keep answering with an error.
  for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

constexpr const char* kNeeds = "bumplab needs OpenGL 3.3 core or newer";

}  // namespace

GlVersion parseGlVersion(std::string_view s) {
  auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
  auto number = [&](std::size_t& i, int& out) {
    const std::size_t start = i;
    int value = 0;
    while (i < s.size() && isDigit(s[i]) && i - start < 4) value = value * 10 + (s[i++] - '0');
    if (i == start || (i < s.size() && isDigit(s[i]))) return false;  // none, or absurdly many
    out = value;
    return true;
  };
  GlVersion v;
  std::size_t i = 0;
  if (!number(i, v.major) || i >= s.size() || s[i] != '.') return {};
  ++i;
  if (!number(i, v.minor) || v.major == 0) return {};
  if (i < s.size() && s[i] != '.' && s[i] != ' ') return {};  // "3.3x" is no version
  return v;
}

void requireGl33(const char* backendName, GlVersion version, const std::string& found) {
  if (version.major == 0)
    throw GlContextError(std::string(backendName) + " gave no desktop OpenGL version bumplab can read (" +
                         found + "); " + kNeeds);
  if (version.major < 3 || (version.major == 3 && version.minor < 3))
    throw GlContextError(std::string(backendName) + " gave OpenGL " + found + "; " + kNeeds);
}

std::string checkGlVersion(const char* backendName) {
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  drainGlErrors();
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  // Before OpenGL 3.0 there is no GL_MAJOR_VERSION (GL_INVALID_ENUM): read the version string.
  const bool queried = glGetError() == GL_NO_ERROR && major > 0;
  drainGlErrors();
  const std::string version = text(GL_VERSION);
  const std::string found = version + ", " + text(GL_RENDERER);
  requireGl33(backendName, queried ? GlVersion{major, minor} : parseGlVersion(version), found);
  return std::string(backendName) + ", " + found;
}

namespace {

// What OSMesa gives when asked for nothing in particular, for the message when 3.3 core fails:
// "OpenGL 2.1 Mesa 22.3.6, llvmpipe (...)".
std::string osmesaOffers() {
  OSMesaContext probe = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!probe) return "no OpenGL context at all";
  std::array<std::uint8_t, 4 * 4 * 4> buffer{};
  std::string offers = "a context it cannot make current";
  if (OSMesaMakeCurrent(probe, buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    using GetString = const GLubyte* (*)(GLenum);
    if (auto getString = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"))) {
      auto text = [&](GLenum name) {
        const GLubyte* s = getString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
      };
      offers = "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
    }
  }
  OSMesaDestroyContext(probe);
  return offers;
}

class OSMesaContextOwner final : public GlContext {
 public:
  OSMesaContextOwner() {
    // Core profile, 3.3 at least; the renderer draws into its own framebuffer objects, so the
    // OSMesa colour buffer itself can stay tiny.
    const int attribs[] = {OSMESA_FORMAT,         OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_PROFILE,        OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_)
      throw GlContextError("OSMesa could not create an OpenGL 3.3 core context; it offers " +
                           osmesaOffers() + "; " + kNeeds);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
      OSMesaDestroyContext(context_);
      throw GlContextError("OSMesaMakeCurrent failed");
    }
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress))) {
      OSMesaDestroyContext(context_);
      throw GlContextError("glad could not load OpenGL entry points from OSMesa");
    }
    try {
      description_ = checkGlVersion("OSMesa");
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }
  ~OSMesaContextOwner() override { OSMesaDestroyContext(context_); }
  std::string description() const override { return description_; }

 private:
  static constexpr int kSize = 4;
  std::array<std::uint8_t, kSize * kSize * 4> buffer_{};
  OSMesaContext context_ = nullptr;
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext();  // gl_context_egl.cpp

std::unique_ptr<GlContext> createHeadlessContext(HeadlessBackend backend) {
  if (backend == HeadlessBackend::EGL) return createEglContext();
  return std::make_unique<OSMesaContextOwner>();
}

}  // namespace bumplab
