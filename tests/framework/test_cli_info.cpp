// `dec info` on malformed files: exit status 1 (never a signal, never a hang), nothing on stdout
// and exactly one stderr line naming the file and line. On good files: the right topology,
// including meshes made here (genus 3, several boundary loops, rough, skinny).

#include "MeshInvariants.h"
#include "TestSupport.h"
#include "test_halfedge_shapes.h"
#include "test_loader_support.h"

#include <dec/MeshIO.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

using namespace dec;

namespace {

struct Run {
    bool exited = false;     // ended by exit(), not by a signal
    int status = -1;         // its exit status
    int signal = 0;          // the signal that ended it, if any
    bool timedOut = false;   // killed by us after the deadline
    std::string out, err;
};

std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs `dec ARGS...` with stdout and stderr captured, killing it after `seconds`.
Run runDec(const std::vector<std::string>& args, double seconds = 60.0)
{
    const std::string program = std::string(DEC_BINARY_DIR) + "/bin/dec";
    REQUIRE(access(program.c_str(), X_OK) == 0);
    const std::string outPath = test::scratchPath("dec.stdout"), errPath = test::scratchPath("dec.stderr");
    std::vector<std::string> argv = {program};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);

    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int in = open("/dev/null", O_RDONLY);
        if (out < 0 || err < 0 || in < 0) _exit(120);
        dup2(in, 0);
        dup2(out, 1);
        dup2(err, 2);
        execv(program.c_str(), cargv.data());
        _exit(121);
    }
    Run run;
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            run.timedOut = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    run.exited = WIFEXITED(status);
    run.status = run.exited ? WEXITSTATUS(status) : -1;
    run.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    run.out = slurp(outPath);
    run.err = slurp(errPath);
    return run;
}

// A refused file: status 1, no signal, nothing on stdout, one stderr line "FILE:LINE: ...".
void checkRefused(const Run& run, const std::string& path, long line, const std::vector<std::string>& phrases)
{
    INFO("stderr: " << run.err);
    INFO("stdout: " << run.out);
    CHECK_FALSE(run.timedOut);
    CHECK(run.signal == 0);
    REQUIRE(run.exited);
    CHECK(run.status == 1);
    CHECK(run.out.empty());
    REQUIRE(!run.err.empty());
    CHECK(run.err.back() == '\n');
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    const std::string message = run.err.substr(0, run.err.size() - 1);
    const long named = test::messageLine(message, path);
    if (line == -1) CHECK(test::isMoebiusFaceLine(named));
    else CHECK(named == line);
    for (const std::string& phrase : phrases) CHECK(message.find(phrase) != std::string::npos);
}

nlohmann::json infoJson(const std::string& path, bool triangulate = false)
{
    std::vector<std::string> args = {"info", path, "--json"};
    if (triangulate) args.push_back("--triangulate");
    const Run run = runDec(args);
    INFO("stderr: " << run.err);
    REQUIRE(run.exited);
    REQUIRE(run.status == 0);
    CHECK(run.err.empty());
    return nlohmann::json::parse(run.out);
}

void writeSoup(const test::Soup& s, const std::string& path) { writeOBJ(Mesh(s.positions, s.triangles), path); }

}  // namespace

TEST_CASE("dec info refuses every malformed file with status 1 and one stderr line", "[cli][validation]")
{
    for (const test::MalformedCase& c : test::malformedCases()) {
        SECTION(c.file)
        {
            const std::string path = test::dataPath(c.file);
            std::vector<std::string> args = {"info", path};
            if (c.triangulate) args.push_back("--triangulate");
            checkRefused(runDec(args), path, c.line, c.phrases);
        }
    }
}

TEST_CASE("dec info refuses files it cannot read and does not hang", "[cli][validation]")
{
    SECTION("missing")
    {
        const std::string path = test::dataPath("no_such_file.obj");
        checkRefused(runDec({"info", path}), path, 0, {"No such file"});
    }
    SECTION("a directory")
    {
        const std::string path = test::sourcePath("tests/data");
        checkRefused(runDec({"info", path}), path, 0, {"directory"});
    }
    SECTION("a FIFO nobody writes to")
    {
        const std::string path = test::scratchPath("cli_pipe.obj");
        REQUIRE(mkfifo(path.c_str(), 0600) == 0);
        checkRefused(runDec({"info", path}, 20.0), path, 0, {"not a regular file"});
    }
    SECTION("no read permission")
    {
        if (geteuid() == 0) {
            WARN("running as root, which may read any file: permission test skipped");
            return;
        }
        const std::string path = test::scratchPath("cli_unreadable.obj");
        std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        REQUIRE(chmod(path.c_str(), 0) == 0);
        checkRefused(runDec({"info", path}), path, 0, {"Permission denied"});
    }
    SECTION("a good file then a bad one: the bad one is named")
    {
        const std::string good = test::dataPath("tetrahedron.obj"), bad = test::dataPath("bowtie.obj");
        const Run run = runDec({"info", good, bad, "--json"});
        CHECK(run.status == 1);
        CHECK(test::messageLine(run.err.substr(0, run.err.find('\n')), bad) == 4);
    }
}

TEST_CASE("dec info reports the topology of meshes made here", "[cli]")
{
    SECTION("tetrahedron from tests/data")
    {
        const nlohmann::json d = infoJson(test::dataPath("tetrahedron.obj"));
        CHECK(d["vertices"] == 4);
        CHECK(d["edges"] == 6);
        CHECK(d["faces"] == 4);
        CHECK(d["genus"] == 0);
        CHECK(d["warnings"].empty());
    }
    SECTION("closed slabs of genus 2 and 3, the second rough")
    {
        for (int h : {2, 3}) {
            test::Soup s = test::voxelSurface(test::slab(2 * h + 1, 3, test::holesAlongMiddle(h)));
            if (h == 3) test::jitter(s, 0.3, 17);
            const std::string path = test::scratchPath("genus" + std::to_string(h) + ".obj");
            writeSoup(s, path);
            const nlohmann::json d = infoJson(path);
            CHECK(d["genus"] == h);
            CHECK(d["boundary_loops"] == 0);
            CHECK(d["euler_characteristic"] == 2 - 2 * h);
            CHECK(d["components"] == 1);
            CHECK(d["vertices"] == 2 * (2 * h + 2) * 4);
        }
    }
    SECTION("a skinny grid with five holes: six boundary loops")
    {
        test::Soup s = test::grid(11, 3, test::holesAlongMiddle(5));
        test::squash(s, 1, 1e-8);
        const std::string path = test::scratchPath("holes.obj");
        writeSoup(s, path);
        const nlohmann::json d = infoJson(path);
        CHECK(d["boundary_loops"] == 6);
        CHECK(d["euler_characteristic"] == 1 - 5);
        CHECK(d["genus"] == 0);
        CHECK(d["warnings"].empty());
    }
    SECTION("polygons with --triangulate")
    {
        const nlohmann::json d = infoJson(test::dataPath("cube_quads.obj"), true);
        CHECK(d["faces"] == 12);
        CHECK(d["edges"] == 18);
        CHECK(d["genus"] == 0);
    }
    SECTION("warnings are reported, with their line, and the exit status stays 0")
    {
        const std::string path = test::dataPath("unreferenced_vertex.obj");
        const nlohmann::json d = infoJson(path);
        CHECK(d["vertices"] == 4);
        REQUIRE(d["warnings"].size() == 1);
        CHECK(test::messageLine(d["warnings"][0].get<std::string>(), path) == 3);
    }
}
