#include "core/io/shards/hdf5_util.h"

#include <algorithm>

#include "core/util/errors.h"

namespace ppc::h5 {

void Check(herr_t status, const std::string& what, const std::string& path) {
  if (status < 0) throw IoError("HDF5: " + what + " failed for " + path);
}

Handle Checked(hid_t id, herr_t (*close)(hid_t), const std::string& what, const std::string& path) {
  if (id < 0) {
    throw IoError("HDF5: " + what + " failed for " + path +
                  "; is it a ppc shard (layout in core/io/shards/shard_writer.h)?");
  }
  return Handle(id, close);
}

namespace {

// A dataset creation property list without time stamps (same data -> same bytes).
Handle NoTimesDcpl(const std::string& path) {
  Handle dcpl = Checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate", path);
  Check(H5Pset_obj_track_times(dcpl.get(), 0), "H5Pset_obj_track_times", path);
  return dcpl;
}

}  // namespace

void WriteArray(hid_t file,
                const std::string& name,
                hid_t type,
                const std::vector<hsize_t>& dims,
                const void* data,
                const std::string& path) {
  Handle space = Checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
                         "H5Screate_simple " + name, path);
  Handle dcpl = NoTimesDcpl(path);
  if (dims[0] > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::min<hsize_t>(dims[0], 1024);
    Check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), "H5Pset_chunk", path);
    Check(H5Pset_deflate(dcpl.get(), 4), "H5Pset_deflate", path);
  }
  Handle ds = Checked(H5Dcreate2(file, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose,
                      "H5Dcreate2 " + name, path);
  if (dims[0] > 0) {
    Check(H5Dwrite(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite " + name, path);
  }
}

void WriteVlenBytes(hid_t file,
                    const std::string& name,
                    const std::vector<const std::vector<unsigned char>*>& items,
                    const std::string& path) {
  Handle type = Checked(H5Tvlen_create(H5T_NATIVE_UINT8), H5Tclose, "H5Tvlen_create", path);
  const hsize_t n = items.size();
  Handle space = Checked(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple " + name, path);
  Handle dcpl = NoTimesDcpl(path);
  Handle ds = Checked(H5Dcreate2(file, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                      H5Dclose, "H5Dcreate2 " + name, path);
  std::vector<hvl_t> vl(n);
  for (size_t i = 0; i < n; ++i) {
    vl[i].len = items[i]->size();
    vl[i].p = const_cast<unsigned char*>(items[i]->data());
  }
  if (n > 0) Check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, vl.data()), "H5Dwrite " + name, path);
}

namespace {

void WriteAttr(hid_t obj, const std::string& name, hid_t type, const void* value, const std::string& path) {
  Handle space = Checked(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate", path);
  Handle attr = Checked(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                        "H5Acreate2 " + name, path);
  Check(H5Awrite(attr.get(), type, value), "H5Awrite " + name, path);
}

// A variable-length UTF-8 string type (h5py reads it as str).
Handle VlenUtf8String(const std::string& path) {
  Handle type = Checked(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy", path);
  Check(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size", path);
  Check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset", path);
  return type;
}

Handle OpenAttr(hid_t obj, const std::string& name, const std::string& path) {
  if (!HasAttr(obj, name)) {
    throw IoError(path + ": attribute '" + name + "' is missing; is it a ppc shard?");
  }
  return Checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "H5Aopen " + name, path);
}

}  // namespace

void WriteAttrInt(hid_t obj, const std::string& name, int64_t value, const std::string& path) {
  WriteAttr(obj, name, H5T_NATIVE_INT64, &value, path);
}

void WriteAttrUint(hid_t obj, const std::string& name, uint64_t value, const std::string& path) {
  WriteAttr(obj, name, H5T_NATIVE_UINT64, &value, path);
}

void WriteAttrString(hid_t obj, const std::string& name, const std::string& value, const std::string& path) {
  Handle type = VlenUtf8String(path);
  const char* data = value.c_str();
  WriteAttr(obj, name, type.get(), &data, path);
}

bool HasAttr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

int64_t ReadAttrInt(hid_t obj, const std::string& name, const std::string& path) {
  Handle attr = OpenAttr(obj, name, path);
  int64_t value = 0;
  Check(H5Aread(attr.get(), H5T_NATIVE_INT64, &value), "H5Aread " + name, path);
  return value;
}

uint64_t ReadAttrUint(hid_t obj, const std::string& name, const std::string& path) {
  Handle attr = OpenAttr(obj, name, path);
  uint64_t value = 0;
  Check(H5Aread(attr.get(), H5T_NATIVE_UINT64, &value), "H5Aread " + name, path);
  return value;
}

std::string ReadAttrString(hid_t obj, const std::string& name, const std::string& path) {
  Handle attr = OpenAttr(obj, name, path);
  Handle type = Checked(H5Aget_type(attr.get()), H5Tclose, "H5Aget_type " + name, path);
  if (H5Tget_class(type.get()) != H5T_STRING) {
    throw IoError(path + ": attribute '" + name + "' is not a string; is it a ppc shard?");
  }
  const htri_t variable = H5Tis_variable_str(type.get());
  Check(variable < 0 ? -1 : 0, "H5Tis_variable_str " + name, path);
  if (variable > 0) {  // schema 2: variable-length UTF-8
    Handle mem = VlenUtf8String(path);
    char* data = nullptr;
    Check(H5Aread(attr.get(), mem.get(), &data), "H5Aread " + name, path);
    std::string value = data ? data : "";
    Handle space = Checked(H5Aget_space(attr.get()), H5Sclose, "H5Aget_space " + name, path);
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, &data);
    return value;
  }
  // schema 1: fixed-length, NUL-padded
  const size_t size = H5Tget_size(type.get());
  std::string value(size, '\0');
  Check(H5Aread(attr.get(), type.get(), value.data()), "H5Aread " + name, path);
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

void ReadArray(
    hid_t file, const std::string& name, hid_t type, size_t expected_elems, void* out, const std::string& path) {
  Handle ds = Checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name, path);
  Handle space = Checked(H5Dget_space(ds.get()), H5Sclose, "H5Dget_space " + name, path);
  const hssize_t elems = H5Sget_simple_extent_npoints(space.get());
  if (elems < 0 || static_cast<size_t>(elems) != expected_elems) {
    throw IoError(path + ": dataset " + name + " has " + std::to_string(elems) + " elements, expected " +
                  std::to_string(expected_elems) + "; the shard is corrupt");
  }
  if (expected_elems > 0) {
    Check(H5Dread(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out), "H5Dread " + name, path);
  }
}

std::vector<unsigned char> ReadVlenBytes(hid_t file, const std::string& name, hsize_t index, const std::string& path) {
  Handle ds = Checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name, path);
  Handle space = Checked(H5Dget_space(ds.get()), H5Sclose, "H5Dget_space " + name, path);
  const hsize_t one = 1;
  Check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &index, nullptr, &one, nullptr), "select " + name, path);
  Handle mem = Checked(H5Screate_simple(1, &one, nullptr), H5Sclose, "H5Screate_simple", path);
  Handle type = Checked(H5Tvlen_create(H5T_NATIVE_UINT8), H5Tclose, "H5Tvlen_create", path);
  hvl_t vl{0, nullptr};
  Check(H5Dread(ds.get(), type.get(), mem.get(), space.get(), H5P_DEFAULT, &vl), "H5Dread " + name, path);
  const auto* p = static_cast<const unsigned char*>(vl.p);
  std::vector<unsigned char> bytes(p, p + vl.len);
  H5Dvlen_reclaim(type.get(), mem.get(), H5P_DEFAULT, &vl);
  return bytes;
}

}  // namespace ppc::h5
