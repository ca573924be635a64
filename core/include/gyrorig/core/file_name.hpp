#pragma once
// Names that become paths (a scene's output folder, a gyro's figure files) must be plain file
// names: a name like "../../x" or "/etc" would write outside the output folder.
#include <string>
#include <string_view>

namespace gyrorig::core {

// Empty when `name` is a plain file name; otherwise why it is not. Plain: 1 to 128 bytes, not
// "." or "..", no '/', '\\', NUL or other control character, no leading '-' (it would read as
// an option to a shell tool).
std::string plain_file_name_problem(std::string_view name);

// Empty when `name` is a plain file name made only of the POSIX portable file name characters
// A-Z a-z 0-9 . _ - (not starting with '.' or '-'); otherwise why not. For a name that ends
// up in a shell command line (a suite case's folder handed to --calibrator as {dir}): none of
// these characters means anything to a shell, quoted or not.
std::string portable_file_name_problem(std::string_view name);

// Whether every character of `path` is a portable file name character or '/'.
bool is_portable_path(std::string_view path);

}  // namespace gyrorig::core
