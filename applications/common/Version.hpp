#pragma once
// "Shizuku <version> (git revision <describe>)", printed by every application's -version.
// Defined in a source generated at build time (cmake/ShizukuVersion.cmake).
namespace shizuku {
const char* versionString();
}
