#pragma once
// A small command-line parser shared by the project's programs: positional arguments,
// "--name value" options and "--flag" switches, with one-line errors for anything unknown.

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec::cli {

// A mistake on the command line; the program prints it with its usage and exits with status 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Arguments {
public:
    // `valued` lists the options that take a value ("-o", "--method"); `flags` those that do not.
    // An option may appear several times; repeated values are kept in order.
    Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued, const std::set<std::string>& flags);

    const std::vector<std::string>& positional() const { return positional_; }
    std::string positional(std::size_t i, const std::string& what) const;  // throws when missing
    void requirePositionalCount(std::size_t min, std::size_t max) const;

    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    bool has(const std::string& name) const { return values_.count(name) > 0; }
    std::string value(const std::string& name) const;                           // throws when missing
    std::string value(const std::string& name, const std::string& fallback) const;
    std::vector<std::string> values(const std::string& name) const;
    double number(const std::string& name, double fallback) const;             // finite, or UsageError
    long integer(const std::string& name, long fallback) const;

private:
    std::vector<std::string> positional_;
    std::map<std::string, std::vector<std::string>> values_;
    std::set<std::string> flags_;
};

// Parses a whole string as a finite number or an integer; UsageError naming `what` otherwise.
double parseNumber(const std::string& text, const std::string& what);
long parseInteger(const std::string& text, const std::string& what);

}  // namespace dec::cli
