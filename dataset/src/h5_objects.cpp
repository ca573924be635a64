#include "h5_objects.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <utility>

#include "chunk_codec.hpp"

namespace gyrorig::dataset::h5 {

namespace {

H5::DSetCreatPropList untimed() {
  H5::DSetCreatPropList p;
  H5Pset_obj_track_times(p.getId(), false);
  return p;
}

// Chunked with the filters of codec::encode (shuffle, then deflate), in that order.
H5::DSetCreatPropList chunked(std::size_t n, bool shuffle) {
  H5::DSetCreatPropList p = untimed();
  const hsize_t chunk = codec::chunk_elements(n);
  p.setChunk(1, &chunk);
  if (shuffle) p.setShuffle();
  p.setDeflate(codec::kDeflateLevel);
  return p;
}

H5::StrType text_type(const std::string& text) {
  return H5::StrType(H5::PredType::C_S1, std::max<std::size_t>(text.size(), 1));
}

// Each chunk at its offset, as codec::encode made it (no filter skipped): chunk c starts at
// element c * per of the first dimension and at 0 in the others (up to the frames' four).
void write_chunks(const H5::DataSet& d, const std::vector<std::string>& chunks, std::size_t per) {
  hsize_t offset[4] = {0, 0, 0, 0};
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    offset[0] = c * per;
    if (H5Dwrite_chunk(d.getId(), H5P_DEFAULT, 0, offset, chunks[c].size(), chunks[c].data()) < 0)
      throw H5::DataSetIException("write_chunks", "H5Dwrite_chunk failed");
  }
}

std::mutex g_error_mutex;
std::string g_system_error;

// The file driver's message of a failed read(2) or write(2) carries "errno = N".
herr_t keep_errno(unsigned, const H5E_error2_t* e, void*) {
  const char* at = e->desc ? std::strstr(e->desc, "errno = ") : nullptr;
  const int err = at ? std::atoi(at + std::strlen("errno = ")) : 0;
  if (err > 0 && g_system_error.empty()) g_system_error = std::strerror(err);
  return 0;
}

// Called by HDF5 as a failing API call returns, with its error stack.
herr_t on_hdf5_error(hid_t stack, void*) {
  const std::lock_guard<std::mutex> lock(g_error_mutex);
  H5Ewalk2(stack, H5E_WALK_UPWARD, keep_errno, nullptr);
  return 0;
}

}  // namespace

void keep_system_errors() { H5Eset_auto2(H5E_DEFAULT, on_hdf5_error, nullptr); }

std::string take_system_error() {
  const std::lock_guard<std::mutex> lock(g_error_mutex);
  return std::exchange(g_system_error, std::string());
}

