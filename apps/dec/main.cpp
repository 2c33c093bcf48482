// `dec`: the command-line front end to the framework and the exercises. The student build links
// assignments/; `dec --reference ...` hands over to `dec-reference`, which links solutions/.

#include "Command.h"
#include "../common/Reexec.h"

#include <dec/LinearAlgebra.h>
#include <dec/MeshBuilder.h>
#include <dec/NotImplemented.h>

#include <algorithm>
#include <iostream>

namespace dec::app {

std::vector<Command>& commands()
{
    static std::vector<Command> all;
    return all;
}

}  // namespace dec::app

namespace {

using dec::app::commands;

void printOverview(std::ostream& out)
{
    out << "usage: dec COMMAND [ARGS] [--reference]\n\ncommands:\n";
    auto sorted = commands();
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    for (const auto& c : sorted) out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary << '\n';
    out << "\n--reference runs the reference solutions instead of your code.\n"
           "`dec COMMAND --help` describes one command.\n";
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    const bool reference = std::find(args.begin(), args.end(), "--reference") != args.end();
    if (reference && !dec::isReferenceBuild()) return dec::cli::handOverToReference("dec", argc, argv);
    args.erase(std::remove(args.begin(), args.end(), "--reference"), args.end());

    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        printOverview(args.empty() ? std::cerr : std::cout);
        return args.empty() ? 2 : 0;
    }
    const auto& all = commands();
    const auto command = std::find_if(all.begin(), all.end(), [&](const auto& c) { return c.name == args[0]; });
    if (command == all.end()) {
        std::cerr << "dec: unknown command '" << args[0] << "'\n";
        printOverview(std::cerr);
        return 2;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (std::find(rest.begin(), rest.end(), "--help") != rest.end() || std::find(rest.begin(), rest.end(), "-h") != rest.end()) {
        std::cout << command->usage;
        return 0;
    }
    try {
        return command->run(rest);
    } catch (const dec::cli::UsageError& e) {
        std::cerr << "dec " << command->name << ": " << e.what() << " (see `dec " << command->name << " --help`)\n";
        return 2;
    } catch (const dec::NotImplemented& e) {
        std::cerr << "not implemented: " << e.exercise() << '\n';
        return 3;
    } catch (const dec::MeshError& e) {
        std::cerr << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "dec " << command->name << ": error: " << e.what() << '\n';
        return 1;
    }
}
