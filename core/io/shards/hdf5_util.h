// Small RAII and dataset helpers over the HDF5 C API, private to core/io/shards.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ppc::h5 {

// Owns one HDF5 identifier and closes it with `close` (H5Fclose, H5Dclose, ...).
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { Reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      Reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void Reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Throws IoError "<what> failed for <path>" if `status` is negative.
void Check(herr_t status, const std::string& what, const std::string& path);
// Throws IoError if `id` is negative; returns it wrapped.
Handle Checked(hid_t id, herr_t (*close)(hid_t), const std::string& what, const std::string& path);

// Writes a gzip-compressed fixed-shape dataset `dims` of `type` (rows chunked) from `data`.
void WriteArray(hid_t file,
                const std::string& name,
                hid_t type,
                const std::vector<hsize_t>& dims,
                const void* data,
                const std::string& path);
// Writes a 1-D variable-length uint8 dataset, one byte string per sample.
void WriteVlenBytes(hid_t file,
                    const std::string& name,
                    const std::vector<const std::vector<unsigned char>*>& items,
                    const std::string& path);
// Scalar attributes on the root group.
void WriteAttrInt(hid_t obj, const std::string& name, int64_t value, const std::string& path);
void WriteAttrUint(hid_t obj, const std::string& name, uint64_t value, const std::string& path);
void WriteAttrString(hid_t obj, const std::string& name, const std::string& value, const std::string& path);
bool HasAttr(hid_t obj, const std::string& name);
int64_t ReadAttrInt(hid_t obj, const std::string& name, const std::string& path);
uint64_t ReadAttrUint(hid_t obj, const std::string& name, const std::string& path);
std::string ReadAttrString(hid_t obj, const std::string& name, const std::string& path);

// Reads a whole fixed-shape dataset of `type`, checking that it has `expected_elems` elements.
void ReadArray(
    hid_t file, const std::string& name, hid_t type, size_t expected_elems, void* out, const std::string& path);
// Reads element `index` of a 1-D vlen uint8 dataset.
std::vector<unsigned char> ReadVlenBytes(hid_t file, const std::string& name, hsize_t index, const std::string& path);

}  // namespace ppc::h5
