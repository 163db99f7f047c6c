#include "io/hdf5_util.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/file_util.hpp"

namespace virial::io::h5 {

bool Handle::reset() {
  if (id_ < 0) return true;
  herr_t r = 0;
  switch (H5Iget_type(id_)) {
    case H5I_FILE:
      r = H5Fclose(id_);
      break;
    case H5I_GROUP:
      r = H5Gclose(id_);
      break;
    case H5I_DATASET:
      r = H5Dclose(id_);
      break;
    case H5I_DATASPACE:
      r = H5Sclose(id_);
      break;
    case H5I_DATATYPE:
      r = H5Tclose(id_);
      break;
    case H5I_ATTR:
      r = H5Aclose(id_);
      break;
    case H5I_GENPROP_LST:
      r = H5Pclose(id_);
      break;
    default:
      r = H5Idec_ref(id_);
      break;
  }
  id_ = H5I_INVALID_HID;
  return r >= 0;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() {
  H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

Handle open_readonly(const std::string& path) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl.valid()) return Handle();
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  return Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()));
}

Handle create_file(const std::string& path) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl.valid()) return Handle();
  if (H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0) return Handle();
  return Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()));
}

namespace {
// Up to this many links/attributes stay in the object header (HDF5's default is 8).
constexpr unsigned kMaxCompact = 256, kMinDense = 200;
}  // namespace

void write_file_atomically(const std::string& path, const std::string& what,
                           const std::function<void(hid_t file)>& fill) {
  check_output_folder(path, what);
  QuietErrors quiet;
  TmpFile tmp(path + ".tmp");
  try {
    {
      Handle file = create_file(tmp.path());
      if (!file.valid()) throw std::runtime_error("cannot create '" + tmp.path() + "'");
      fill(file.get());
      if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
        throw std::runtime_error("cannot flush the file (disk full?)");
      if (!file.reset()) throw std::runtime_error("cannot close the file (disk full?)");
    }
    commit_file(tmp.path(), path);
    tmp.commit();
  } catch (const RuntimeFailure&) {
    throw;
  } catch (const std::exception& e) {
    throw RuntimeFailure("cannot write " + what + " '" + path + "': " + e.what() +
                         "; nothing was written");
  }
}

Handle create_group(hid_t loc, const std::string& name) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  if (!gcpl.valid() || H5Pset_link_phase_change(gcpl.get(), kMaxCompact, kMinDense) < 0 ||
      H5Pset_attr_phase_change(gcpl.get(), kMaxCompact, kMinDense) < 0)
    throw std::runtime_error("cannot set up group /" + name);
  Handle g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!g.valid()) throw std::runtime_error("cannot create group /" + name);
  return g;
}

