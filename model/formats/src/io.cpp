// io.cpp -- whole-file reads and atomic writes.
#include "decas/formats/io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

#include "decas/kernel/errors.hpp"

namespace decas {

std::string read_text_file(const std::string& filename) {
    std::ifstream in(filename, std::ios::binary);
    if (!in) throw InputError(filename + ": cannot open: " + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(filename + ": read failed");
    return buffer.str();
}

void write_file_atomic(const std::string& filename, const std::string& content) {
    const std::filesystem::path target(filename);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string hidden_name(1, '.');
    hidden_name += target.filename().string();
    hidden_name += ".XXXXXX";
    std::string pattern = (folder / hidden_name).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) throw OutputError(filename + ": cannot create the output file: " + std::strerror(errno));
    std::size_t written = 0;
    while (written < content.size()) {
        const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string reason = std::strerror(errno);
            ::close(fd);
            ::unlink(pattern.c_str());
            throw OutputError(filename + ": write failed: " + reason);
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        ::unlink(pattern.c_str());
        throw OutputError(filename + ": cannot finish writing");
    }
    ::chmod(pattern.c_str(), 0644);
    if (std::rename(pattern.c_str(), filename.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(pattern.c_str());
        throw OutputError(filename + ": cannot rename into place: " + reason);
    }
}

}  // namespace decas
