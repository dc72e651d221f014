#pragma once

// A thin layer over the HDF5 C API (Debian's libhdf5-dev, the serial library) for what the
// robomimic exporter and importer need: files, groups, 1-D and 2-D datasets of doubles and
// integers, scalar attributes (integers, variable-length UTF-8 strings) and 1-D fixed-length
// byte-string datasets (numpy's dtype 'S', robomimic's filter keys). Handles close themselves.
//
// Errors are rpd errors naming the file and the object's path inside it ("demos.hdf5:
// /data/demo_0/actions: ..."): IoError when HDF5 fails to create or write something, DataError
// when a file's contents are not what the reader expects (missing object, wrong kind, shape or
// type). HDF5's own error printing is switched off while a File is open.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rpd::interop::hdf5 {

/// An owned HDF5 identifier, closed with `close` (H5Fclose, H5Gclose, ...).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      close_ = other.close_;
      other.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  /// Gives up ownership: returns the identifier, which the caller closes.
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// The shape of a dataset.
using Shape = std::vector<std::uint64_t>;
std::string FormatShape(const Shape& shape);

/// The element class of a dataset or attribute.
enum class ElementKind { kFloat, kInteger, kString, kOther };
const char* ElementKindName(ElementKind k);

/// A group (or the file's root group) with its path, for messages.
class Group {
 public:
  Group(Handle handle, std::string file, std::string path)
      : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  hid_t id() const { return handle_.get(); }
  /// "FILE: PATH" for messages.
  std::string Where(const std::string& child = "") const;

  // ----- writing (IoError on failure)
  Group CreateGroup(const std::string& name) const;
  /// A dataset of float64 values (row-major `rows` x `cols`; cols == 0: a 1-D dataset of `rows`).
  void WriteDoubles(const std::string& name, const std::vector<double>& values, std::uint64_t rows,
                    std::uint64_t cols = 0) const;
  /// A 1-D dataset of integers stored as `bits` (8, 32 or 64) signed little-endian integers.
  void WriteIntegers(const std::string& name, const std::vector<std::int64_t>& values,
                     int bits = 64) const;
  /// A 1-D dataset of fixed-length, null-padded byte strings (the size of the longest).
  void WriteByteStrings(const std::string& name, const std::vector<std::string>& values) const;
  void WriteAttribute(const std::string& name, std::int64_t value) const;
  /// A variable-length UTF-8 string attribute (what h5py writes for a Python str).
  void WriteAttribute(const std::string& name, const std::string& value) const;

  // ----- reading (DataError naming the path when something is missing or of the wrong kind)
  bool Has(const std::string& name) const;
  bool HasAttribute(const std::string& name) const;
  /// The child group `name`; DataError "FILE: PATH/name: missing group" or "... is a dataset, not
  /// a group".
  Group OpenGroup(const std::string& name) const;
  /// Names of the links in this group, in HDF5's name order.
  std::vector<std::string> Children() const;
  /// The shape and element kind of dataset `name` (DataError when it is missing or a group).
  Shape DatasetShape(const std::string& name) const;
  ElementKind DatasetKind(const std::string& name) const;
  /// Reads a floating-point dataset (any float width) of the given shape as doubles; DataError
  /// naming the path when the shape or the element kind differ.
  std::vector<double> ReadDoubles(const std::string& name, const Shape& expected) const;
  /// Reads an integer dataset (any width) of the given shape.
  std::vector<std::int64_t> ReadIntegers(const std::string& name, const Shape& expected) const;
  /// Reads a 1-D dataset of strings (fixed or variable length).
  std::vector<std::string> ReadStrings(const std::string& name) const;
  std::int64_t ReadIntegerAttribute(const std::string& name) const;
  std::string ReadStringAttribute(const std::string& name) const;

 private:
  Handle handle_;
  std::string file_;
  std::string path_;
};

/// An open HDF5 file. While any File exists, HDF5's automatic error printing is off.
class File {
 public:
  /// Creates (truncating) `path`; IoError when it cannot.
  static File Create(const std::string& path);
  /// Opens `path` read-only; IoError when it cannot be opened or is not an HDF5 file.
  static File Open(const std::string& path);

  File(File&&) noexcept = default;
  ~File();
  const Group& root() const { return root_; }
  /// Flushes and closes; IoError when HDF5 reports an error (a full disk, ...).
  void Close();

 private:
  File(Handle handle, const std::string& path);
  Handle handle_;
  Group root_;
};

}  // namespace rpd::interop::hdf5
