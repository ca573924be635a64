#pragma once
// The HDF5 objects a dataset is made of, each created with time tracking off
// (H5Pset_obj_track_times(plist, false): an object header otherwise carries its creation
// time, and two runs differ) and
// each dataset with its unit as an attribute.
#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gyrorig/dataset/trial_record.hpp"

namespace gyrorig::dataset::h5 {

// HDF5's automatic error print off, and in its place the system's reason of the first
// failed read or write kept (its file driver's "errno = 27"): HDF5's C++ exceptions say only
// which call failed ("H5Dwrite_chunk failed"), not that the file was too large.
void keep_system_errors();
// The reason kept since the last call ("File too large"), "" if none; clears it.
std::string take_system_error();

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

// A column as a 1-D float64 or int64 dataset with attribute "unit". Compressed: chunked, its
// filters shuffle + deflate, its chunks the column's own (compress_record's) or made here, and
// written as they are (H5Dwrite_chunk), so HDF5's filters never run on the writer.
void write_column(const H5::Group& group, const Column& column, bool compress);

// The labels as one compound table {path, unit, value}: a row per label, in order (a unit per
// row, so the table has no "unit" attribute). Deflated when `compress`.
void write_label_table(const H5::Group& group, const std::string& name,
                       const std::vector<Label>& labels, bool compress);

// The frames: their columns, `rgb` (uint8, frames x height x width x 3, a frame per chunk,
// deflated when `compress`) and `camera_json`.
void write_frames(const H5::Group& group, const FrameSet& frames, bool compress);

void write_text(const H5::Group& group, const std::string& name, const std::string& unit,
                const std::string& text);

}  // namespace gyrorig::dataset::h5
