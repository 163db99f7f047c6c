#pragma once
//! Thin RAII and function layer over the HDF5 C API used by snapshots and
//! checkpoints: owning handles, a guard that silences HDF5's error stacks,
//! typed attribute and dataset access that throws instead of printing.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace virial::io::h5 {

//! Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  ~Handle() { reset(); }
  //! The raw identifier (for HDF5 calls).
  hid_t get() const { return id_; }
  //! True when the identifier is valid (the call that produced it succeeded).
  bool valid() const { return id_ >= 0; }
  //! Closes the identifier now; returns false when the close failed.
  bool reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
};

//! Silences HDF5's automatic error printing for its lifetime (restores it after).
class QuietErrors {
 public:
  QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors();

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

//! Opens an HDF5 file read-only; closing it closes every object still open in
//! it (H5F_CLOSE_STRONG), so nothing leaks when reading a damaged file fails.
//! The handle is invalid when the file cannot be opened.
Handle open_readonly(const std::string& path);

//! Creates (truncates) an HDF5 file in the HDF5 1.8 file format, whose
//! metadata (superblock, object headers, heaps, B-trees) carry checksums, so
//! that a damaged file is rejected by the library instead of being misread.
//! The handle is invalid when the file cannot be created.
Handle create_file(const std::string& path);

//! Writes the HDF5 file `path` so that it is either whole or absent:
//! `fill(file)` writes a new `path`.tmp (create_file), which is flushed,
//! closed, fsync'ed and renamed over `path` (io::commit_file). `what` names
//! the output in messages (e.g. "snapshot"). Throws InputError when the
//! folder cannot hold the file (io::check_output_folder), RuntimeFailure
//! "cannot write WHAT 'PATH': REASON; nothing was written" for any other
//! failure (fill's exceptions included); then the temporary is removed and
//! an earlier `path` is left as it was.
void write_file_atomically(const std::string& path, const std::string& what,
                           const std::function<void(hid_t file)>& fill);

//! Creates a group whose links and attributes are stored compactly in its
//! (checksummed) object header rather than in an unchecksummed fractal heap.
Handle create_group(hid_t loc, const std::string& name);

//! True when the object (group or dataset) at `path` exists below `loc`.
bool exists(hid_t loc, const std::string& path);
//! True when `loc` has an attribute called `name`.
bool has_attr(hid_t loc, const std::string& name);

//! Writes a scalar double attribute (replacing nothing: the object is new).
void write_attr(hid_t loc, const std::string& name, double v);
//! Writes a scalar 64-bit integer attribute.
void write_attr(hid_t loc, const std::string& name, std::int64_t v);
//! Writes a 1-D double array attribute.
void write_attr(hid_t loc, const std::string& name, const std::vector<double>& v);
//! Writes a 1-D array attribute of unsigned 32-bit or 64-bit integers.
void write_attr(hid_t loc, const std::string& name, const std::vector<std::uint64_t>& v,
                bool as_uint32 = false);
//! Writes a 1-D int32 array attribute.
void write_attr(hid_t loc, const std::string& name, const std::vector<std::int32_t>& v);
//! Writes a fixed-length string attribute.
void write_attr(hid_t loc, const std::string& name, const std::string& v);

//! Reads any numeric attribute as doubles (empty optional when absent; throws
//! std::runtime_error with a short reason when unreadable).
std::optional<std::vector<double>> read_attr_doubles(hid_t loc, const std::string& name);
//! Reads any integer attribute as signed 64-bit values (empty when absent).
std::optional<std::vector<std::int64_t>> read_attr_ints(hid_t loc, const std::string& name);
//! Reads a string attribute (fixed or variable length; empty when absent).
std::optional<std::string> read_attr_string(hid_t loc, const std::string& name);

//! Creates a dataset of the given file type and shape and writes `data` (memory
//! type mem_type); its attributes are kept compact (checksummed object header).
//! `gzip_level` 1..9 stores it chunked (kChunkElements values per chunk, whole
//! rows) through the shuffle and deflate filters (lossless); 0 contiguous.
//! Throws std::runtime_error when the HDF5 library has no deflate filter.
Handle write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                     const std::vector<hsize_t>& dims, const void* data, int gzip_level = 0);

//! Fills `rows` rows from row `first` on into `buf` (row-major, memory type
//! of the dataset).
using RowFiller = std::function<void(hsize_t first, hsize_t rows, void* buf)>;

//! As write_dataset, with the data made block by block of whole rows by
//! `fill` (kWriteBlockElements values at a time, whole chunks when
//! compressed): the same file as write_dataset of the whole array, with a
//! buffer of one block instead of a copy of the field. `elem_size` is the
//! size of one value of mem_type.
Handle write_dataset_rows(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                          std::size_t elem_size, const std::vector<hsize_t>& dims,
                          const RowFiller& fill, int gzip_level = 0);

//! Values made and written at a time by write_dataset_rows: 2^18 (2 MiB of doubles).
inline constexpr hsize_t kWriteBlockElements = hsize_t{1} << 18;

//! Values per chunk of a compressed dataset: 2^16 (512 KiB of doubles), under
//! HDF5's default 1 MiB chunk cache, so reading a range of rows decompresses
//! each chunk once; large enough that the filters see long runs of one field.
inline constexpr hsize_t kChunkElements = hsize_t{1} << 16;

//! Shape and storage class of an existing dataset.
struct DatasetInfo {
  std::vector<hsize_t> dims;
  H5T_class_t type_class = H5T_NO_CLASS;
  std::size_t type_size = 0;
  bool is_signed = false;
};
//! Shape and type of dataset `name` under `loc` (throws std::runtime_error when unreadable).
DatasetInfo dataset_info(hid_t loc, const std::string& name);
//! Reads the whole dataset into `out` with memory type mem_type (HDF5 converts).
void read_dataset(hid_t loc, const std::string& name, hid_t mem_type, void* out);
//! Reads rows [first, first + count) (along the first dimension; all columns)
//! of a 1- or 2-dimensional dataset into `out`.
void read_rows(hid_t loc, const std::string& name, hid_t mem_type, hsize_t first, hsize_t count,
               void* out);

}  // namespace virial::io::h5
