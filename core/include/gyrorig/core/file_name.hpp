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

}  // namespace gyrorig::core
