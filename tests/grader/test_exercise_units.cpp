// grader/exercise-units.json must describe the stubs as they are: every unit file, with the
// labels of its TODO markers, and every spec's "exercise" must name one of those labels.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <dirent.h>

#include <algorithm>
#include <map>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace {

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> listDirectory(const std::string& path)
{
    std::vector<std::string> names;
    if (DIR* d = opendir(path.c_str())) {
        while (const dirent* e = readdir(d)) names.push_back(e->d_name);
        closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST_CASE("the exercise-unit table matches the stubs' TODO markers", "[grader][units]")
{
    const std::string root = DEC_SOURCE_DIR;
    const nlohmann::json table = nlohmann::json::parse(readText(root + "/grader/exercise-units.json"));
    std::map<std::string, std::vector<std::string>> recorded;
    for (const auto& u : table["units"]) recorded[u["unit"].get<std::string>()] = u["labels"].get<std::vector<std::string>>();

    std::map<std::string, std::vector<std::string>> found;
    const std::regex marker(R"(TODO\(([^)]+)\))");
    for (const std::string& chapter : listDirectory(root + "/assignments")) {
        if (chapter.rfind("ch", 0) != 0) continue;
        for (const std::string& file : listDirectory(root + "/assignments/" + chapter)) {
            if (file.size() < 5 || file.substr(file.size() - 4) != ".cpp") continue;
            const std::string text = readText(root + "/assignments/" + chapter + "/" + file);
            std::vector<std::string> labels;
            for (std::sregex_iterator it(text.begin(), text.end(), marker), end; it != end; ++it)
                if (std::find(labels.begin(), labels.end(), (*it)[1].str()) == labels.end()) labels.push_back((*it)[1].str());
            found[chapter + "/" + file.substr(0, file.size() - 4)] = labels;
        }
    }
    INFO("run scripts/update-exercise-units after changing a stub");
    CHECK(found == recorded);
}

TEST_CASE("every spec test names an exercise label some unit carries", "[grader][units]")
{
    const std::string root = DEC_SOURCE_DIR;
    const nlohmann::json table = nlohmann::json::parse(readText(root + "/grader/exercise-units.json"));
    std::set<std::string> labels;
    for (const auto& u : table["units"])
        for (const auto& l : u["labels"]) labels.insert(l.get<std::string>());
    int tests = 0;
    for (const std::string& file : listDirectory(root + "/grader/specs")) {
        if (file.size() < 6 || file.substr(file.size() - 5) != ".json") continue;
        const nlohmann::json spec = nlohmann::json::parse(readText(root + "/grader/specs/" + file));
        for (const auto& t : spec["tests"]) {
            INFO(file << " " << t["id"].get<std::string>());
            CHECK(labels.count(t["exercise"].get<std::string>()) == 1);
            ++tests;
        }
    }
    CHECK(tests > 0);
}
