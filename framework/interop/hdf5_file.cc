#include "framework/interop/hdf5_file.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::interop::hdf5 {

namespace {

// HDF5 prints its error stack to stderr by default; rpd reports errors itself
void SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string Join(const std::string& path, const std::string& name) {
  return path == "/" ? "/" + name : path + "/" + name;
}

ElementKind KindOf(hid_t type) {
  switch (H5Tget_class(type)) {
    case H5T_FLOAT:
      return ElementKind::kFloat;
    case H5T_INTEGER:
      return ElementKind::kInteger;
    case H5T_STRING:
      return ElementKind::kString;
    default:
      return ElementKind::kOther;
  }
}

}  // namespace

std::string FormatShape(const Shape& shape) {
  std::string out = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) out += ", ";
    out += std::to_string(shape[i]);
  }
  if (shape.size() == 1) out += ",";
  return out + ")";
}

const char* ElementKindName(ElementKind k) {
  switch (k) {
    case ElementKind::kFloat:
      return "floating-point";
    case ElementKind::kInteger:
      return "integer";
    case ElementKind::kString:
      return "string";
    case ElementKind::kOther:
      return "other";
  }
  return "other";
}

std::string Group::Where(const std::string& child) const {
  return fmt::format("{}: {}", file_, child.empty() ? path_ : Join(path_, child));
}

Group Group::CreateGroup(const std::string& name) const {
  const hid_t g = H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw IoError(fmt::format("{}: cannot create the group", Where(name)));
  return Group(Handle(g, H5Gclose), file_, Join(path_, name));
}

void Group::WriteDoubles(const std::string& name, const std::vector<double>& values,
                         std::uint64_t rows, std::uint64_t cols) const {
  RPD_DEMAND(values.size() == rows * std::max<std::uint64_t>(cols, 1),
             "WriteDoubles: values do not match the shape");
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose);
  if (!space.valid() || !set.valid() ||
      H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw IoError(fmt::format("{}: cannot write the dataset", Where(name)));
  }
}

void Group::WriteIntegers(const std::string& name, const std::vector<std::int64_t>& values,
                          int bits) const {
  const hid_t file_type = bits == 8 ? H5T_STD_I8LE : (bits == 32 ? H5T_STD_I32LE : H5T_STD_I64LE);
  const hsize_t dims[1] = {values.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle set(
      H5Dcreate2(id(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (!space.valid() || !set.valid() ||
      H5Dwrite(set.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw IoError(fmt::format("{}: cannot write the dataset", Where(name)));
  }
}

void Group::WriteByteStrings(const std::string& name,
                             const std::vector<std::string>& values) const {
  std::size_t size = 1;
  for (const auto& v : values) size = std::max(size, v.size());
  std::vector<char> buffer(values.size() * size, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::memcpy(buffer.data() + i * size, values[i].data(), values[i].size());
  }
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), size);
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  const hsize_t dims[1] = {values.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose);
  if (!set.valid() || (!values.empty() && H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL,
                                                   H5P_DEFAULT, buffer.data()) < 0)) {
    throw IoError(fmt::format("{}: cannot write the dataset", Where(name)));
  }
}

void Group::WriteAttribute(const std::string& name, std::int64_t value) const {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(id(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT64, &value) < 0) {
    throw IoError(fmt::format("{}: cannot write the attribute '{}'", Where(), name));
  }
}

void Group::WriteAttribute(const std::string& name, const std::string& value) const {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  const char* text = value.c_str();
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), &text) < 0) {
    throw IoError(fmt::format("{}: cannot write the attribute '{}'", Where(), name));
  }
}

bool Group::Has(const std::string& name) const {
  return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0;
}

bool Group::HasAttribute(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}

