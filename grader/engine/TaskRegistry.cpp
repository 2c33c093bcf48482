#include <grader/Task.h>

#include <map>

namespace dec::grader {
namespace {

std::map<std::string, TaskFunction>& tasks()
{
    static std::map<std::string, TaskFunction> all;
    return all;
}

std::map<std::string, OperatorFunction>& operators()
{
    static std::map<std::string, OperatorFunction> all;
    return all;
}

}  // namespace

TaskRegistration::TaskRegistration(const std::string& name, TaskFunction run) { tasks()[name] = std::move(run); }

const TaskFunction* findTask(const std::string& name)
{
    auto it = tasks().find(name);
    return it == tasks().end() ? nullptr : &it->second;
}

std::vector<std::string> taskNames()
{
    std::vector<std::string> names;
    for (const auto& entry : tasks()) names.push_back(entry.first);
    return names;
}

OperatorRegistration::OperatorRegistration(const std::string& name, OperatorFunction run) { operators()[name] = std::move(run); }

const OperatorFunction* findOperator(const std::string& name)
{
    auto it = operators().find(name);
    return it == operators().end() ? nullptr : &it->second;
}

}  // namespace dec::grader
