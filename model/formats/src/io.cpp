// io.cpp -- whole-file reads, and outputs written together or not at all (io.hpp).
#include "decas/formats/io.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "decas/kernel/errors.hpp"

namespace decas {

namespace fs = std::filesystem;

std::string read_text_file(const std::string& filename) {
    std::ifstream in(filename, std::ios::binary);
    if (!in) throw InputError(filename + ": cannot open: " + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(filename + ": read failed");
    return buffer.str();
}

namespace {

// ---- Live temporaries, removed by the signal handler ----------------------------------------
// The handler may only touch what is async-signal-safe: a fixed table of C strings and flags.

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
constexpr std::size_t kMaxLiveTemporaries = 32;
constexpr std::size_t kMaxTemporaryPath = 4096;
char live_paths[kMaxLiveTemporaries][kMaxTemporaryPath];
volatile std::sig_atomic_t live[kMaxLiveTemporaries];

sigset_t cleanup_signal_set() {
    sigset_t set;
    sigemptyset(&set);
    for (int signal : kCleanupSignals) sigaddset(&set, signal);
    return set;
}

// Keeps the cleanup signals out while a temporary is created, renamed or removed together with
// its entry in the table, so that the handler never misses one nor removes a renamed file.
class CleanupSignalsBlocked {
public:
    CleanupSignalsBlocked() {
        const sigset_t set = cleanup_signal_set();
        pthread_sigmask(SIG_BLOCK, &set, &previous_);
    }
    ~CleanupSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    CleanupSignalsBlocked(const CleanupSignalsBlocked&) = delete;
    CleanupSignalsBlocked& operator=(const CleanupSignalsBlocked&) = delete;

private:
    sigset_t previous_;
};

// Call with the cleanup signals blocked. -1 when the table is full or the path too long.
int register_live(const std::string& path) {
    if (path.size() >= kMaxTemporaryPath) return -1;
    for (std::size_t i = 0; i < kMaxLiveTemporaries; ++i) {
        if (live[i]) continue;
        std::memcpy(live_paths[i], path.c_str(), path.size() + 1);
        live[i] = 1;
        return static_cast<int>(i);
    }
    return -1;
}

void unregister_live(int slot) {
    if (slot >= 0) live[slot] = 0;
}

extern "C" void remove_live_temporaries_and_die(int signal) {
    for (std::size_t i = 0; i < kMaxLiveTemporaries; ++i) {
        if (live[i]) ::unlink(live_paths[i]);
    }
    for (std::size_t i = 0; i < kMaxLiveTemporaries; ++i) {  // folders (SignalTemporary), now empty
        if (live[i]) ::rmdir(live_paths[i]);
    }
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    ::sigaction(signal, &default_action, nullptr);
    ::raise(signal);  // delivered when the handler returns: the process ends by this signal
}

}  // namespace

SignalTemporary::SignalTemporary(const std::string& path) {
    CleanupSignalsBlocked blocked;
    slot_ = register_live(path);
}

SignalTemporary::~SignalTemporary() {
    CleanupSignalsBlocked blocked;
    unregister_live(slot_);
}

namespace {

// ---- Writing ---------------------------------------------------------------------------------

std::string reason(int error) { return std::strerror(error); }

void write_all(int fd, const char* data, std::size_t size, const std::string& name) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw OutputError(name + ": write failed: " + reason(errno));
        if (n == 0) throw OutputError(name + ": write failed: nothing was written");
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

constexpr std::size_t kStreamBuffer = std::size_t{1} << 16;

mode_t current_umask() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
}

}  // namespace

OutputStream::OutputStream(int fd, std::string name) : fd_(fd), name_(std::move(name)) { buffer_.reserve(kStreamBuffer); }

void OutputStream::write(std::string_view bytes) {
    if (buffer_.size() + bytes.size() > kStreamBuffer) flush();
    if (bytes.size() >= kStreamBuffer) {
        write_all(fd_, bytes.data(), bytes.size(), name_);
    } else {
        buffer_.append(bytes);
    }
}

void OutputStream::flush() {
    write_all(fd_, buffer_.data(), buffer_.size(), name_);
    buffer_.clear();
}

// ---- OutputSet ---------------------------------------------------------------------------------

struct OutputSet::Target {
    enum class Kind { Stdout, Stream, File };
    Kind kind = Kind::File;
    std::string option;       // "--steps": names the output in messages
    std::string name;         // as given
    std::string destination;  // Stream: opened; File: renamed onto (symbolic links followed)
    // What the output is, to find two names of one file: device and inode of an existing
    // file, else the absolute path of the file-to-be.
    std::optional<std::pair<dev_t, ino_t>> inode;
    std::string future_path;
    bool character_device = false;
    // File: the temporary and how to finish it.
    std::string temporary;
    int fd = -1;
    int slot = -1;
    mode_t mode = 0;
    std::optional<std::pair<uid_t, gid_t>> owner;  // of the replaced file