Group Group::OpenGroup(const std::string& name) const {
  if (!Has(name)) throw DataError(fmt::format("{}: missing group", Where(name)));
  H5O_info_t info;
  if (H5Oget_info_by_name2(id(), name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
      info.type != H5O_TYPE_GROUP) {
    throw DataError(fmt::format("{}: expected a group; got a dataset", Where(name)));
  }
  const hid_t g = H5Gopen2(id(), name.c_str(), H5P_DEFAULT);
  if (g < 0) throw DataError(fmt::format("{}: cannot open the group", Where(name)));
  return Group(Handle(g, H5Gclose), file_, Join(path_, name));
}

std::vector<std::string> Group::Children() const {
  H5G_info_t info;
  if (H5Gget_info(id(), &info) < 0) {
    throw DataError(fmt::format("{}: cannot list the group", Where()));
  }
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n =
        H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) throw DataError(fmt::format("{}: cannot list the group", Where()));
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1,
                       H5P_DEFAULT);
    names.push_back(std::move(name));
  }
  return names;
}

namespace {

// an open dataset of `group`, or DataError naming its path
Handle OpenDataset(const Group& group, const std::string& name) {
  if (!group.Has(name)) throw DataError(fmt::format("{}: missing dataset", group.Where(name)));
  H5O_info_t info;
  if (H5Oget_info_by_name2(group.id(), name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
      info.type != H5O_TYPE_DATASET) {
    throw DataError(fmt::format("{}: expected a dataset; got a group", group.Where(name)));
  }
  Handle set(H5Dopen2(group.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) throw DataError(fmt::format("{}: cannot open the dataset", group.Where(name)));
  return set;
}

Shape ShapeOf(hid_t set) {
  Handle space(H5Dget_space(set), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return Shape(dims.begin(), dims.end());
}

void CheckDataset(const Group& group, const std::string& name, hid_t set, const Shape& expected,
                  ElementKind kind) {
  const Shape shape = ShapeOf(set);
  if (shape != expected) {
    throw DataError(fmt::format("{}: expected shape {}; got {}", group.Where(name),
                                FormatShape(expected), FormatShape(shape)));
  }
  Handle type(H5Dget_type(set), H5Tclose);
  const ElementKind got = KindOf(type.get());
  if (got != kind) {
    throw DataError(fmt::format("{}: expected a dataset of {} numbers; got {} elements",
                                group.Where(name), ElementKindName(kind), ElementKindName(got)));
  }
}

}  // namespace

Shape Group::DatasetShape(const std::string& name) const {
  return ShapeOf(OpenDataset(*this, name).get());
}

ElementKind Group::DatasetKind(const std::string& name) const {
  const Handle set = OpenDataset(*this, name);
  Handle type(H5Dget_type(set.get()), H5Tclose);
  return KindOf(type.get());
}

std::vector<double> Group::ReadDoubles(const std::string& name, const Shape& expected) const {
  const Handle set = OpenDataset(*this, name);
  CheckDataset(*this, name, set.get(), expected, ElementKind::kFloat);
  std::uint64_t count = 1;
  for (auto d : expected) count *= d;
  std::vector<double> values(count);
  if (count > 0 &&
      H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw DataError(fmt::format("{}: cannot read the dataset", Where(name)));
  }
  return values;
}

std::vector<std::int64_t> Group::ReadIntegers(const std::string& name,
                                              const Shape& expected) const {
  const Handle set = OpenDataset(*this, name);
  CheckDataset(*this, name, set.get(), expected, ElementKind::kInteger);
  std::uint64_t count = 1;
  for (auto d : expected) count *= d;
  std::vector<std::int64_t> values(count);
  if (count > 0 &&
      H5Dread(set.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw DataError(fmt::format("{}: cannot read the dataset", Where(name)));
  }
  return values;
}

std::vector<std::string> Group::ReadStrings(const std::string& name) const {
  const Handle set = OpenDataset(*this, name);
  const Shape shape = ShapeOf(set.get());
  if (shape.size() != 1) {
    throw DataError(fmt::format("{}: expected a 1-D dataset of strings; got shape {}", Where(name),
                                FormatShape(shape)));
  }
  Handle type(H5Dget_type(set.get()), H5Tclose);
  if (KindOf(type.get()) != ElementKind::kString) {
    throw DataError(fmt::format("{}: expected a dataset of strings; got {} elements", Where(name),
                                ElementKindName(KindOf(type.get()))));
  }
  std::vector<std::string> out;
  if (H5Tis_variable_str(type.get()) > 0) {
    std::vector<char*> buffer(shape[0], nullptr);
    Handle memtype(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memtype.get(), H5T_VARIABLE);
    if (!buffer.empty() &&
        H5Dread(set.get(), memtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0) {
      throw DataError(fmt::format("{}: cannot read the dataset", Where(name)));
    }
    for (char* p : buffer) {
      out.emplace_back(p ? p : "");
      H5free_memory(p);
    }
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::vector<char> buffer(shape[0] * size + 1, '\0');
  if (shape[0] > 0 &&
      H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0) {
    throw DataError(fmt::format("{}: cannot read the dataset", Where(name)));
  }
  for (std::uint64_t i = 0; i < shape[0]; ++i) {
    const char* p = buffer.data() + i * size;
    out.emplace_back(p, strnlen(p, size));
  }
  return out;
}

std::int64_t Group::ReadIntegerAttribute(const std::string& name) const {
  if (!HasAttribute(name)) {
    throw DataError(fmt::format("{}: missing attribute '{}'", Where(), name));
  }
  Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (KindOf(type.get()) != ElementKind::kInteger ||
      H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw DataError(fmt::format("{}: attribute '{}': expected one integer; got {} {}", Where(),
                                name, H5Sget_simple_extent_npoints(space.get()),
                                ElementKindName(KindOf(type.get()))));
  }
  std::int64_t value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0) {
    throw DataError(fmt::format("{}: cannot read the attribute '{}'", Where(), name));
  }
  return value;
}

std::string Group::ReadStringAttribute(const std::string& name) const {
  if (!HasAttribute(name)) {
    throw DataError(fmt::format("{}: missing attribute '{}'", Where(), name));
  }
  Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (KindOf(type.get()) != ElementKind::kString ||
      H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw DataError(fmt::format("{}: attribute '{}': expected a string; got {} {}", Where(), name,
                                H5Sget_simple_extent_npoints(space.get()),
                                ElementKindName(KindOf(type.get()))));
  }
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle memtype(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memtype.get(), H5T_VARIABLE);
    H5Tset_cset(memtype.get(), H5Tget_cset(type.get()));
    char* text = nullptr;
    if (H5Aread(attr.get(), memtype.get(), &text) < 0) {
      throw DataError(fmt::format("{}: cannot read the attribute '{}'", Where(), name));
    }
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string buffer(size, '\0');
  if (H5Aread(attr.get(), type.get(), buffer.data()) < 0) {
    throw DataError(fmt::format("{}: cannot read the attribute '{}'", Where(), name));
  }
  buffer.resize(strnlen(buffer.data(), size));
  return buffer;
}

File::File(Handle handle, const std::string& path)
    : handle_(std::move(handle)),
      root_(Handle(H5Gopen2(handle_.get(), "/", H5P_DEFAULT), H5Gclose), path, "/") {}

File File::Create(const std::string& path) {
  SilenceHdf5();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw IoError(fmt::format("{}: cannot create the HDF5 file", path));
  return File(Handle(f, H5Fclose), path);
}

File File::Open(const std::string& path) {
  SilenceHdf5();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw IoError(fmt::format("{}: no such file", path));
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw IoError(fmt::format("{}: not an HDF5 file (or it cannot be read)", path));
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw IoError(fmt::format("{}: cannot open the HDF5 file", path));
  return File(Handle(f, H5Fclose), path);
}

File::~File() = default;

void File::Close() {
  const std::string path = root_.file();
  root_ = Group(Handle(), path, "/");
  if (handle_.valid()) {
    const herr_t flushed = H5Fflush(handle_.get(), H5F_SCOPE_LOCAL);
    const herr_t closed = H5Fclose(handle_.release());
    if (flushed < 0 || closed < 0) throw IoError(fmt::format("{}: cannot write the file", path));
  }
}

}  // namespace rpd::interop::hdf5
