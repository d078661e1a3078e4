// Running the soildem binary from a test: its exit status (or 128 + signal, or 124 when killed at the time
// limit) and its stderr. Used by the input fuzz and the kill-and-resume tests.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace soildem::test {

struct Answer {
    int code = -1;      ///< exit status, 128 + signal, or 124 after the time limit
    std::string err;    ///< stderr
    double seconds = 0;
};

/// Runs `binary args...` with stdout to `out_file` (default /dev/null) and stderr to `err_file`; after `limit`
/// seconds it is sent SIGKILL (code 124 when `limit_is_failure`, else 128 + 9: a kill the caller planned).
inline Answer spawn(const std::string& binary, const std::vector<std::string>& args, const std::filesystem::path& err_file,
                    double limit = 5, bool limit_is_failure = true, const std::filesystem::path& out_file = "/dev/null") {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> all{binary};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    setenv("OMP_WAIT_POLICY", "passive", 1);  // soildem re-execs itself without it
    pid_t pid;
    const auto t0 = std::chrono::steady_clock::now();
    Answer a;
    const int started = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (started != 0) return a;
    int status = 0;
    bool killed = false;
    for (;;) {
        if (waitpid(pid, &status, WNOHANG) == pid) break;
        if (std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(limit)) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            killed = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (killed && limit_is_failure) a.code = 124;
    else a.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::ifstream in(err_file);
    std::ostringstream s;
    s << in.rdbuf();
    a.err = s.str();
    return a;
}

}  // namespace soildem::test
