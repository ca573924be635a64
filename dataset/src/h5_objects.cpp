#include "h5_objects.hpp"

#include <algorithm>

namespace gyrorig::dataset::h5 {

namespace {

H5::DSetCreatPropList dataset_creation(hsize_t n, bool compress) {
  H5::DSetCreatPropList p;
  H5Pset_obj_track_times(p.getId(), false);
  if (compress && n > 0) {
    // Chunks of up to 64 Ki values: large enough for deflate, small enough to read a window.
    const hsize_t chunk = std::min<hsize_t>(n, 65536);
    p.setChunk(1, &chunk);
    p.setShuffle();
    p.setDeflate(1);  // level 1: most of level 9's ratio on shuffled doubles, several times faster
  }
  return p;
}

H5::StrType text_type(const std::string& text) {
  return H5::StrType(H5::PredType::C_S1, std::max<std::size_t>(text.size(), 1));
}

template <class T>
void write_1d(const H5::Group& group, const std::string& name, const std::string& unit,
              const std::vector<T>& values, const H5::PredType& file_type,
              const H5::PredType& mem_type, bool compress) {
  const hsize_t n = values.size();
  const H5::DataSpace space(1, &n);
  H5::DataSet d = group.createDataSet(name, file_type, space, dataset_creation(n, compress));
  if (n > 0) d.write(values.data(), mem_type);
  text_attribute(d, "unit", unit);
  // Closed here, not by the destructor: closing flushes the chunk, and a destructor only
  // prints a failed write (a full disk) where close() throws it.
  d.close();
}

}  // namespace

H5::FileAccPropList file_access() {
  H5::FileAccPropList p;
  p.setFcloseDegree(H5F_CLOSE_SEMI);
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

void write_doubles(const H5::Group& group, const std::string& name, const std::string& unit,
                   const std::vector<double>& values, bool compress) {
  write_1d(group, name, unit, values, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE,
           compress);
}

void write_int64s(const H5::Group& group, const std::string& name, const std::string& unit,
                  const std::vector<std::int64_t>& values, bool compress) {
  write_1d(group, name, unit, values, H5::PredType::STD_I64LE, H5::PredType::NATIVE_INT64,
           compress);
}

void write_scalar(const H5::Group& group, const std::string& name, const std::string& unit,
                  double value) {
  H5::DataSet d = group.createDataSet(name, H5::PredType::IEEE_F64LE, H5::DataSpace(H5S_SCALAR),
                                      dataset_creation(1, false));
  d.write(&value, H5::PredType::NATIVE_DOUBLE);
  text_attribute(d, "unit", unit);
  d.close();
}

void write_text(const H5::Group& group, const std::string& name, const std::string& unit,
                const std::string& text) {
  const H5::StrType type = text_type(text);
  H5::DataSet d =
      group.createDataSet(name, type, H5::DataSpace(H5S_SCALAR), dataset_creation(1, false));
  d.write(text.empty() ? std::string(1, '\0').data() : text.data(), type);
  text_attribute(d, "unit", unit);
  d.close();
}

}  // namespace gyrorig::dataset::h5
