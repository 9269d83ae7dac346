#include "sombra/scene/import_watchdog.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sombra/scene/node_animation.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

// What the child sends: one status byte, then the scene (Ok) or the message (the others).
enum Status : char { Ok = 0, BadInput = 1, Failure = 2 };

template <typename T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
void putArray(std::string& out, const std::vector<T>& values) {
  put(out, uint64_t{values.size()});
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

std::string serialize(const Scene& scene) {
  std::string out(1, Ok);
  putArray(out, scene.positions);
  putArray(out, scene.triangles);
  put(out, uint64_t{scene.meshes.size()});
  for (const MeshRange& mesh : scene.meshes) {
    put(out, uint64_t{mesh.name.size()});
    out += mesh.name;
    put(out, mesh.firstTriangle);
    put(out, mesh.triangleCount);
    put(out, mesh.baseColor);
  }
  put(out, uint8_t{scene.nodeAnimation != nullptr});
  if (scene.nodeAnimation == nullptr) return out;
  const NodeAnimation& animation = *scene.nodeAnimation;
  put(out, uint64_t{animation.source.size()});
  out += animation.source;
  put(out, uint64_t{animation.nodes.size()});
  for (const NodeAnimation::Node& node : animation.nodes) {
    put(out, uint64_t{node.name.size()});
    out += node.name;
    put(out, node.parent);
    put(out, node.channel);
    put(out, node.transform);
  }
  put(out, uint64_t{animation.channels.size()});
  for (const NodeAnimation::Channel& channel : animation.channels) {
    putArray(out, channel.translation);
    putArray(out, channel.rotation);
    putArray(out, channel.scaling);
  }
  putArray(out, animation.instances);
  putArray(out, animation.local);
  return out;
}

// Reads what serialize wrote; the bytes come from our own child, so a short message is a bug.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <typename T>
  void getArray(std::vector<T>& values) {
    const uint64_t count = get<uint64_t>();
    if (count > bytes_.size() / sizeof(T)) throw std::runtime_error("import child sent a malformed scene");
    values.resize(count);
    std::memcpy(values.data(), take(count * sizeof(T)), count * sizeof(T));
  }
  std::string getString() {
    const uint64_t size = get<uint64_t>();
    return std::string(take(size), size);
  }

 private:
  const char* take(uint64_t size) {
    if (size > bytes_.size() - pos_) throw std::runtime_error("import child sent a truncated scene");
    const char* p = bytes_.data() + pos_;
    pos_ += size;
    return p;
  }
  std::string_view bytes_;
  size_t pos_ = 0;
};

Scene deserialize(std::string_view bytes) {
  Reader in(bytes.substr(1));
  Scene scene;
  in.getArray(scene.positions);
  in.getArray(scene.triangles);
  const uint64_t meshes = in.get<uint64_t>();
  for (uint64_t m = 0; m < meshes; ++m) {
    MeshRange mesh;
    mesh.name = in.getString();
    mesh.firstTriangle = in.get<uint32_t>();
    mesh.triangleCount = in.get<uint32_t>();
    mesh.baseColor = in.get<glm::vec3>();
    scene.meshes.push_back(std::move(mesh));
  }
  if (in.get<uint8_t>() == 0) return scene;
  auto animation = std::make_shared<NodeAnimation>();
  animation->source = in.getString();
  const uint64_t nodes = in.get<uint64_t>();
  for (uint64_t n = 0; n < nodes; ++n) {
    NodeAnimation::Node node;
    node.name = in.getString();
    node.parent = in.get<uint32_t>();
    node.channel = in.get<uint32_t>();
    node.transform = in.get<glm::dmat4>();
    animation->nodes.push_back(std::move(node));
  }
  const uint64_t channels = in.get<uint64_t>();
  for (uint64_t c = 0; c < channels; ++c) {
    NodeAnimation::Channel channel;
    in.getArray(channel.translation);
    in.getArray(channel.rotation);
    in.getArray(channel.scaling);
    animation->channels.push_back(std::move(channel));
  }
  in.getArray(animation->instances);
  in.getArray(animation->local);
  scene.nodeAnimation = std::move(animation);
  return scene;
}

void writeAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent gave up waiting
    done += size_t(n);
  }
}

[[noreturn]] void runChild(int fd, const std::function<Scene()>& import) {
  std::string message;
  try {
    message = serialize(import());
  } catch (const InputError& error) {
    // The parent rethrows with the same source; send only the problem after "source: ".
    const std::string_view what = error.what();
    const size_t prefix = error.source().size() + 2;
    message = std::string(1, BadInput) + std::string(what.substr(what.size() >= prefix ? prefix : 0));
  } catch (const std::exception& error) {
    message = std::string(1, Failure) + error.what();
  } catch (...) {
    message = std::string(1, Failure) + "unknown exception";
  }
  writeAll(fd, message);
  close(fd);
  _exit(0);  // no atexit handlers or destructors of the parent's objects in the child
}

}  // namespace

Scene importWithWatchdog(const std::string& path, const std::string& importer, double timeoutSeconds,
                         const std::function<Scene()>& import) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw InputError(path, fmt::format("cannot create a pipe: {}", std::strerror(errno)));
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw InputError(path, fmt::format("cannot fork the {} process: {}", importer, std::strerror(errno)));
  }
  if (pid == 0) {
    close(fds[0]);
    runChild(fds[1], import);
  }
  close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeoutSeconds));
  std::string bytes;
  bool timedOut = false;
  char chunk[1 << 16];
  while (true) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<int64_t>(left, 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline check above ends the wait
    const ssize_t n = read(fds[0], chunk, sizeof(chunk));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child is done (or died)
    bytes.append(chunk, size_t(n));
  }
  close(fds[0]);
  if (timedOut) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut)
    throw InputError(path, fmt::format("{} did not return within {} s and was stopped (--import-timeout)", importer,
                                       timeoutSeconds));
  if (WIFSIGNALED(status))
    throw InputError(
        path, fmt::format("{} crashed (signal {}: {})", importer, WTERMSIG(status), strsignal(WTERMSIG(status))));
  // A child that exits on its own without sending anything was ended by a sanitizer's report or a fatal error handler.
  if (bytes.empty())
    throw InputError(path, fmt::format("{} ended without a result (exit status {})", importer, WEXITSTATUS(status)));
  if (bytes[0] == Ok) return deserialize(bytes);
  const std::string message = bytes.substr(1);
  if (bytes[0] == BadInput) throw InputError(path, message);
  throw InputError(path, fmt::format("{} failed: {}", importer, message));
}

}  // namespace sombra
