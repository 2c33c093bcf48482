#include "SubmissionBuild.h"

#include "Sandbox.h"

#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

namespace dec::grader {
namespace {

constexpr std::size_t kMaxSourceBytes = 4u << 20;  // a unit file larger than this is not source code
constexpr int kMaxDepth = 12;
constexpr int kMaxEntries = 50000;

bool makeDirectory(const std::string& path) { return mkdir(path.c_str(), 0711) == 0 || errno == EEXIST; }

// The bytes of a regular file, read without following a symbolic link; false for anything else.
bool readRegularFile(const std::string& path, std::string& bytes)
{
    const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return false;
    struct stat info {};
    const bool regular = fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_nlink == 1 &&
                         static_cast<std::size_t>(info.st_size) <= kMaxSourceBytes;
    bytes.clear();
    if (regular) {
        char buffer[65536];
        for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) bytes.append(buffer, static_cast<std::size_t>(n));
    }
    close(fd);
    return regular && bytes.size() <= kMaxSourceBytes;
}

bool writeFile(const std::string& path, const std::string& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    return static_cast<bool>(out);
}

// Every regular file under `dir` (relative paths), not descending into symbolic links or hidden folders.
void listFiles(const std::string& dir, const std::string& relative, int depth, std::vector<std::string>& out, int& entries,
               std::vector<std::string>& notes)
{
    if (depth > kMaxDepth) return;
    DIR* d = opendir(dir.c_str());
    if (!d) return;
    while (const dirent* e = readdir(d)) {
        const std::string name = e->d_name;
        if (name == "." || name == "..") continue;
        if (++entries > kMaxEntries) break;
        const std::string path = dir + "/" + name, rel = relative.empty() ? name : relative + "/" + name;
        struct stat info {};
        if (lstat(path.c_str(), &info) != 0) continue;
        if (S_ISLNK(info.st_mode)) {
            if (name.size() > 4 && name.substr(name.size() - 4) == ".cpp") notes.push_back(rel + " is a symbolic link: ignored");
            continue;
        }
        if (S_ISDIR(info.st_mode)) {
            if (name[0] != '.' && name != "__MACOSX") listFiles(path, rel, depth + 1, out, entries, notes);
        } else if (S_ISREG(info.st_mode)) {
            out.push_back(rel);
        }
    }
    closedir(d);
}

bool endsWith(const std::string& s, const std::string& tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string folderOf(const std::string& path)
{
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

SandboxLimits toolLimits(double seconds)
{
    SandboxLimits limits;
    limits.wallSeconds = seconds;
    limits.cpuSeconds = seconds;
    limits.memoryMegabytes = 4096;
    limits.fileMegabytes = 512;
    limits.capturedBytes = 65536;
    return limits;
}

// Runs the compiler or linker in the sandbox; "" on success, else its errors. The compiler runs
// as nobody when the judge is root; the linker keeps the judge's user, for the reference objects
// may be readable by root alone (as on Gradescope), but still reads only `readable`.
std::string runTool(const std::vector<std::string>& argv, const std::string& scratch, std::vector<std::string> readable, double seconds,
                    const std::string& output, const char* what)
{
    SandboxAccess access = compilerAccess(std::move(readable), scratch);
    access.keepUser = std::string(what) == "linker";
    const SandboxResult r = runSandboxed(argv, scratch, toolLimits(seconds), access);
    struct stat info {};
    const bool produced = stat(output.c_str(), &info) == 0 && info.st_size > 0;
    if (r.ending == SandboxResult::Ending::Exited && r.code == 0 && produced) return {};
    if (r.ending == SandboxResult::Ending::StartFailed) return std::string("could not start the ") + what + ": " + r.startError;
    if (r.ending == SandboxResult::Ending::WallTimeout || (r.ending == SandboxResult::Ending::Signalled && r.cpuSeconds >= seconds))
        return std::string("the ") + what + " did not finish within " + std::to_string(static_cast<int>(seconds)) + " s";
    std::string errors = firstErrors(r.capturedStderr + r.capturedStdout, scratch + "/");
    if (errors.empty()) errors = std::string("the ") + what + " failed (" + (r.ending == SandboxResult::Ending::Signalled ? "signal " : "status ") +
                                 std::to_string(r.code) + ") without saying why";
    return errors;
}

}  // namespace

void removeTree(const std::string& path)
{
    nftw(path.c_str(), [](const char* p, const struct stat*, int, FTW*) { return remove(p); }, 16, FTW_DEPTH | FTW_PHYS);
}

std::string firstErrors(const std::string& output, const std::string& prefix, std::size_t maxLines)
{
    std::istringstream in(output);
    std::vector<std::string> lines;
    bool started = false;
    std::size_t errors = 0, shownErrors = 0;
    for (std::string line; std::getline(in, line);) {
        for (std::size_t at; !prefix.empty() && (at = line.find(prefix)) != std::string::npos;) line.erase(at, prefix.size());
        bool isError = false;
        for (const char* marker : {"error:", "Error:", "undefined reference", "multiple definition"})
            if (line.find(marker) != std::string::npos) isError = true;
        if (isError) ++errors;
        if (!started && !isError) continue;  // "In file included from", "In function" lines before the first error
        started = true;
        if (lines.size() < maxLines) {
            std::string clean;
            for (char c : line.substr(0, 300)) clean += (c == '\t' || (c >= 32 && c < 127)) ? c : '?';
            lines.push_back(clean);
            if (isError) ++shownErrors;
        }
    }
    std::string text;
    for (const std::string& l : lines) text += l + "\n";
    if (errors > shownErrors) text += "(" + std::to_string(errors - shownErrors) + " more errors)\n";
    return text;
}

std::map<std::string, SubmittedFile> findUnitFiles(const std::string& submission, const GraderKit& kit, const std::string& stubDir,
                                                   std::vector<std::string>& notes)
{
    std::vector<std::string> files;
    int entries = 0;
    listFiles(submission, "", 0, files, entries, notes);
    if (entries > kMaxEntries) notes.push_back("the submission has more than " + std::to_string(kMaxEntries) + " entries; the rest was not looked at");
    std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
        return a.size() != b.size() ? a.size() < b.size() : a < b;  // the shortest path first
    });
    std::map<std::string, SubmittedFile> found;
    for (const KitUnit& unit : kit.units) {
        const std::string name = unit.file + ".cpp";
        std::vector<std::string> inChapter, anywhere;
        for (const std::string& f : files) {
            if (f == unit.chapter + "/" + name || endsWith(f, "/" + unit.chapter + "/" + name)) inChapter.push_back(f);
            else if (f == name || endsWith(f, "/" + name)) anywhere.push_back(f);
        }
        const std::vector<std::string>& candidates = inChapter.empty() ? anywhere : inChapter;
        if (candidates.empty()) continue;
        const std::string chosen = candidates.front();
        if (candidates.size() > 1) notes.push_back(name + " appears " + std::to_string(candidates.size()) + " times; graded " + chosen);
        std::string bytes, stub;
        if (!readRegularFile(submission + "/" + chosen, bytes)) {
            notes.push_back(chosen + " is not a regular file of at most 4 MB: ignored");
            continue;
        }
        if (readRegularFile(stubDir + "/" + unit.chapter + "/" + name, stub) && stub == bytes) {
            notes.push_back(chosen + " is the unchanged stub");
            continue;
        }
        found[unit.id] = {submission + "/" + chosen, chosen};
    }
    return found;
}

