#include "renderer/gl.h"

#include <cstdio>
#include <mutex>
#include <set>
#include <string>

namespace bumplab {

static const char* glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

bool reportGlError(const char* where) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) return false;
  static std::mutex mutex;
  static std::set<std::string> reported;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (reported.insert(where ? where : "?").second)
      std::fprintf(stderr, "bumplab: %s (0x%04x) in %s (reported once)\n", glErrorName(e), e,
                   where ? where : "?");
  }
  // Every flag the driver has set; bounded, since a lost context may keep answering.
  for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
  }
  return true;
}

}  // namespace bumplab
