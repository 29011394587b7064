#pragma once
// OpenFOAM users type single-dash long options (`sphSolve -case cavity -validate`); CLI11 reads
// "-abc" as three flags. This maps "-name" to "--name" for the long options an application declares.
#include <set>
#include <string>
#include <vector>

namespace shizuku {

inline std::vector<std::string> openFoamStyleArgs(int argc, char** argv, const std::set<std::string>& longNames) {
    std::vector<std::string> out;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.size() > 2 && a[0] == '-' && a[1] != '-' && (longNames.count(a.substr(1)) || a == "-version")) {
            a = "-" + a; // -version: every application's, declared in parseArguments
        }
        out.push_back(a);
    }
    return out;
}

} // namespace shizuku
