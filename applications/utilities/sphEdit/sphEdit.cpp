// sphEdit: sets entries of a case's dictionaries from the command line, as the tutorials' Allrun
// -quick does on a copied case (like OpenFOAM's foamDictionary -set):
//   sphEdit [-case DIR] FILE:KEY.PATH=VALUE ...
//   sphEdit -case quick 'system/controlDict:endTime=0.05' 'system/initDict:regions[0].spacing=0.02'
// VALUE is YAML (a number, a word, [list], {map}); missing map keys are created. The file is
// rewritten without its comments.
#include "../../common/ApplicationMain.hpp"
#include "../../common/CaseEdit.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

using namespace shizuku;

int main(int argc, char** argv) {
    CLI::App app{"sphEdit: set dictionary entries of a case (FILE:KEY.PATH=VALUE, VALUE in YAML)", "sphEdit"};
    useOpenFoamStyleHelp(app);
    std::string caseDir = ".";
    std::vector<std::string> edits;
    app.add_option("-c,--case", caseDir, "case directory (default: current directory)")->option_text("DIR");
    app.add_option("edits", edits, "FILE:KEY.PATH=VALUE, e.g. system/controlDict:endTime=0.1")->required();
    if (auto code = parseArguments(app, openFoamStyleArgs(argc, argv, {"case"}))) return *code;
    return runReportingErrors([&] {
        for (const auto& edit : edits) {
            const std::size_t eq = edit.find('=');
            if (eq == std::string::npos) {
                throw InputError("command line", 0, edit, "expected FILE:KEY.PATH=VALUE, e.g. system/controlDict:endTime=0.1");
            }
            applyCaseEdit(caseDir, edit.substr(0, eq), edit.substr(eq + 1), "command line");
            fmt::print("sphEdit: {}/{}\n", caseDir, edit);
        }
        return exitCode::ok;
    });
}