H5::FileAccPropList file_access() {
  H5::FileAccPropList p;
  p.setFcloseDegree(H5F_CLOSE_SEMI);
  // The 1.8 format: a group's links and a dataset's attributes in its object header, not a
  // B-tree and heap each, so the many small objects of a trial cost a third less to make;
  // every HDF5 since 1.8 (2008), h5py included, reads it.
  H5Pset_libver_bounds(p.getId(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  return p;
}

H5::FileCreatPropList file_creation() {
  H5::FileCreatPropList p;
  H5Pset_obj_track_times(p.getId(), false);
  return p;
}

H5::Group make_group(const H5::Group& parent, const std::string& name) {
  // HDF5 1.10's C++ API has no group creation property list: the C one, closed here.
  const hid_t p = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(p, false);
  const hid_t id = H5Gcreate2(parent.getId(), name.c_str(), H5P_DEFAULT, p, H5P_DEFAULT);
  H5Pclose(p);
  if (id < 0) throw H5::GroupIException("make_group", "cannot create group " + name);
  H5::Group g(id);
  H5Gclose(id);  // H5::Group(id) took its own reference
  return g;
}

void text_attribute(const H5::H5Object& object, const std::string& name, const std::string& text) {
  const H5::StrType type = text_type(text);
  H5::Attribute a = object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  const std::string padded = text.empty() ? std::string(1, '\0') : text;
  a.write(type, padded.data());
  a.close();
}

void u64_attribute(const H5::H5Object& object, const std::string& name, std::uint64_t value) {
  H5::Attribute a =
      object.createAttribute(name, H5::PredType::STD_U64LE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_UINT64, &value);
  a.close();
}

void write_column(const H5::Group& group, const Column& c, bool compress) {
  const hsize_t n = c.size();
  const H5::DataSpace space(1, &n);
  const bool ints = c.is_int();
  const H5::PredType& file_type = ints ? H5::PredType::STD_I64LE : H5::PredType::IEEE_F64LE;
  const void* data = ints ? static_cast<const void*>(c.ints.data()) : c.values.data();
  H5::DataSet d = group.createDataSet(c.name, file_type, space,
                                      compress && n > 0 ? chunked(n, true) : untimed());
  if (n > 0 && compress) {
    write_chunks(d, c.chunks.empty() ? codec::encode(data, n, 8, true) : c.chunks,
                 codec::chunk_elements(n));
  } else if (n > 0) {
    d.write(data, ints ? H5::PredType::NATIVE_INT64 : H5::PredType::NATIVE_DOUBLE);
  }
  text_attribute(d, "unit", c.unit);
  // Closed here, not by the destructor: closing flushes the dataset, and a destructor only
  // prints a failed write (a full disk) where close() throws it.
  d.close();
}

void write_label_table(const H5::Group& group, const std::string& name,
                       const std::vector<Label>& labels, bool compress) {
  std::size_t path_w = 1, unit_w = 1;
  for (const auto& l : labels) {
    path_w = std::max(path_w, l.path.size());
    unit_w = std::max(unit_w, l.unit.size());
  }
  const std::size_t row = path_w + unit_w + 8;
  H5::CompType type(row);
  type.insertMember("path", 0, H5::StrType(H5::PredType::C_S1, path_w));
  type.insertMember("unit", path_w, H5::StrType(H5::PredType::C_S1, unit_w));
  type.insertMember("value", path_w + unit_w, H5::PredType::IEEE_F64LE);
  // Packed rows, zero-padded text (HDF5's null-terminated strings end at the first zero).
  std::string rows(labels.size() * row, '\0');
  for (std::size_t k = 0; k < labels.size(); ++k) {
    char* r = rows.data() + k * row;
    std::memcpy(r, labels[k].path.data(), labels[k].path.size());
    std::memcpy(r + path_w, labels[k].unit.data(), labels[k].unit.size());
    std::memcpy(r + path_w + unit_w, &labels[k].value, 8);
  }
  const hsize_t n = labels.size();
  H5::DataSet d = group.createDataSet(name, type, H5::DataSpace(1, &n),
                                      compress && n > 0 ? chunked(n, false) : untimed());
  if (n > 0 && compress) {
    write_chunks(d, codec::encode(rows.data(), n, row, false), codec::chunk_elements(n));
  } else if (n > 0) {
    d.write(rows.data(), type);
  }
  d.close();
}

void write_frames(const H5::Group& group, const FrameSet& f, bool compress) {
  for (const auto& c : f.columns) write_column(group, c, compress);
  const hsize_t dims[4] = {f.count(), static_cast<hsize_t>(f.height_px),
                           static_cast<hsize_t>(f.width_px), 3};
  H5::DSetCreatPropList p = untimed();
  if (compress && f.count() > 0) {
    const hsize_t chunk[4] = {1, dims[1], dims[2], 3};
    p.setChunk(4, chunk);
    p.setDeflate(codec::kDeflateLevel);
  }
  H5::DataSet d = group.createDataSet("rgb", H5::PredType::STD_U8LE, H5::DataSpace(4, dims), p);
  if (compress && f.count() > 0) {
    write_chunks(d,
                 f.chunks.empty() ? codec::encode_frames(f.rgb.data(), f.count(), f.frame_bytes())
                                  : f.chunks,
                 1);
  } else if (f.count() > 0) {
    d.write(f.rgb.data(), H5::PredType::NATIVE_UINT8);
  }
  text_attribute(d, "unit", "sRGB, 8 bits a channel");
  d.close();
  write_text(group, "camera_json", "json", f.camera_json);
}

void write_text(const H5::Group& group, const std::string& name, const std::string& unit,
                const std::string& text) {
  const H5::StrType type = text_type(text);
  H5::DataSet d = group.createDataSet(name, type, H5::DataSpace(H5S_SCALAR), untimed());
  d.write(text.empty() ? std::string(1, '\0').data() : text.data(), type);
  text_attribute(d, "unit", unit);
  d.close();
}

}  // namespace gyrorig::dataset::h5
