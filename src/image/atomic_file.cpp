// Atomic file output: temporary file in the target's folder, fsync, rename.
#include "image/atomic_file.hpp"

#include <phong/error.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

namespace phong {

std::string temporaryPathBeside(const std::string& path, const std::string& suffix) {
    std::ostringstream name;
    name << path << ".tmp." << getpid() << "." << std::hex << std::random_device{}() << suffix;
    return name.str();
}

namespace {

// Returns "" or why writing failed.
std::string writeAll(int fd, std::span<const std::uint8_t> bytes, Sync sync) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return std::strerror(n < 0 ? errno : EIO);
        done += std::size_t(n);
    }
    // On the disk before the rename makes it the target.
    if (sync == Sync::Later) return {};
    return fsync(fd) == 0 ? std::string() : std::strerror(errno);
}

} // namespace

void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes, const std::string& what,
                         Sync sync) {
    std::string temporary = temporaryPathBeside(path);
    int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw backendError("cannot write " + what + " '" + path + "': " + std::strerror(errno));
    std::string reason = writeAll(fd, bytes, sync);
    if (::close(fd) != 0 && reason.empty()) reason = std::strerror(errno);
    if (reason.empty() && std::rename(temporary.c_str(), path.c_str()) != 0) reason = std::strerror(errno);
    if (!reason.empty()) {
        std::remove(temporary.c_str());
        throw backendError("cannot write " + what + " '" + path + "': " + reason);
    }
}

std::string syncFolders(const std::vector<std::string>& folders) {
    std::set<std::string> done;
    for (const std::string& folder : folders) {
        if (!done.insert(folder.empty() ? "." : folder).second) continue;
        int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0 && errno == ENOENT) continue; // nothing was written there
        if (fd < 0) return folder + ": " + std::strerror(errno);
        bool ok = syncfs(fd) == 0;
        std::string reason = ok ? std::string() : folder + ": " + std::strerror(errno);
        ::close(fd);
        if (!ok) return reason;
    }
    return {};
}

} // namespace phong
