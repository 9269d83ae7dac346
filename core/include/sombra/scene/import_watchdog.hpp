#pragma once
// Bounds the time an importer that may never return (Assimp 5.2's PLY and Collada importers on
// some malformed files) can take: it runs in a forked child process that sends the scene back
// through a pipe, and is killed when the time is up.
#include <functional>
#include <string>

#include "sombra/scene/scene.hpp"

namespace sombra {

// Returns what `import` returns, run in a child process. Throws InputError(path, ...) naming
// `importer` when it has not returned within `timeoutSeconds` (> 0) or the child dies of a
// signal (a crash inside the importer); an InputError the child throws comes back as the same
// InputError, any other exception as an InputError with its message.
Scene importWithWatchdog(const std::string& path, const std::string& importer, double timeoutSeconds,
                         const std::function<Scene()>& import);

}  // namespace sombra
