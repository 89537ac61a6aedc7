#pragma once
// An --out folder checked before anything runs: it exists as a folder we can write in, or it can be
// made (its nearest existing parent is a writable folder). Empty when fine, else what is wrong,
// with the path named.
#include <string>

namespace rheomap {

std::string output_folder_problem(const std::string& path);

}  // namespace rheomap