bool exists(hid_t loc, const std::string& path) {
  // Check each component so that a missing intermediate group is not an error.
  std::size_t pos = 0;
  while (true) {
    const std::size_t next = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, next);
    if (!prefix.empty() && prefix != "/") {
      if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (H5Oexists_by_name(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (next == std::string::npos) return true;
    pos = next;
  }
}

bool has_attr(hid_t loc, const std::string& name) {
  return H5Aexists(loc, name.c_str()) > 0;
}

namespace {

void check(herr_t r, const std::string& what) {
  if (r < 0) throw std::runtime_error(what);
}

void write_attr_raw(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                    const std::vector<hsize_t>& dims, const void* data) {
  Handle space(dims.empty()
                   ? H5Screate(H5S_SCALAR)
                   : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  if (!space.valid()) throw std::runtime_error("cannot create dataspace for attribute " + name);
  Handle attr(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid()) throw std::runtime_error("cannot create attribute " + name);
  check(H5Awrite(attr.get(), mem_type, data), "cannot write attribute " + name);
}

// Opens an attribute and returns its element count (0 elements allowed).
Handle open_attr(hid_t loc, const std::string& name, hsize_t& n, H5T_class_t& cls) {
  Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
  if (!attr.valid()) throw std::runtime_error("cannot open attribute " + name);
  Handle space(H5Aget_space(attr.get()));
  if (!space.valid()) throw std::runtime_error("cannot read the shape of attribute " + name);
  const hssize_t np = H5Sget_simple_extent_npoints(space.get());
  if (np < 0) throw std::runtime_error("cannot read the shape of attribute " + name);
  n = static_cast<hsize_t>(np);
  Handle type(H5Aget_type(attr.get()));
  if (!type.valid()) throw std::runtime_error("cannot read the type of attribute " + name);
  cls = H5Tget_class(type.get());
  return attr;
}

}  // namespace

void write_attr(hid_t loc, const std::string& name, double v) {
  write_attr_raw(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &v);
}

void write_attr(hid_t loc, const std::string& name, std::int64_t v) {
  write_attr_raw(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &v);
}

void write_attr(hid_t loc, const std::string& name, const std::vector<double>& v) {
  write_attr_raw(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {v.size()}, v.data());
}

void write_attr(hid_t loc, const std::string& name, const std::vector<std::uint64_t>& v,
                bool as_uint32) {
  write_attr_raw(loc, name, as_uint32 ? H5T_STD_U32LE : H5T_STD_U64LE, H5T_NATIVE_UINT64,
                 {v.size()}, v.data());
}

void write_attr(hid_t loc, const std::string& name, const std::vector<std::int32_t>& v) {
  write_attr_raw(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT32, {v.size()}, v.data());
}

void write_attr(hid_t loc, const std::string& name, const std::string& v) {
  Handle type(H5Tcopy(H5T_C_S1));
  if (!type.valid()) throw std::runtime_error("cannot create string type");
  check(H5Tset_size(type.get(), v.empty() ? 1 : v.size()), "cannot size string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "cannot pad string type");
  const std::string buf = v.empty() ? std::string(1, '\0') : v;
  write_attr_raw(loc, name, type.get(), type.get(), {}, buf.data());
}

std::optional<std::vector<double>> read_attr_doubles(hid_t loc, const std::string& name) {
  if (!has_attr(loc, name)) return std::nullopt;
  hsize_t n = 0;
  H5T_class_t cls{};
  Handle attr = open_attr(loc, name, n, cls);
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    throw std::runtime_error("attribute " + name + " is not numeric");
  std::vector<double> v(n);
  if (n > 0)
    check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, v.data()), "cannot read attribute " + name);
  return v;
}

std::optional<std::vector<std::int64_t>> read_attr_ints(hid_t loc, const std::string& name) {
  if (!has_attr(loc, name)) return std::nullopt;
  hsize_t n = 0;
  H5T_class_t cls{};
  Handle attr = open_attr(loc, name, n, cls);
  if (cls != H5T_INTEGER) throw std::runtime_error("attribute " + name + " is not an integer");
  std::vector<std::int64_t> v(n);
  if (n > 0)
    check(H5Aread(attr.get(), H5T_NATIVE_INT64, v.data()), "cannot read attribute " + name);
  return v;
}

std::optional<std::string> read_attr_string(hid_t loc, const std::string& name) {
  if (!has_attr(loc, name)) return std::nullopt;
  hsize_t n = 0;
  H5T_class_t cls{};
  Handle attr = open_attr(loc, name, n, cls);
  if (cls != H5T_STRING) throw std::runtime_error("attribute " + name + " is not a string");
  if (n != 1) throw std::runtime_error("attribute " + name + " is not a single string");
  Handle ftype(H5Aget_type(attr.get()));
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Handle mtype(H5Tcopy(H5T_C_S1));
    check(H5Tset_size(mtype.get(), H5T_VARIABLE), "string type");
    char* p = nullptr;
    check(H5Aread(attr.get(), mtype.get(), &p), "cannot read attribute " + name);
    std::string s = p ? std::string(p) : std::string();
    Handle space(H5Aget_space(attr.get()));
    H5Dvlen_reclaim(mtype.get(), space.get(), H5P_DEFAULT, &p);
    return s;
  }
  const std::size_t size = H5Tget_size(ftype.get());
  if (size == 0 || size > (std::size_t{1} << 30))
    throw std::runtime_error("attribute " + name + " has an invalid string size");
  Handle mtype(H5Tcopy(H5T_C_S1));
  check(H5Tset_size(mtype.get(), size + 1), "string type");
  std::string buf(size + 1, '\0');
  check(H5Aread(attr.get(), mtype.get(), buf.data()), "cannot read attribute " + name);
  const std::size_t end = buf.find('\0');
  if (end != std::string::npos) buf.resize(end);
  return buf;
}

namespace {

//! Rows per chunk of a compressed dataset of this shape (0: not chunked).
hsize_t chunk_rows(const std::vector<hsize_t>& dims, int gzip_level) {
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  if (gzip_level <= 0 || n == 0)
    return 0;  // a chunk cannot be empty: empty datasets stay contiguous
  const hsize_t row = n / dims[0];
  return std::min(dims[0], std::max<hsize_t>(1, kChunkElements / row));
}

//! Creates the dataset of write_dataset (compact attributes; chunked through
//! shuffle and deflate when gzip_level > 0).
Handle create_dataset(hid_t loc, const std::string& name, hid_t file_type,
                      const std::vector<hsize_t>& dims, int gzip_level) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  if (!space.valid()) throw std::runtime_error("cannot create dataspace for " + name);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (!dcpl.valid() || H5Pset_attr_phase_change(dcpl.get(), kMaxCompact, kMinDense) < 0)
    throw std::runtime_error("cannot set up dataset " + name);
  if (gzip_level < 0 || gzip_level > 9)
    throw std::invalid_argument("write_dataset: gzip level " + std::to_string(gzip_level) + " of " +
                                name + " is not 0..9");
  if (const hsize_t rows = chunk_rows(dims, gzip_level); rows > 0) {
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 || H5Zfilter_avail(H5Z_FILTER_SHUFFLE) <= 0)
      throw std::runtime_error("this HDF5 library has no deflate (gzip) or shuffle filter for " +
                               name + "; set output.compression = \"none\"");
    std::vector<hsize_t> chunk(dims);
    chunk[0] = rows;
    if (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
        H5Pset_shuffle(dcpl.get()) < 0 ||
        H5Pset_deflate(dcpl.get(), static_cast<unsigned>(gzip_level)) < 0)
      throw std::runtime_error("cannot set up the compressed dataset " + name);
  }
  Handle dset(
      H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!dset.valid()) throw std::runtime_error("cannot create dataset " + name);
  return dset;
}

}  // namespace

