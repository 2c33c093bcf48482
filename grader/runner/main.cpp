// The runner: loads one mesh, runs one task with the exercise code it was linked with, and
// writes what the task computed to <out>/result.bin. It decides nothing; the judge (`grade`)
// reads the data and checks it. Exit status tells the judge how the task ended:
//   0 finished, 3 NotImplemented, 4 out of memory, 5 exception, 6 non-standard exception,
//   7 mesh unreadable, 8 usage error. <out>/status.json carries the message.

#include <grader/Task.h>

#include <dec/MeshIO.h>
#include <dec/NotImplemented.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <new>

namespace {

std::string outputDir;

void writeStatus(const std::string& status, const std::string& message)
{
    if (outputDir.empty()) return;
    const nlohmann::json j = {{"status", status}, {"message", message}};
    std::ofstream(outputDir + "/status.json") << j.dump();
}

[[noreturn]] void finish(int code, const std::string& status, const std::string& message)
{
    writeStatus(status, message);
    std::cerr << "runner: " << status << ": " << message << '\n';
    std::fflush(nullptr);
    std::_Exit(code);
}

}  // namespace

int main(int argc, char** argv)
{
    std::string task, meshPath, paramsPath;
    std::uint64_t seed = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--task") task = value;
        else if (key == "--mesh") meshPath = value;
        else if (key == "--params") paramsPath = value;
        else if (key == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
        else if (key == "--out") outputDir = value;
        else finish(8, "usage", "unknown argument " + key);
    }
    if (task.empty() || meshPath.empty() || outputDir.empty()) finish(8, "usage", "runner --task T --mesh M --out DIR [--params P] [--seed N]");
    const dec::grader::TaskFunction* run = dec::grader::findTask(task);
    if (!run) finish(8, "usage", "this runner has no task '" + task + "'");

    nlohmann::json params = nlohmann::json::object();
    if (!paramsPath.empty()) {
        std::ifstream in(paramsPath);
        params = nlohmann::json::parse(in, nullptr, false);
        if (params.is_discarded()) finish(8, "usage", "cannot parse " + paramsPath);
    }
    dec::Mesh mesh;
    try {
        mesh = dec::loadMesh(meshPath);
    } catch (const std::exception& e) {
        finish(7, "mesh", e.what());
    }

    dec::grader::RunnerData data;
    try {
        dec::grader::TaskContext context{mesh, params, seed, data};
        (*run)(context);
        data.write(outputDir + "/result.bin");
    } catch (const dec::NotImplemented& e) {
        finish(3, "not_implemented", e.exercise());
    } catch (const std::bad_alloc&) {
        finish(4, "out_of_memory", "memory allocation failed (the memory limit was reached)");
    } catch (const std::exception& e) {
        finish(5, "exception", e.what());
    } catch (...) {
        finish(6, "exception", "threw a value that is not a std::exception");
    }
    std::fflush(nullptr);
    return 0;
}
