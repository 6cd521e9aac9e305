#include "tests/test_support.h"

#include <array>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <fcntl.h>
#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace bumplab::test {

GlContext& headlessContext() {
  static std::unique_ptr<GlContext> context = createHeadlessContext(HeadlessBackend::OSMesa);
  return *context;
}

CommandResult runBumplab(const std::string& arguments) { return runShell(std::string(BUMPLAB_BINARY) + " " + arguments); }

std::filesystem::path sourceDir() { return BUMPLAB_SOURCE_DIR; }

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream(file, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

std::string bumplabBinary() { return BUMPLAB_BINARY; }

CommandResult runShell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

namespace {

// In the child, after fork: only system calls and no allocation. Returns nullptr or what failed.
const char* applyRestrictions(const Restrictions& r) {
  if (r.maxFileBytes >= 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // an ignored signal stays ignored across exec
    rlimit limit{};
    if (::getrlimit(RLIMIT_FSIZE, &limit) != 0) return "getrlimit(RLIMIT_FSIZE)";
    limit.rlim_cur = rlim_t(r.maxFileBytes);
    if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < limit.rlim_cur) limit.rlim_cur = limit.rlim_max;
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return "setrlimit(RLIMIT_FSIZE)";
  }
  if (r.unprivileged && ::geteuid() == 0) {
    if (::setgroups(0, nullptr) != 0) return "setgroups";
    if (::setgid(kUnprivilegedId) != 0) return "setgid";
    if (::setuid(kUnprivilegedId) != 0) return "setuid";
    if (::geteuid() != kUnprivilegedId || ::setuid(0) == 0) return "dropping root";
  }
  return nullptr;
}

void writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= std::size_t(n);
  }
}

std::string readAll(int fd) {
  std::string out;
  std::array<char, 4096> buffer;
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return out;
    out.append(buffer.data(), std::size_t(n));
  }
}

std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) return "<killed by signal " + std::to_string(WTERMSIG(status)) + ">";
  return "<exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ">";
}

}  // namespace

std::string inRestrictedChild(const Restrictions& restrictions, const std::function<std::string()>& body) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::string("child: pipe: ") + std::strerror(errno);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::string("child: fork: ") + std::strerror(errno);
  }
  if (pid == 0) {
    ::close(fds[0]);
    if (const char* failed = applyRestrictions(restrictions)) {
      writeAll(fds[1], "child: ", 7);
      writeAll(fds[1], failed, std::strlen(failed));
      writeAll(fds[1], " failed", 7);
      ::_exit(2);
    }
    std::string result;
    try {
      result = body();
    } catch (const std::exception& e) {
      result = std::string("child: threw ") + e.what();
    } catch (...) {
      result = "child: threw";
    }
    writeAll(fds[1], result.data(), result.size());
    ::_exit(0);  // no atexit handlers, no static destructors: they belong to the parent
  }
  ::close(fds[1]);
  std::string result = readAll(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (result.rfind("child: ", 0) == 0) return result;
    return "child: " + describeStatus(status) + " " + result;
  }
  return result;
}

CommandResult runBumplabRestricted(const std::string& arguments, const Restrictions& restrictions) {
  const std::string command = std::string(BUMPLAB_BINARY) + " " + arguments;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return {-1, "pipe failed"};
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return {-1, "fork failed"};
  }
  if (pid == 0) {
    ::dup2(fds[1], 1);  // dup2 clears O_CLOEXEC on the copies
    ::dup2(fds[1], 2);
    if (const char* failed = applyRestrictions(restrictions)) {
      writeAll(2, "child: ", 7);
      writeAll(2, failed, std::strlen(failed));
      writeAll(2, " failed\n", 8);
      ::_exit(126);
    }
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    writeAll(2, "child: exec /bin/sh failed\n", 27);
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string output = readAll(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status)) return {-1, output + describeStatus(status)};
  return {WEXITSTATUS(status), output};
}

std::filesystem::path scratchDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("bumplab-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace bumplab::test

#include <glm/gtc/matrix_transform.hpp>

namespace bumplab::test {

std::optional<RayHit> castPixelRay(const Mesh& mesh, const OrbitCamera& camera, int width,
                                   int height, int x, int y) {
  const glm::mat4 inverse = glm::inverse(projectionMatrix(camera, float(width) / float(height)) *
                                         viewMatrix(camera));
  const float ndcX = (float(x) + 0.5f) / float(width) * 2.0f - 1.0f;
  const float ndcY = 1.0f - (float(y) + 0.5f) / float(height) * 2.0f;
  glm::vec4 nearPoint = inverse * glm::vec4(ndcX, ndcY, -1.0f, 1.0f);
  glm::vec4 farPoint = inverse * glm::vec4(ndcX, ndcY, 1.0f, 1.0f);
  const glm::dvec3 origin = glm::dvec3(nearPoint) / double(nearPoint.w);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(farPoint) / double(farPoint.w) - origin);
  std::optional<RayHit> best;
  double bestT = 1e30;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    // Moller-Trumbore, in double precision.
    const glm::dvec3 a = mesh.vertices[mesh.indices[i]].position;
    const glm::dvec3 e1 = glm::dvec3(mesh.vertices[mesh.indices[i + 1]].position) - a;
    const glm::dvec3 e2 = glm::dvec3(mesh.vertices[mesh.indices[i + 2]].position) - a;
    const glm::dvec3 p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, q) / det;
    if (t > 0.0 && t < bestT) {
      bestT = t;
      best = RayHit{i, glm::vec3(float(1.0 - u - v), float(u), float(v)),
                    glm::vec3(origin + t * direction)};
    }
  }
  return best;
}

bool interiorPixel(const FloatImage& image, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      int px = x + dx, py = y + dy;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) return false;
      if (image.pixel(px, py)[3] < 0.5f) return false;
    }
  return true;
}

}  // namespace bumplab::test
