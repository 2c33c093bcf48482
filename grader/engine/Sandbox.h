#pragma once
// Starting a runner under limits. The child gets its own session and process group, a scratch
// directory as its working directory and its only writable place, CPU, memory, file-size and
// process limits, no new processes, an unprivileged user when the judge runs as root, and —
// where the kernel offers Landlock — no access to the file system beyond the system libraries,
// its own executable and the scratch directory (so it cannot read solutions/ or the specs, run
// another program, or signal the judge). The judge waits with a wall-clock limit and kills the
// whole process group afterwards.

#include <string>
#include <vector>

namespace dec::grader {

struct SandboxLimits {
    double wallSeconds = 20.0;
    double cpuSeconds = 20.0;
    long memoryMegabytes = 2048;   // address space
    long fileMegabytes = 256;      // largest file the runner may write
    std::size_t capturedBytes = 8192;  // of stdout and of stderr, kept for the report
};

struct SandboxResult {
    enum class Ending { Exited, Signalled, WallTimeout, StartFailed };
    Ending ending = Ending::StartFailed;
    int code = 0;  // exit status or signal number
    double wallSeconds = 0.0;
    double cpuSeconds = 0.0;
    long maxRssKilobytes = 0;
    std::string capturedStdout, capturedStderr;  // truncated
    std::string startError;                      // when StartFailed
};

// What the sandbox could enforce on this system, for the report ("landlock ABI 6, uid nobody").
std::string sandboxCapabilities();
// Whether the kernel restricts a sandboxed program's file system access (Landlock).
bool fileSystemIsolated();

// What a sandboxed program may do beyond a runner's rights (read the system libraries, execute
// only itself, start no process). The compiler of batch grading needs more, and no more than that.
struct SandboxAccess {
    bool allowProcesses = false;          // fork and exec (a compiler driver starts cc1plus, as, ld)
    bool keepUser = false;                // stay root instead of becoming nobody (the linker, which
                                          // reads reference objects that nobody may not)
    std::vector<std::string> readable;    // extra trees or files it may read
    std::vector<std::string> executable;  // extra trees or files whose programs it may run
    std::vector<std::string> environment; // extra VAR=value entries
};

// The toolchain's rights: run the programs in /usr/bin and /bin, read `readable` (include
// folders, object files), keep temporary files in the scratch directory.
SandboxAccess compilerAccess(std::vector<std::string> readable, const std::string& scratch);

// Runs `argv` (argv[0] an absolute path to the executable) in `scratch`, which must exist.
SandboxResult runSandboxed(const std::vector<std::string>& argv, const std::string& scratch, const SandboxLimits& limits,
                           const SandboxAccess& access = {});

}  // namespace dec::grader
