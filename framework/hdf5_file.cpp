#include "framework/hdf5_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"

namespace rockdem {

namespace {

// The errno an HDF5 failure came from, found in its error stack ("errno = 28, error message = ..."), or 0.
herr_t find_errno(unsigned, const H5E_error2_t* e, void* out) {
  const char* at = e->desc ? std::strstr(e->desc, "errno = ") : nullptr;
  if (at && *static_cast<int*>(out) == 0) *static_cast<int*>(out) = std::atoi(at + 8);
  return 0;
}

}  // namespace

std::string h5_cause(const std::string& what) {
  int err = 0;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, find_errno, &err);
  H5Eclear2(H5E_DEFAULT);
  return err ? what + ": " + io_cause(err) : what;
}

H5File::H5File(const std::string& path, bool write) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr noise
  Hid fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  H5Pset_fclose_degree(fapl.id, H5F_CLOSE_STRONG);
  if (write) {
    // No object timestamps: identical runs give identical bytes.
    Hid fcpl{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
    H5Pset_obj_track_times(fcpl.id, false);
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id, fapl.id);
  } else {
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id);
  }
  if (id_ < 0) throw H5Error(h5_cause("cannot " + std::string(write ? "create" : "open") + " HDF5 file"));
  ocpl_ = H5Pcreate(H5P_GROUP_CREATE);
  dcpl_ = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(ocpl_, false);
  H5Pset_obj_track_times(dcpl_, false);
}

H5File::~H5File() {
  H5Pclose(ocpl_);
  H5Pclose(dcpl_);
  if (id_ >= 0) H5Fclose(id_);
}

void H5File::close() {
  const herr_t rc = H5Fclose(id_);
  id_ = -1;
  if (rc < 0) throw H5Error(h5_cause("cannot close the file"));
}

void H5File::group(const std::string& name) {
  Hid g{H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, ocpl_, H5P_DEFAULT), H5Gclose};
  if (g.id < 0) throw H5Error(h5_cause("cannot create group " + name));
}

void H5File::attr(const std::string& obj, const std::string& name, double v) {
  Hid space{H5Screate(H5S_SCALAR), H5Sclose};
  Hid a{H5Acreate_by_name(id_, obj.c_str(), name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Awrite(a.id, H5T_NATIVE_DOUBLE, &v) < 0) throw H5Error(h5_cause("cannot write attribute " + obj + "/" + name));
}

void H5File::attr(const std::string& obj, const std::string& name, const std::string& v) {
  Hid t{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(t.id, v.size() + 1);
  Hid space{H5Screate(H5S_SCALAR), H5Sclose};
  Hid a{H5Acreate_by_name(id_, obj.c_str(), name.c_str(), t.id, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Awrite(a.id, t.id, v.c_str()) < 0) throw H5Error(h5_cause("cannot write attribute " + obj + "/" + name));
}

double H5File::attr_double(const std::string& obj, const std::string& name) const {
  Hid a{H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) throw H5Error("missing attribute " + obj + "/" + name);
  double v = 0;
  if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) throw H5Error("cannot read attribute " + obj + "/" + name);
  return v;
}

std::string H5File::attr_string(const std::string& obj, const std::string& name) const {
  Hid a{H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) throw H5Error("missing attribute " + obj + "/" + name);
  Hid t{H5Aget_type(a.id), H5Tclose};
  if (t.id < 0 || H5Tget_class(t.id) != H5T_STRING) throw H5Error("attribute " + obj + "/" + name + " is not a string");
  std::string v(H5Tget_size(t.id), '\0');
  if (H5Aread(a.id, t.id, v.data()) < 0) throw H5Error("cannot read attribute " + obj + "/" + name);
  while (!v.empty() && v.back() == '\0') v.pop_back();
  return v;
}

void write_hdf5_whole(const std::string& path, const std::string& what, const std::function<void(H5File&)>& fill) {
  const std::string tmp = path + ".part";
  try {
    {
      H5File f(tmp, true);
      fill(f);
      f.close();
    }
    std::error_code ec;
    if (!fault_allows(std::filesystem::file_size(tmp, ec))) throw H5Error("cannot close the file: " + io_cause(ENOSPC));
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw H5Error("cannot rename it into place: " + io_cause(errno));
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    throw SimulationError(path + ": could not write " + what + ": " + e.what());
  }
}

}  // namespace rockdem
