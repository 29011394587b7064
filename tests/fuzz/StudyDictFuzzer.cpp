// libFuzzer target: bytes -> system/studyDict -> readStudyDict (sphStudy's parse and checks, not
// its runs). The contract: a StudyDict or the project's InputError; anything else is a bug.
#include "StudyDict.hpp"
#include "core/Error.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace shizuku;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        Dictionary d = Dictionary::fromString(std::string(reinterpret_cast<const char*>(data), size), "system/studyDict");
        StudyDict s = readStudyDict(d);
        (void)s;
    } catch (const InputError&) {
        // The documented outcome for bad input.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
