// Where the CLI finds what ships with it, at run time (never a path compiled
// in): the shipped designs, pools, objects, examples and scripts, and the MPI
// module.
//
// The data folder is the first of:
//   1. $EIGENHAND_DATA_DIR;
//   2. share/eigenhand beside the executable (the build tree: CMake links
//      build/share/eigenhand to the source tree);
//   3. ../share/eigenhand from the executable's folder (an installed prefix).
// 2 and 3 count when they hold designs/. Without any, data_dir() is the
// placeholder "(no data folder found: set EIGENHAND_DATA_DIR)", so that a
// command given no inputs of its own says so in its file-not-found error
// (--help and --version still work).
#pragma once

#include <filesystem>
#include <string>

namespace eigenhand::cli {

// The folder of the running executable (/proc/self/exe, links resolved).
std::filesystem::path executable_dir();

// The data folder, canonical (links resolved), found once.
const std::filesystem::path& data_dir();

// A file that ships beside the executable or in ../lib/eigenhand (the MPI
// module): its path, or empty when neither holds it.
std::filesystem::path installed_module(const std::string& file_name);

}  // namespace eigenhand::cli
