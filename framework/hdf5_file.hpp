#pragma once
// One HDF5 file, written or read through HDF5's C library with every identifier closed on every path, and
// written whole or not at all (write_hdf5_whole). The run's state (hdf5_io) and the xdmf recorder's frames
// are written with it.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rockdem {

struct H5Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "cannot write dataset x: disk full (No space left on device)" when HDF5's error stack names the system's cause.
std::string h5_cause(const std::string& what);

// An identifier closed when it goes out of scope: one left open when an error unwinds keeps the file open
// until HDF5's exit handler, which then writes into a failed file.
struct Hid {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Hid() {
    if (id >= 0) close(id);
  }
};

class H5File {
 public:
  H5File(const std::string& path, bool write);  // write: created (truncated), without object timestamps
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  ~H5File();
  hid_t id() const { return id_; }
  // Closes the file, checked: HDF5 writes its metadata here, so a full disk often shows up only now.
  void close();

  void group(const std::string& name);

  // rows × cols values; one column is a one-dimensional dataset, unless `matrix` asks for rows × 1.
  template <class T>
  void write(const std::string& name, const T* data, size_t rows, size_t cols = 1, bool matrix = false) {
    hsize_t dims[2] = {rows, cols};
    Hid space{H5Screate_simple(cols == 1 && !matrix ? 1 : 2, dims, nullptr), H5Sclose};
    Hid set{H5Dcreate2(id_, name.c_str(), type<T>(), space.id, H5P_DEFAULT, dcpl_, H5P_DEFAULT), H5Dclose};
    if (set.id < 0) throw H5Error(h5_cause("cannot create dataset " + name));
    if (rows * cols > 0 && H5Dwrite(set.id, type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      throw H5Error(h5_cause("cannot write dataset " + name));
  }

  template <class T>
  std::vector<T> read(const std::string& name, size_t cols = 1) const {
    Hid set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) throw H5Error("missing dataset " + name);
    Hid space{H5Dget_space(set.id), H5Sclose};
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0) throw H5Error("dataset " + name + " has no extent");
    std::vector<T> out(static_cast<size_t>(n));
    if (n > 0 && H5Dread(set.id, type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      throw H5Error("cannot read dataset " + name);
    if (cols > 1 && out.size() % cols != 0) throw H5Error("dataset " + name + " has the wrong shape");
    return out;
  }

  bool exists(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

  void attr(const std::string& obj, const std::string& name, double v);
  void attr(const std::string& obj, const std::string& name, const std::string& v);
  double attr_double(const std::string& obj, const std::string& name) const;
  std::string attr_string(const std::string& obj, const std::string& name) const;

 private:
  template <class T>
  static hid_t type() {
    if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
    else if constexpr (std::is_same_v<T, uint32_t>) return H5T_NATIVE_UINT32;
    else if constexpr (std::is_same_v<T, uint64_t>) return H5T_NATIVE_UINT64;
    else if constexpr (std::is_same_v<T, uint8_t>) return H5T_NATIVE_UINT8;
    else if constexpr (std::is_same_v<T, int32_t>) return H5T_NATIVE_INT32;
    else static_assert(sizeof(T) == 0, "unsupported HDF5 element type");
  }
  hid_t id_ = -1;
  hid_t ocpl_ = -1, dcpl_ = -1;
};

// Writes PATH.part with `fill`, then renames it to PATH once closed; on any failure removes PATH.part and
// throws SimulationError "PATH: could not write <what>: cause". The full-disk test hook
// (ROCKDEM_FAULT_WRITE_BYTES) counts the file as the bytes it took.
void write_hdf5_whole(const std::string& path, const std::string& what, const std::function<void(H5File&)>& fill);

}  // namespace rockdem
