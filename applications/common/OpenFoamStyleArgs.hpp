#pragma once
// OpenFOAM users type single-dash long options (`sphSolve -case cavity -validate`); CLI11 reads
// "-abc" as three flags. This maps "-name" to "--name" for the long options an application declares
// (and `-help` to CLI11's help), and prints the help in the same single-dash forms.
#include <CLI/CLI.hpp>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace shizuku {

inline std::vector<std::string> openFoamStyleArgs(int argc, char** argv, const std::set<std::string>& longNames) {
    std::vector<std::string> out;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "-help") a = "--help";
        if (a.size() > 2 && a[0] == '-' && a[1] != '-' && (longNames.count(a.substr(1)) || a == "-version")) {
            a = "-" + a; // -version: every application's, declared in parseArguments
        }
        out.push_back(a);
    }
    return out;
}

// `-help` alone is CLI11's help; `-help WHAT ...` (a word follows) is the application's own help
// option `helpOption` (sphSolve's "--help-model": -help eos tait, -help controlDict).
inline void helpWithArgumentsTo(std::vector<std::string>& args, const std::string& helpOption) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == "--help" && args[i + 1][0] != '-') args[i] = helpOption;
    }
}

// The help lists each option as the user types it: "-case DIR", not "-c,--case TEXT". An option
// whose first long name is in `shownAs` is listed under that name instead (sphSolve's
// "--help-model" is typed "-help FAMILY NAME").
class OpenFoamStyleFormatter : public CLI::Formatter {
public:
    explicit OpenFoamStyleFormatter(std::map<std::string, std::string> shownAs = {}) : shownAs_(std::move(shownAs)) {}
    std::string make_option_name(const CLI::Option* opt, bool positional) const override {
        if (positional || opt->get_lnames().empty()) return CLI::Formatter::make_option_name(opt, positional);
        const std::string& name = opt->get_lnames().front();
        auto it = shownAs_.find(name);
        return "-" + (it == shownAs_.end() ? name : it->second);
    }

private:
    std::map<std::string, std::string> shownAs_;
};

// An application's CLI11 App: named (the usage line starts with the program's name) and with the
// single-dash help. Options show their argument with option_text(), e.g. "DIR".
inline void useOpenFoamStyleHelp(CLI::App& app, std::map<std::string, std::string> shownAs = {}) {
    app.formatter(std::make_shared<OpenFoamStyleFormatter>(std::move(shownAs)));
    if (CLI::Option* help = app.get_help_ptr()) help->description("print this help and exit");
}

} // namespace shizuku
