#include "Sandbox.h"

#include <fcntl.h>
#include <grp.h>
#include <linux/landlock.h>
#include <poll.h>
#include <pwd.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

namespace dec::grader {
namespace {

// Newer than Debian 12's kernel headers; the values are the kernel's ABI.
#ifndef LANDLOCK_ACCESS_FS_TRUNCATE
#define LANDLOCK_ACCESS_FS_TRUNCATE (1ULL << 14)
#endif
#ifndef LANDLOCK_ACCESS_FS_IOCTL_DEV
#define LANDLOCK_ACCESS_FS_IOCTL_DEV (1ULL << 15)
#endif
#ifndef LANDLOCK_SCOPE_SIGNAL
#define LANDLOCK_SCOPE_SIGNAL (1ULL << 1)
#endif
#ifndef LANDLOCK_SCOPE_ABSTRACT_UNIX_SOCKET
#define LANDLOCK_SCOPE_ABSTRACT_UNIX_SOCKET (1ULL << 0)
#endif

// The ruleset layout of every ABI up to 6 (older kernels read only the fields they know).
struct RulesetAttr {
    std::uint64_t handled_access_fs;
    std::uint64_t handled_access_net;
    std::uint64_t scoped;
};

int landlockAbi()
{
    static const int abi = [] {
        const long v = syscall(SYS_landlock_create_ruleset, nullptr, 0, LANDLOCK_CREATE_RULESET_VERSION);
        return v < 0 ? 0 : static_cast<int>(v);
    }();
    return abi;
}

std::uint64_t handledFileAccess(int abi)
{
    std::uint64_t all = (LANDLOCK_ACCESS_FS_MAKE_SYM << 1) - 1;  // ABI 1: bits 0..12
    if (abi >= 2) all |= LANDLOCK_ACCESS_FS_REFER;
    if (abi >= 3) all |= LANDLOCK_ACCESS_FS_TRUNCATE;
    if (abi >= 5) all |= LANDLOCK_ACCESS_FS_IOCTL_DEV;
    return all;
}

std::size_t rulesetSize(int abi)
{
    if (abi >= 6) return sizeof(RulesetAttr);
    if (abi >= 4) return offsetof(RulesetAttr, scoped);
    return offsetof(RulesetAttr, handled_access_net);
}

// Adds a path rule; paths that do not exist on this system are skipped.
void allow(int ruleset, const char* path, std::uint64_t access)
{
    const int fd = open(path, O_PATH | O_CLOEXEC);
    if (fd < 0) return;
    struct stat info {};
    if (fstat(fd, &info) == 0 && !S_ISDIR(info.st_mode))
        access &= LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_WRITE_FILE | LANDLOCK_ACCESS_FS_READ_FILE |
                  LANDLOCK_ACCESS_FS_TRUNCATE;
    landlock_path_beneath_attr rule{};
    rule.allowed_access = access;
    rule.parent_fd = fd;
    syscall(SYS_landlock_add_rule, ruleset, LANDLOCK_RULE_PATH_BENEATH, &rule, 0);
    close(fd);
}

// In the child, before exec: the runner may read the system libraries, execute only itself
// (and the dynamic loader), and do anything inside its scratch directory; `access` adds to that.
bool restrictFileSystem(const std::string& executable, const std::string& scratch, const SandboxAccess& access)
{
    const int abi = landlockAbi();
    if (abi <= 0) return false;
    RulesetAttr attr{};
    attr.handled_access_fs = handledFileAccess(abi);
    if (abi >= 6) attr.scoped = LANDLOCK_SCOPE_SIGNAL | LANDLOCK_SCOPE_ABSTRACT_UNIX_SOCKET;
    const int ruleset = static_cast<int>(syscall(SYS_landlock_create_ruleset, &attr, rulesetSize(abi), 0));
    if (ruleset < 0) return false;
    const std::uint64_t read = LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_READ_DIR;
    for (const char* path : {"/usr", "/etc", "/sys/devices/system/cpu", "/proc/self", "/dev/null", "/dev/urandom"})
        allow(ruleset, path, read);
    for (const char* path : {"/lib", "/lib64", "/usr/lib", "/usr/lib64", "/lib32", "/usr/libexec"})
        allow(ruleset, path, read | LANDLOCK_ACCESS_FS_EXECUTE);
    allow(ruleset, executable.c_str(), LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_EXECUTE);
    for (const std::string& path : access.readable) allow(ruleset, path.c_str(), read);
    for (const std::string& path : access.executable) allow(ruleset, path.c_str(), read | LANDLOCK_ACCESS_FS_EXECUTE);
    allow(ruleset, scratch.c_str(), attr.handled_access_fs & ~LANDLOCK_ACCESS_FS_EXECUTE);
    const bool ok = syscall(SYS_landlock_restrict_self, ruleset, 0) == 0;
    close(ruleset);
    return ok;
}

void limit(int resource, rlim_t soft, rlim_t hard)
{
    const rlimit r{soft, hard};
    setrlimit(resource, &r);
}

std::string readCapped(const std::string& path, std::size_t cap)
{
    std::ifstream in(path, std::ios::binary);
    std::string text(cap, '\0');
    in.read(text.data(), static_cast<std::streamsize>(cap));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (in.gcount() == static_cast<std::streamsize>(cap) && in.peek() != EOF) text += "\n[... output truncated]";
    return text;
}

struct Unprivileged {
    bool active = false;
    uid_t uid = 0;
    gid_t gid = 0;
};

// When the judge is root (as on Gradescope), runners run as `nobody`. Looked up once: getpwnam
// is not thread-safe and batch grading starts runners from several threads.
Unprivileged unprivilegedUser()
{
    static const Unprivileged user = [] {
        Unprivileged u;
        if (geteuid() != 0) return u;
        if (const passwd* pw = getpwnam("nobody")) {
            u.active = true;
            u.uid = pw->pw_uid;
            u.gid = pw->pw_gid;
        }
        return u;
    }();
    return user;
}

// Everything the child needs, prepared by the parent: the child shares the parent's memory
// until it calls exec (see startChild), so it must not allocate, lock or write anything but
// its own stack.
struct ChildPlan {
    const std::string* executable = nullptr;
    char* const* args = nullptr;
    char* const* env = nullptr;
    const std::string* scratch = nullptr;
    const char* outPath = nullptr;
    const char* errPath = nullptr;
    const SandboxAccess* access = nullptr;
    Unprivileged user;
    rlim_t cpu = 0, memory = 0, fileSize = 0;
    int reportPipe = -1;
    sigset_t parentMask{};
};

// Reports the failed step and errno through the pipe, with no formatting that could allocate.
[[noreturn]] void childFail(int pipe, const char* step)
{
    const char* reason = strerrordesc_np(errno);
    char message[256];
    std::size_t n = 0;
    for (const char* part : {step, ": ", reason ? reason : "unknown error"})
        for (; *part && n < sizeof message; ++part) message[n++] = *part;
    (void)!write(pipe, message, n);
    _exit(127);
}

// The child between clone and exec. Privileges are dropped with raw system calls: glibc's
// setuid would ask every thread of the (shared) process to change its ids, the judge's too.
int childMain(void* argument)
{
    const ChildPlan& plan = *static_cast<const ChildPlan*>(argument);
    const int report = plan.reportPipe;
    for (int sig = 1; sig < NSIG; ++sig) {  // the judge's handlers must not run in here
        struct sigaction current {};
        if (sigaction(sig, nullptr, &current) == 0 && current.sa_handler != SIG_IGN && current.sa_handler != SIG_DFL)
            signal(sig, SIG_DFL);
    }
    if (setsid() < 0) childFail(report, "setsid");
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (chdir(plan.scratch->c_str()) != 0) childFail(report, "chdir");
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(plan.outPath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(plan.errPath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) childFail(report, "open output files");
    if (plan.user.active && (fchown(out, plan.user.uid, plan.user.gid) != 0 || fchown(err, plan.user.uid, plan.user.gid) != 0))
        childFail(report, "chown output files");
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    // Every inherited descriptor but the report pipe: two close_range calls, since one
    // close() per possible descriptor costs milliseconds of system calls in a virtual machine.
    const unsigned keep = static_cast<unsigned>(report);
    if ((keep > 3 && close_range(3, keep - 1, 0) != 0) || close_range(keep + 1, ~0U, 0) != 0) {
        for (int fd = 3; fd < 4096; ++fd)
            if (fd != report) close(fd);
    }
    if (plan.user.active) {
        if (syscall(SYS_setgroups, 0, nullptr) != 0 || syscall(SYS_setgid, plan.user.gid) != 0 ||
            syscall(SYS_setuid, plan.user.uid) != 0)
            childFail(report, "drop privileges");
    }
    limit(RLIMIT_CPU, plan.cpu, plan.cpu + 1);
    limit(RLIMIT_AS, plan.memory, plan.memory);
    limit(RLIMIT_FSIZE, plan.fileSize, plan.fileSize);
    limit(RLIMIT_CORE, 0, 0);
    limit(RLIMIT_NOFILE, 64, 64);
    if (geteuid() != 0 && !plan.access->allowProcesses) limit(RLIMIT_NPROC, 0, 0);  // no fork, no threads (root ignores it)
    prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
    restrictFileSystem(*plan.executable, *plan.scratch, *plan.access);
    sigprocmask(SIG_SETMASK, &plan.parentMask, nullptr);
    execve(plan.executable->c_str(), plan.args, plan.env);
    childFail(report, "exec");
}

// Starts the child in the parent's memory (CLONE_VM) and suspends the calling thread until the
// child has called exec or exited (CLONE_VFORK), as posix_spawn does: no page tables are copied
// and no copy-on-write faults follow, which is most of what a fork costs the judge. Signals are
// blocked meanwhile so that no handler runs on the child's stack. Returns the pid or -1.
pid_t startChild(ChildPlan& plan)
{
    constexpr std::size_t stackBytes = 256 * 1024;
    void* stack = mmap(nullptr, stackBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
    if (stack == MAP_FAILED) return -1;
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &plan.parentMask);
    const pid_t pid = clone(childMain, static_cast<char*>(stack) + stackBytes, CLONE_VM | CLONE_VFORK | SIGCHLD, &plan);
    const int cloneError = errno;
    pthread_sigmask(SIG_SETMASK, &plan.parentMask, nullptr);
    munmap(stack, stackBytes);
    errno = cloneError;
    return pid;
}

}  // namespace

std::string sandboxCapabilities()
{
    std::string s = landlockAbi() > 0 ? "landlock ABI " + std::to_string(landlockAbi()) : "no landlock (file system not isolated)";
    const Unprivileged u = unprivilegedUser();
    s += u.active ? ", runners as nobody" : (geteuid() == 0 ? ", runners as root (no nobody user)" : ", runners as the current user");
    s += ", no new processes, CPU/memory/file limits";
    return s;
}

bool fileSystemIsolated() { return landlockAbi() > 0; }

SandboxAccess compilerAccess(std::vector<std::string> readable, const std::string& scratch)
{
    SandboxAccess access;
    access.allowProcesses = true;
    access.readable = std::move(readable);
    access.executable = {"/usr/bin", "/bin"};
    access.environment = {"TMPDIR=" + scratch};
    return access;
}

SandboxResult runSandboxed(const std::vector<std::string>& argv, const std::string& scratch, const SandboxLimits& limits,
                           const SandboxAccess& access)
{
    SandboxResult result;
    landlockAbi();  // determined here, not in the child (the judge may have other threads)
    const Unprivileged user = access.keepUser ? Unprivileged{} : unprivilegedUser();
    if (user.active && chown(scratch.c_str(), user.uid, user.gid) != 0) {
        result.startError = "cannot hand the scratch directory to nobody: " + std::string(strerror(errno));
        return result;
    }
    const std::string outPath = scratch + "/stdout.txt", errPath = scratch + "/stderr.txt";
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<std::string> environment = {"PATH=/usr/bin:/bin", "LANG=C", "OPENBLAS_NUM_THREADS=1", "OMP_NUM_THREADS=1",
                                            "HOME=" + scratch};
    environment.insert(environment.end(), access.environment.begin(), access.environment.end());
    std::vector<char*> env;
    for (const std::string& e : environment) env.push_back(const_cast<char*>(e.c_str()));
    env.push_back(nullptr);
    const rlim_t cpu = static_cast<rlim_t>(std::ceil(limits.cpuSeconds));
    const rlim_t memory = static_cast<rlim_t>(limits.memoryMegabytes) << 20;
    const rlim_t fileSize = static_cast<rlim_t>(limits.fileMegabytes) << 20;

    int report[2];
    if (pipe2(report, O_CLOEXEC) != 0) {
        result.startError = std::string("pipe: ") + strerror(errno);
        return result;
    }
    ChildPlan plan;
    plan.executable = &argv[0];
    plan.args = args.data();
    plan.env = env.data();
    plan.scratch = &scratch;
    plan.outPath = outPath.c_str();
    plan.errPath = errPath.c_str();
    plan.access = &access;
    plan.user = user;
    plan.cpu = cpu;
    plan.memory = memory;
    plan.fileSize = fileSize;
    plan.reportPipe = report[1];
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = startChild(plan);
    if (pid < 0) {
        result.startError = std::string("clone: ") + strerror(errno);
        close(report[0]);
        close(report[1]);
        return result;
    }
    close(report[1]);

    // Wait for the child with a wall-clock limit; a pidfd wakes us the moment it exits.
    const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
    const auto deadline = start + std::chrono::duration<double>(limits.wallSeconds);
    int status = 0;
    rusage usage{};
    bool timedOut = false;
    for (;;) {
        const pid_t done = wait4(pid, &status, WNOHANG, &usage);
        if (done == pid) break;
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline) {
            timedOut = true;
            kill(-pid, SIGKILL);
            kill(pid, SIGKILL);
            wait4(pid, &status, 0, &usage);
            break;
        }
        const int waitMs = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count()) + 1;
        if (pidfd >= 0) {
            pollfd p{pidfd, POLLIN, 0};
            poll(&p, 1, std::min(waitMs, 1000));
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(std::min(waitMs, 2)));
        }
    }
    kill(-pid, SIGKILL);  // anything the runner left in its group
    if (pidfd >= 0) close(pidfd);
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    result.maxRssKilobytes = usage.ru_maxrss;

    char message[256] = {0};
    const ssize_t n = read(report[0], message, sizeof message - 1);
    close(report[0]);
    if (n > 0) {
        result.ending = SandboxResult::Ending::StartFailed;
        result.startError = std::string(message, static_cast<std::size_t>(n));
        return result;
    }
    if (timedOut) {
        result.ending = SandboxResult::Ending::WallTimeout;
    } else if (WIFSIGNALED(status)) {
        result.ending = SandboxResult::Ending::Signalled;
        result.code = WTERMSIG(status);
    } else {
        result.ending = SandboxResult::Ending::Exited;
        result.code = WEXITSTATUS(status);
    }
    result.capturedStdout = readCapped(outPath, limits.capturedBytes);
    result.capturedStderr = readCapped(errPath, limits.capturedBytes);
    return result;
}

}  // namespace dec::grader
