// io.hpp -- file helpers: whole-file reads, and outputs written all together or not at all.
//
// Errors: read_text_file throws InputError. OutputSet::add throws InputError for a name that
// cannot be an output (empty, a second "-", the file of an input or of another output) and
// OutputError when the output cannot be prepared (missing folder, permission, a folder or a
// block device in the way). OutputStream::write, OutputSet::commit and write_file_atomic throw
// OutputError naming the path and the system's reason. docs/errors.md, "Outputs".
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace decas {

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& filename);

// The bytes of one output, buffered; a failed write throws OutputError (path and reason).
class OutputStream {
public:
    OutputStream(int fd, std::string name);
    OutputStream(const OutputStream&) = delete;
    OutputStream& operator=(const OutputStream&) = delete;

    void write(std::string_view bytes);
    void flush();

private:
    int fd_;
    std::string name_;
    std::string buffer_;
};

using OutputWriter = std::function<void(OutputStream&)>;

// The outputs of one command, written all together or not at all:
//  * a regular file, or a new one, is written to a temporary `.NAME.XXXXXX` beside it, and all
//    temporaries are renamed into place only once every output is complete; on any failure
//    they are removed and the old files stay as they were;
//  * a symbolic link is followed: its target is replaced (atomically), the link stays;
//  * "-" is standard output; a character device (/dev/null) or a FIFO is opened and written
//    directly, with no temporary, after every temporary is complete and before the renames
//    (what went into a stream cannot be taken back if a later step fails);
//  * a new file gets mode 0666 & ~umask; a replaced file keeps its permission bits and, where
//    the system allows, its owner and group.
// The temporaries are created by add(), so that a missing folder or a permission problem shows
// before any long work. Until commit() they are registered for remove_temporaries_on_signal()
// and removed by the destructor.
class OutputSet {
public:
    // `inputs`: the files the command reads; no output may be one of them.
    explicit OutputSet(std::vector<std::string> inputs = {});
    ~OutputSet();
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;

    // Adds the output `filename`; `option` names it in messages (e.g. "--steps"). Returns the
    // index of its writer in commit(). Throws InputError or OutputError (see the top).
    std::size_t add(const std::string& option, const std::string& filename);

    // Writes every output with its writer (writers[i] for the i-th add()), then renames the
    // temporaries into place. Throws OutputError; std::invalid_argument when the number of
    // writers is not the number of outputs, std::logic_error when called twice.
    void commit(const std::vector<OutputWriter>& writers);

    // Whether one of the outputs is standard output ("-").
    bool uses_stdout() const;

    struct Target;  // one output (io.cpp)

private:
    std::vector<std::string> inputs_;
    std::vector<Target> targets_;
    bool committed_ = false;
};

// Writes `content` to `filename` as a one-output OutputSet: a reader sees the old file or the
// complete new one. Throws InputError (empty name) or OutputError (path and reason).
void write_file_atomic(const std::string& filename, const std::string& content);

// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE (those not ignored and not
// already handled) that remove the live temporaries of every OutputSet and then end the process
// by the same signal. For programs (the decas command); a library never installs them itself.
void remove_temporaries_on_signal();

// A scratch file or folder of a library's own (the LinuxCNC reader's temporary folder and the
// files in it) that those handlers remove too while the object lives: files first, then
// folders (rmdir: a folder goes once it is empty). Registering throws nothing; when the table
// is full or the path too long the path is simply not removed by a signal.
class SignalTemporary {
public:
    explicit SignalTemporary(const std::string& path);
    ~SignalTemporary();
    SignalTemporary(const SignalTemporary&) = delete;
    SignalTemporary& operator=(const SignalTemporary&) = delete;

private:
    int slot_ = -1;
};

}  // namespace decas
