#pragma once
// The subcommands of `dec`. Each lives in its own file under commands/ and registers itself
// with DEC_COMMAND; main() dispatches on the first argument.

#include "../common/BuildFlavor.h"
#include "../common/CommandLine.h"

#include <functional>
#include <string>
#include <vector>

namespace dec::app {

struct Command {
    std::string name;
    std::string summary;  // one line for `dec --help`
    std::string usage;    // full help for `dec NAME --help`
    std::function<int(const std::vector<std::string>& args)> run;
};

std::vector<Command>& commands();

struct CommandRegistration {
    explicit CommandRegistration(Command c) { commands().push_back(std::move(c)); }
};

}  // namespace dec::app

#define DEC_CONCAT_INNER(a, b) a##b
#define DEC_CONCAT(a, b) DEC_CONCAT_INNER(a, b)
#define DEC_COMMAND(...) static ::dec::app::CommandRegistration DEC_CONCAT(decCommand_, __LINE__)(::dec::app::Command{__VA_ARGS__})