SubmissionBuild buildSubmission(const std::string& submission, const GraderKit& kit, const BuildRequest& request)
{
    SubmissionBuild build;
    build.binDir = request.buildDir + "/bin";
    makeDirectory(build.binDir);
    build.files = findUnitFiles(submission, kit, kit.sourceDir + "/assignments", build.notes);

    // Compile the units that matter: all held ones when cumulative, else those under test.
    std::vector<std::string> toCompile;
    for (const auto& [id, file] : build.files)
        if (request.cumulative || request.unitsUnderTest.count(id)) toCompile.push_back(id);
    std::map<std::string, std::string> objects;
    std::mutex lock;
    std::atomic<std::size_t> next{0};
    auto compileWorker = [&] {
        for (std::size_t i; (i = next++) < toCompile.size();) {
            const KitUnit& unit = *kit.unit(toCompile[i]);
            const SubmittedFile& file = build.files.at(unit.id);
            const std::string scratch = request.buildDir + "/unit-" + unit.id;
            const std::string sourceDir = scratch + "/" + unit.chapter;
            makeDirectory(scratch);
            makeDirectory(sourceDir);
            chmod(sourceDir.c_str(), 0755);
            // The unit file and the headers beside it, copied (links are never followed).
            std::string bytes, problem;
            readRegularFile(file.path, bytes);
            writeFile(sourceDir + "/" + unit.file + ".cpp", bytes);
            std::vector<std::string> siblings;
            int entries = 0;
            std::vector<std::string> ignored;
            listFiles(folderOf(file.path), "", kMaxDepth, siblings, entries, ignored);
            for (const std::string& s : siblings)
                if ((endsWith(s, ".h") || endsWith(s, ".hpp")) && readRegularFile(folderOf(file.path) + "/" + s, bytes))
                    writeFile(sourceDir + "/" + s, bytes);
            const std::string object = scratch + "/" + unit.file + ".o";
            std::vector<std::string> argv = {kit.compiler};
            argv.insert(argv.end(), kit.compileArguments.begin(), kit.compileArguments.end());
            for (const char* extra : {"-fdiagnostics-color=never", "-fmax-errors=10"}) argv.push_back(extra);
            for (const std::string& a : {std::string("-o"), object, std::string("-c"), sourceDir + "/" + unit.file + ".cpp"}) argv.push_back(a);
            problem = runTool(argv, scratch, kit.includeDirs, request.compileSeconds, object, "compiler");
            std::lock_guard<std::mutex> guard(lock);
            if (problem.empty()) objects[unit.id] = object;
            else build.failures[unit.id] = "does not compile:\n" + problem;
        }
    };
    std::vector<std::thread> workers;
    for (int j = 0; j < std::max(1, request.jobs) && static_cast<std::size_t>(j) < toCompile.size(); ++j) workers.emplace_back(compileWorker);
    for (std::thread& t : workers) t.join();

    // Link a runner: the task objects, one object per unit, the libraries.
    auto link = [&](const std::string& name, auto choose) -> std::string {
        const std::string scratch = request.buildDir + "/link-" + name;
        makeDirectory(scratch);
        const std::string output = scratch + "/" + name;
        std::vector<std::string> argv = {kit.compiler};
        argv.insert(argv.end(), kit.linkFlags.begin(), kit.linkFlags.end());
        argv.insert(argv.end(), kit.taskObjects.begin(), kit.taskObjects.end());
        std::vector<std::string> readable = kit.linkInputs();
        for (const KitUnit& unit : kit.units) {
            const std::string object = choose(unit);
            argv.push_back(object);
            if (objects.count(unit.id)) readable.push_back(object);
        }
        argv.push_back("-o");
        argv.push_back(output);
        argv.insert(argv.end(), kit.libraries.begin(), kit.libraries.end());
        std::string problem = runTool(argv, scratch, readable, request.compileSeconds, output, "linker");
        if (problem.empty() && std::rename(output.c_str(), (build.binDir + "/" + name).c_str()) != 0) problem = "cannot move the runner into place";
        return problem;
    };
    const bool prebuilt = !kit.prebuiltRunners.empty();
    if (request.cumulative) {
        if (!objects.empty() || !prebuilt) {
            build.studentRunnerFailure = link("grade-runner-student", [&](const KitUnit& u) {
                return objects.count(u.id) ? objects.at(u.id) : u.stubObject;
            });
            if (!build.studentRunnerFailure.empty()) build.studentRunnerFailure = "does not link:\n" + build.studentRunnerFailure;
        }
        return build;
    }
    if (!kit.haveSolutions) return build;
    for (const std::string& id : request.unitsUnderTest) {
        if (build.failures.count(id) || (prebuilt && !objects.count(id))) continue;  // the main build's runner is the stub's
        const std::string problem = link("grade-runner-isolated-" + id, [&](const KitUnit& u) {
            if (u.id != id) return u.referenceObject;
            return objects.count(u.id) ? objects.at(u.id) : u.stubObject;
        });
        if (!problem.empty()) build.failures[id] = "does not link with the rest of the project:\n" + problem;
    }
    return build;
}

}  // namespace dec::grader
