#pragma once
// The HDF5 objects a dataset is made of, each created with time tracking off (an object
// header otherwise carries its creation time, and two runs differ: shared/pitfalls.md) and
// each dataset with its unit as an attribute.
#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gyrorig::dataset::h5 {

// The file creation property list with the root group's time tracking off.
H5::FileCreatPropList file_creation();

// The file access property list: closing the file fails while an object is open (so a write
// still pending in an open object cannot be lost behind a close that says it succeeded).
H5::FileAccPropList file_access();

// A new group `name` in `parent` (no intermediate groups: each is made here, untimed).
H5::Group make_group(const H5::Group& parent, const std::string& name);

// A text attribute (fixed-length, so no global heap to order).
void text_attribute(const H5::H5Object& object, const std::string& name, const std::string& text);
void u64_attribute(const H5::H5Object& object, const std::string& name, std::uint64_t value);

// 1-D datasets with attribute "unit"; compressed (shuffle + deflate, chunked) when asked.
void write_doubles(const H5::Group& group, const std::string& name, const std::string& unit,
                   const std::vector<double>& values, bool compress);
void write_int64s(const H5::Group& group, const std::string& name, const std::string& unit,
                  const std::vector<std::int64_t>& values, bool compress);
void write_scalar(const H5::Group& group, const std::string& name, const std::string& unit,
                  double value);
void write_text(const H5::Group& group, const std::string& name, const std::string& unit,
                const std::string& text);

}  // namespace gyrorig::dataset::h5