    // Closes and removes the temporary, if any. Throws nothing.
    void discard() {
        if (temporary.empty()) return;
        if (fd >= 0) ::close(fd);
        fd = -1;
        CleanupSignalsBlocked blocked;
        ::unlink(temporary.c_str());
        unregister_live(slot);
        slot = -1;
        temporary.clear();
    }
};

namespace {

// A symbolic link that points nowhere yet: the path it would create.
fs::path follow_dangling_links(const std::string& name) {
    fs::path path = name;
    for (int hops = 0;; ++hops) {
        struct stat link {};
        if (::lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
        if (hops == 40) throw OutputError(name + ": " + reason(ELOOP));
        std::error_code error;
        const fs::path target = fs::read_symlink(path, error);
        if (error) throw OutputError(name + ": cannot read the symbolic link: " + error.message());
        path = target.is_absolute() ? target : path.parent_path() / target;
    }
}

std::string temporary_pattern(const fs::path& destination) {
    const fs::path folder = destination.has_parent_path() ? destination.parent_path() : fs::path(".");
    // ".NAME.XXXXXX" must stay within the system's 255 bytes for a file name.
    std::string hidden(1, '.');
    hidden += destination.filename().string().substr(0, 200);
    hidden += ".XXXXXX";
    return (folder / hidden).string();
}

}  // namespace

OutputSet::OutputSet(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {}

OutputSet::~OutputSet() {
    for (Target& target : targets_) target.discard();
}

bool OutputSet::uses_stdout() const {
    for (const Target& target : targets_) {
        if (target.kind == Target::Kind::Stdout) return true;
    }
    return false;
}

std::size_t OutputSet::add(const std::string& option, const std::string& filename) {
    if (committed_) throw std::logic_error("OutputSet::add after commit");
    if (filename.empty()) throw InputError(option + ": the file name is empty");
    Target target;
    target.option = option;
    target.name = filename;
    if (filename == "-" || filename == "/dev/stdout") {
        if (uses_stdout()) throw InputError(option + ": only one output can be standard output ('-')");
        target.kind = Target::Kind::Stdout;
        targets_.push_back(std::move(target));
        return targets_.size() - 1;
    }

    struct stat info {};
    if (::stat(filename.c_str(), &info) == 0) {
        target.inode = std::make_pair(info.st_dev, info.st_ino);
        if (S_ISDIR(info.st_mode)) throw OutputError(filename + ": is a folder");
        if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) {
            target.kind = Target::Kind::Stream;
            target.character_device = S_ISCHR(info.st_mode);
            target.destination = filename;
        } else if (S_ISREG(info.st_mode)) {
            std::error_code error;
            const fs::path resolved = fs::canonical(filename, error);
            if (error) throw OutputError(filename + ": " + error.message());
            target.destination = resolved.string();
            target.mode = info.st_mode & 0777;
            target.owner = std::make_pair(info.st_uid, info.st_gid);
        } else {
            throw OutputError(filename + ": is not a regular file, a character device or a FIFO");
        }
    } else if (errno == ENOENT) {
        const fs::path destination = follow_dangling_links(filename);
        target.destination = destination.string();
        std::error_code error;
        target.future_path = fs::weakly_canonical(fs::absolute(destination), error).string();
        if (error) target.future_path = fs::absolute(destination).lexically_normal().string();
        target.mode = 0666 & ~current_umask();
    } else {
        throw OutputError(filename + ": " + reason(errno));
    }

    // An output must not be an input, nor another output (a character device may be given twice:
    // /dev/null swallows both).
    if (target.inode && !target.character_device) {
        for (const std::string& input : inputs_) {
            struct stat input_info {};
            if (::stat(input.c_str(), &input_info) == 0 && input_info.st_dev == target.inode->first &&
                input_info.st_ino == target.inode->second) {
                throw InputError(option + " " + filename + ": is the input file " + input);
            }
        }
    }
    for (const Target& other : targets_) {
        const bool same = (target.inode && other.inode && *target.inode == *other.inode && !target.character_device) ||
                          (!target.future_path.empty() && target.future_path == other.future_path);
        if (same) throw InputError(option + " and " + other.option + " name the same file " + filename);
    }

    if (target.kind == Target::Kind::File) {
        std::string pattern = temporary_pattern(target.destination);
        {
            CleanupSignalsBlocked blocked;
            target.fd = ::mkstemp(pattern.data());
            if (target.fd < 0) {
                const int error = errno;
                const fs::path folder = fs::path(target.destination).parent_path();
                throw OutputError(filename + ": cannot create a file in " + (folder.empty() ? std::string(".") : folder.string()) +
                                  ": " + reason(error));
            }
            target.temporary = pattern;
            target.slot = register_live(pattern);
        }
        if (target.slot < 0) {
            target.discard();
            throw OutputError(filename + ": too many outputs or too long a path for the temporary " + pattern);
        }
    }
    targets_.push_back(std::move(target));
    return targets_.size() - 1;
}

void OutputSet::commit(const std::vector<OutputWriter>& writers) {
    if (committed_) throw std::logic_error("OutputSet::commit called twice");
    if (writers.size() != targets_.size()) {
        throw std::invalid_argument("OutputSet::commit: " + std::to_string(writers.size()) + " writers for " +
                                    std::to_string(targets_.size()) + " outputs");
    }
    committed_ = true;
    try {
        // 1. Every file into its temporary, complete and on disk.
        for (std::size_t i = 0; i < targets_.size(); ++i) {
            Target& target = targets_[i];
            if (target.kind != Target::Kind::File) continue;
            OutputStream stream(target.fd, target.name);
            writers[i](stream);
            stream.flush();
            if (target.owner && ::fchown(target.fd, target.owner->first, target.owner->second) != 0) {
                // Not allowed (not root, not the owner's group): the new file is ours, as with any editor.
            }
            if (::fchmod(target.fd, target.mode) != 0) throw OutputError(target.name + ": cannot set its mode: " + reason(errno));
            if (::fsync(target.fd) != 0 && errno != EINVAL) throw OutputError(target.name + ": write failed: " + reason(errno));
            const int fd = target.fd;
            target.fd = -1;
            if (::close(fd) != 0) throw OutputError(target.name + ": write failed: " + reason(errno));
        }
        // 2. The streams, written directly.
        for (std::size_t i = 0; i < targets_.size(); ++i) {
            Target& target = targets_[i];
            if (target.kind == Target::Kind::Stdout) {
                OutputStream stream(STDOUT_FILENO, "standard output");
                writers[i](stream);
                stream.flush();
            } else if (target.kind == Target::Kind::Stream) {
                const int fd = ::open(target.destination.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
                if (fd < 0) throw OutputError(target.name + ": cannot open: " + reason(errno));
                try {
                    OutputStream stream(fd, target.name);
                    writers[i](stream);
                    stream.flush();
                } catch (...) {
                    ::close(fd);
                    throw;
                }
                if (::close(fd) != 0) throw OutputError(target.name + ": write failed: " + reason(errno));
            }
        }
        // 3. The renames, back to back.
        std::string replaced;
        for (Target& target : targets_) {
            if (target.kind != Target::Kind::File) continue;
            CleanupSignalsBlocked blocked;
            if (std::rename(target.temporary.c_str(), target.destination.c_str()) != 0) {
                throw OutputError(target.name + ": cannot rename into place: " + reason(errno) +
                                  (replaced.empty() ? "" : " (already in place:" + replaced + ")"));
            }
            unregister_live(target.slot);
            target.slot = -1;
            target.temporary.clear();
            replaced += " " + target.name;
        }
    } catch (...) {
        for (Target& target : targets_) target.discard();
        throw;
    }
}

void write_file_atomic(const std::string& filename, const std::string& content) {
    OutputSet outputs;
    outputs.add("output", filename);
    outputs.commit({[&content](OutputStream& out) { out.write(content); }});
}

void remove_temporaries_on_signal() {
    for (int signal : kCleanupSignals) {
        struct sigaction previous {};
        if (::sigaction(signal, nullptr, &previous) != 0) continue;
        if ((previous.sa_flags & SA_SIGINFO) || previous.sa_handler != SIG_DFL) continue;  // ignored or handled
        struct sigaction action {};
        action.sa_handler = remove_live_temporaries_and_die;
        action.sa_mask = cleanup_signal_set();
        ::sigaction(signal, &action, nullptr);
    }
}

}  // namespace decas
