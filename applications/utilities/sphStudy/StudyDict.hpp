#pragma once
// system/studyDict of a sphStudy directory, read and checked (the format is described at the top
// of sphStudy.cpp). Separate from sphStudy.cpp so that the fuzzer (tests/fuzz) can link it.
#include "core/Dictionary.hpp"
#include "core/Params.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace shizuku {

struct AxisValue {
    std::string label;
    std::vector<std::pair<std::string, std::string>> edits; // "file:key.path" -> value
};
struct Axis {
    std::string name;
    std::vector<AxisValue> values;
};
struct StudyDict {
    std::string caseDir; // the base case, as written (relative to the study directory)
    std::string field;   // whose L1 of sphSample's errors.csv is the error
    int threads = 1;     // OpenMP threads per run
    int parallel = 1;    // runs at a time
    std::vector<Axis> axes;
};

// The most points (the product of the axes' lengths) one study may have.
inline constexpr std::size_t maxStudyPoints = 10000;

// Every key read and checked (threads and parallel within their limits, each axis with a value,
// the sweep not larger than maxStudyPoints, labels safe names: StudyPaths.hpp), unknown keys
// refused; InputError names file, line, key. Given the study's directory it also checks that
// `studyDir/case` is a case directory and that every `set:` file lies inside it (without one,
// as the fuzzer calls it, nothing on disk is looked at).
// The declared keys of system/studyDict (`sphStudy -help studyDict`).
ParamList studyDictParams();

StudyDict readStudyDict(const Dictionary& d, const std::filesystem::path& studyDir = {});

} // namespace shizuku
