#pragma once
// Numbers as text for files that must be byte-deterministic: the shortest text that reads back
// as the same double (std::to_chars), so 0.1 is "0.1" and every platform writes the same bytes.
#include <string>

namespace gyrorig::sweep {

// Shortest round-trip text of v; "nan", "inf" and "-inf" for the non-finite.
std::string number_text(double v);

}  // namespace gyrorig::sweep
