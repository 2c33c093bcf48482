#include "CommandLine.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace dec::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags)
{
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string a = args[i];
        if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
            std::string value;
            bool inlineValue = false;
            const auto eq = a.find('=');
            if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
                value = a.substr(eq + 1);
                a = a.substr(0, eq);
                inlineValue = true;
            }
            if (valued.count(a)) {
                if (!inlineValue) {
                    if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
                    value = args[++i];
                }
                values_[a].push_back(value);
            } else if (flags.count(a)) {
                if (inlineValue) throw UsageError("option " + a + " takes no value");
                flags_.insert(a);
            } else {
                throw UsageError("unknown option " + a);
            }
        } else {
            positional_.push_back(a);
        }
    }
}

std::string Arguments::positional(std::size_t i, const std::string& what) const
{
    if (i >= positional_.size()) throw UsageError("missing " + what);
    return positional_[i];
}

void Arguments::requirePositionalCount(std::size_t min, std::size_t max) const
{
    if (positional_.size() < min) throw UsageError("too few arguments");
    if (positional_.size() > max) throw UsageError("unexpected argument '" + positional_[max] + "'");
}

std::string Arguments::value(const std::string& name) const
{
    auto it = values_.find(name);
    if (it == values_.end()) throw UsageError("option " + name + " is required");
    if (it->second.size() > 1) throw UsageError("option " + name + " given more than once");
    return it->second.front();
}

std::string Arguments::value(const std::string& name, const std::string& fallback) const
{
    return has(name) ? value(name) : fallback;
}

std::vector<std::string> Arguments::values(const std::string& name) const
{
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Arguments::number(const std::string& name, double fallback) const
{
    return has(name) ? parseNumber(value(name), name) : fallback;
}

long Arguments::integer(const std::string& name, long fallback) const
{
    return has(name) ? parseInteger(value(name), name) : fallback;
}

double parseNumber(const std::string& text, const std::string& what)
{
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(x))
        throw UsageError(what + " must be a finite number, not '" + text + "'");
    return x;
}

long parseInteger(const std::string& text, const std::string& what)
{
    char* end = nullptr;
    errno = 0;
    const long x = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
        throw UsageError(what + " must be a whole number, not '" + text + "'");
    return x;
}

}  // namespace dec::cli
