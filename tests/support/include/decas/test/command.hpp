// command.hpp -- for the tests that drive the built `decas` binary: run a shell command and
// keep its exit status and output, read a file whole.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace decas::test {

struct CommandResult {
    int status = -1;     // exit status; -1 when the command did not exit normally
    std::string output;  // what it wrote to its standard output (redirect stderr to see it too)
};

// Runs `command` through the shell (popen).
inline CommandResult run_command(const std::string& command) {
    CommandResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
    const int raw = pclose(pipe);
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return result;
}

// The whole file as text ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace decas::test