Handle write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                     const std::vector<hsize_t>& dims, const void* data, int gzip_level) {
  Handle dset = create_dataset(loc, name, file_type, dims, gzip_level);
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  if (n > 0)
    check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "cannot write dataset " + name);
  return dset;
}

Handle write_dataset_rows(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                          std::size_t elem_size, const std::vector<hsize_t>& dims,
                          const RowFiller& fill, int gzip_level) {
  Handle dset = create_dataset(loc, name, file_type, dims, gzip_level);
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  if (n == 0) return dset;
  const hsize_t row = n / dims[0];
  // Whole chunks per block, so that no chunk is filtered twice.
  hsize_t block = std::max<hsize_t>(1, kWriteBlockElements / row);
  if (const hsize_t c = chunk_rows(dims, gzip_level); c > 0) block = std::max(c, block / c * c);
  block = std::min(block, dims[0]);
  std::vector<unsigned char> buf(block * row * elem_size);
  Handle file_space(H5Dget_space(dset.get()));
  if (!file_space.valid()) throw std::runtime_error("cannot write dataset " + name);
  for (hsize_t first = 0; first < dims[0]; first += block) {
    const hsize_t rows = std::min(block, dims[0] - first);
    fill(first, rows, buf.data());
    std::vector<hsize_t> start(dims.size(), 0), count(dims);
    start[0] = first;
    count[0] = rows;
    Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
    if (!mem_space.valid() || H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(),
                                                  nullptr, count.data(), nullptr) < 0)
      throw std::runtime_error("cannot select rows of dataset " + name);
    check(
        H5Dwrite(dset.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, buf.data()),
        "cannot write dataset " + name);
  }
  return dset;
}

DatasetInfo dataset_info(hid_t loc, const std::string& name) {
  Handle dset(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!dset.valid()) throw std::runtime_error("cannot open dataset");
  Handle space(H5Dget_space(dset.get()));
  if (!space.valid()) throw std::runtime_error("cannot read the dataset's shape");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0 || rank > 32) throw std::runtime_error("cannot read the dataset's shape");
  DatasetInfo info;
  info.dims.resize(rank);
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), info.dims.data(), nullptr) < 0)
    throw std::runtime_error("cannot read the dataset's shape");
  Handle type(H5Dget_type(dset.get()));
  if (!type.valid()) throw std::runtime_error("cannot read the dataset's type");
  info.type_class = H5Tget_class(type.get());
  info.type_size = H5Tget_size(type.get());
  if (info.type_class == H5T_INTEGER) info.is_signed = H5Tget_sign(type.get()) == H5T_SGN_2;
  return info;
}

void read_dataset(hid_t loc, const std::string& name, hid_t mem_type, void* out) {
  Handle dset(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!dset.valid()) throw std::runtime_error("cannot open dataset");
  check(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out),
        "cannot read the dataset's values (file damaged or truncated?)");
}

void read_rows(hid_t loc, const std::string& name, hid_t mem_type, hsize_t first, hsize_t count,
               void* out) {
  Handle dset(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!dset.valid()) throw std::runtime_error("cannot open dataset");
  Handle file_space(H5Dget_space(dset.get()));
  const int rank = H5Sget_simple_extent_ndims(file_space.get());
  if (rank < 1 || rank > 2) throw std::runtime_error("dataset is not 1- or 2-dimensional");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(file_space.get(), dims, nullptr);
  if (first + count > dims[0]) throw std::runtime_error("rows beyond the end of the dataset");
  if (count == 0) return;
  const hsize_t start[2] = {first, 0}, size[2] = {count, dims[1]};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, size, nullptr),
        "cannot select rows");
  Handle mem_space(H5Screate_simple(rank, size, nullptr));
  check(H5Dread(dset.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, out),
        "cannot read the dataset's values (file damaged or truncated?)");
}

}  // namespace virial::io::h5
