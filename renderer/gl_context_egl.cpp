// EGL headless back end: the way to reach a real GPU without a display (an NVIDIA machine has no
// OSMesa path to its GPU). Tries the surfaceless platform (Mesa), then the device platform (NVIDIA).
#include "renderer/gl.h"
#include "renderer/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

namespace bumplab {
namespace {

class EglContextOwner final : public GlContext {
 public:
  EglContextOwner() {
    display_ = openDisplay();
    if (display_ == EGL_NO_DISPLAY) throw GlContextError("EGL: no surfaceless or device display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) throw GlContextError("EGL: eglInitialize failed");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config{};
    EGLint count = 0;
    if (!eglChooseConfig(display_, configAttribs, &config, 1, &count) || count == 0)
      fail("no EGL config with desktop OpenGL");
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
    if (context_ == EGL_NO_CONTEXT)
      fail("could not create an OpenGL 3.3 core context; the driver offers " + whatItOffers(config) +
           "; bumplab needs OpenGL 3.3 core or newer");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("eglMakeCurrent without a surface failed (EGL_KHR_surfaceless_context missing?)");
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)))
      fail("glad could not load OpenGL entry points from EGL");
    description_ = checkGlVersion(platform_.c_str());
  }
  ~EglContextOwner() override { release(); }
  std::string description() const override { return description_; }

 private:
  EGLDisplay openDisplay() {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) return EGL_NO_DISPLAY;
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    std::string ext = clientExtensions ? clientExtensions : "";
    if (ext.find("EGL_EXT_platform_device") != std::string::npos) {
      auto queryDevices =
          reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      EGLDeviceEXT devices[8];
      EGLint n = 0;
      if (queryDevices && queryDevices(8, devices, &n) && n > 0) {
        // Prefer a hardware device; Mesa lists its software device last.
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
        if (d != EGL_NO_DISPLAY) {
          platform_ = "EGL device";
          return d;
        }
      }
    }
    if (ext.find("EGL_MESA_platform_surfaceless") != std::string::npos) {
      platform_ = "EGL surfaceless";
      return getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    return EGL_NO_DISPLAY;
  }
  // For the message when 3.3 core fails: a context with no version asked for, made current
  // without a surface, asked for GL_VERSION and GL_RENDERER.
  std::string whatItOffers(EGLConfig config) {
    EGLContext any = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (any == EGL_NO_CONTEXT) return "no desktop OpenGL context at all";
    std::string offers = "a context it cannot make current";
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, any)) {
      using GetString = const unsigned char* (*)(unsigned);
      const auto getString = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
      auto text = [&](unsigned name) {
        const unsigned char* t = getString ? getString(name) : nullptr;
        return t ? std::string(reinterpret_cast<const char*>(t)) : std::string("?");
      };
      offers = "OpenGL " + text(0x1F02) + ", " + text(0x1F01);  // GL_VERSION, GL_RENDERER
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, any);
    return offers;
  }
  [[noreturn]] void fail(const std::string& what) {
    release();
    throw GlContextError("EGL: " + what);
  }
  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
    display_ = EGL_NO_DISPLAY;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string platform_ = "EGL";
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext() { return std::make_unique<EglContextOwner>(); }

}  // namespace bumplab
