#include "files/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace crushbox {
namespace {

// unique beside the target, so two writers never share a temporary file
std::string temporary_name(const std::string& path)
{
    static std::atomic<unsigned> counter{0};
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    return path + ".tmp-" + std::to_string(now) + "-" + std::to_string(counter++);
}

} // namespace

void write_file_atomically(const std::string& path, const std::string& text)
{
    const std::string tmp = temporary_name(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw WriteError("cannot write " + path + ": " + std::strerror(errno));
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
    const int write_errno = errno;
    if (std::fclose(f) != 0 || !written) {
        const int e = written ? errno : write_errno;
        std::remove(tmp.c_str());
        throw WriteError("cannot write " + path + ": " + std::strerror(e));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        throw WriteError("cannot write " + path + " (renaming " + tmp + "): " + std::strerror(e));
    }
}

} // namespace crushbox
