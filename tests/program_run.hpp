#pragma once
// Runs one of our programs as a user would, from a shell, with a clean language environment
// plus `env` (e.g. "SITEWALK_LANG=es"), and keeps its exit code and output.
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace sitewalk::test {

struct ProgramRun {
    int rc = -1;
    std::string out;  // stdout, or stdout and stderr together
};

inline ProgramRun runProgram(const std::string& program, const std::string& env, const std::string& args,
                             bool with_stderr = true) {
    const std::string cmd = "env -u SITEWALK_LANG -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C.UTF-8 " + env + " '" +
                            program + "' " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
    ProgramRun r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    const int status = pclose(pipe);
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline bool has(const ProgramRun& r, const std::string& text) { return r.out.find(text) != std::string::npos; }

}  // namespace sitewalk::test
