#pragma once
// Comma- or whitespace-separated files as labs write them: a header line (or none, CsvLayout),
// then numbers; '#' lines and blank lines are skipped, fields may be quoted or padded. Only the
// columns asked for are parsed, so a logger's extra text columns do no harm. A file must be a
// regular file of at most core::kMaxCsvFileBytes with lines of at most core::kMaxLineBytes; a UTF-8
// byte order mark before the header is dropped. Every bad input throws core::InputError naming the
// file, the line and the column, and what to do.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/core/input_limits.hpp"

namespace gyrorig::io {

struct CsvColumns {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<Eigen::VectorXd> columns;  // the requested ones, in request order
  std::vector<long> line;                // file line of each row (1-based)
};

// A request for one column: its name and what to tell the user if it is missing.
struct ColumnRequest {
  std::string name;
  std::string hint;
  // A column of whole numbers (an encoder's counts): each field an optional sign and at most
  // 15 digits, exact in a double; "12.0" or "1e3" is refused as not written as an integer.
  bool whole = false;
};

// How a lab's text is laid out: fields split at commas, or at runs of spaces and tabs (a
// logger's .txt or .dat); a header line first, or none. Without a header every column is
// asked for by its position.
struct CsvLayout {
  bool whitespace = false;
  bool header = true;
};

// A column asked for by its 1-based position instead of its header's name: "#3" is the third
// field of each line. A header that itself has a column named "#3" makes the request ambiguous
// and is refused. nullopt: not a position (a name).
std::optional<int> column_position(const std::string& request);

CsvColumns read_csv(const std::filesystem::path& file, const std::vector<ColumnRequest>& wanted,
                    const CsvLayout& layout = {});

// The whole file as text, if it is a regular file of at most max_bytes (core/input_limits.hpp);
// throws InputError ("cannot be read; <what_to_do>", "is not a regular file", ...).
std::string read_text(const std::filesystem::path& file, const std::string& what_to_do,
                      std::uintmax_t max_bytes = core::kMaxSmallFileBytes);

}  // namespace gyrorig::io
