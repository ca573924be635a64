#include "gyrorig/dataset/hdf5_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "gyrorig/core/version.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "h5_objects.hpp"
#include "index_table.hpp"

namespace gyrorig::dataset {

std::string trial_group_name(std::size_t id) {
  char b[32];
  std::snprintf(b, sizeof b, "%06zu", id);
  return b;
}

struct Hdf5Writer::Impl {
  DatasetSpec spec;
  Hdf5Options options;
  H5::H5File file;
  H5::Group trials;
  std::vector<IndexRow> rows;
  bool finished = false;
};

namespace {

// The group at `path` ('/'-separated) below `root`, making each missing level untimed.
H5::Group group_at(std::map<std::string, H5::Group>& made, const H5::Group& root,
                   const std::string& path) {
  if (path.empty()) return root;
  if (auto it = made.find(path); it != made.end()) return it->second;
  const auto slash = path.rfind('/');
  const H5::Group parent =
      slash == std::string::npos ? root : group_at(made, root, path.substr(0, slash));
  H5::Group g = h5::make_group(parent, slash == std::string::npos ? path : path.substr(slash + 1));
  made.emplace(path, g);
  return g;
}

void write_columns(const H5::Group& g, const std::vector<Column>& columns,
                   const std::vector<std::int64_t>& t_ns, bool compress) {
  for (const auto& c : columns) {
    h5::write_doubles(g, c.name, c.unit, c.values, compress);
    if (c.name == "t_s") h5::write_int64s(g, "t_ns", "ns", t_ns, compress);
  }
}

void write_labels(const H5::Group& trial, const TrialRecord& r) {
  H5::Group labels = h5::make_group(trial, "labels");
  std::map<std::string, H5::Group> made;
  for (const auto& l : r.labels) {
    const auto slash = l.path.rfind('/');
    const H5::Group g =
        group_at(made, labels, slash == std::string::npos ? "" : l.path.substr(0, slash));
    const std::string name = l.path.substr(slash == std::string::npos ? 0 : slash + 1);
    if (l.scalar) {
      h5::write_scalar(g, name, l.unit, l.values.front());
    } else {
      h5::write_doubles(g, name, l.unit, l.values, false);
    }
  }
  h5::write_text(labels, "truth_json", "json", r.truth_json);
  for (auto& [path, group] : made) group.close();
  labels.close();
}

}  // namespace

Hdf5Writer::Hdf5Writer(const std::filesystem::path& file, const DatasetSpec& spec,
                       const Hdf5Options& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->spec = spec;
  impl_->options = options;
  impl_->file = H5::H5File(file.string(), H5F_ACC_TRUNC, h5::file_creation(), h5::file_access());
  const H5::Group root = impl_->file.openGroup("/");
  h5::text_attribute(root, "format", kDatasetFormat);
  h5::text_attribute(root, "gyrorig_version", core::kVersion);
  h5::text_attribute(root, "name", spec.name);
  h5::text_attribute(root, "spec", spec.text);
  h5::u64_attribute(root, "seed", spec.seed);
  h5::u64_attribute(root, "trials", spec.trials);
  impl_->trials = h5::make_group(root, "trials");
}

Hdf5Writer::~Hdf5Writer() = default;

void Hdf5Writer::add(const TrialRecord& r) {
  H5::Group g = h5::make_group(impl_->trials, trial_group_name(r.id));
  h5::u64_attribute(g, "id", r.id);
  h5::text_attribute(g, "split", r.split);
  h5::text_attribute(g, "status", r.status);
  h5::text_attribute(g, "reason", r.reason);
  if (!r.recording.empty()) {
    H5::Group rec = h5::make_group(g, "recording");
    write_columns(rec, r.recording, r.recording_t_ns, impl_->options.compress);
    rec.close();
  }
  if (!r.truth.empty()) {
    H5::Group truth = h5::make_group(g, "truth");
    write_columns(truth, r.truth, r.truth_t_ns, impl_->options.compress);
    truth.close();
  }
  if (r.status == "ok") write_labels(g, r);
  g.close();
  impl_->rows.push_back(index_row(r));
}

void Hdf5Writer::finish() {
  if (impl_->finished) return;
  H5::Group root = impl_->file.openGroup("/");
  write_index(root, impl_->spec, impl_->rows);
  root.close();
  impl_->trials.close();
  // Every object closed: the flush writes what is left, and its failure (a full disk) is
  // thrown here instead of lost in a destructor.
  if (H5Fflush(impl_->file.getId(), H5F_SCOPE_GLOBAL) < 0) {
    throw std::runtime_error("cannot write the rest of dataset.h5 (H5Fflush failed)");
  }
  impl_->file.close();
  impl_->finished = true;
}

}  // namespace gyrorig::dataset
