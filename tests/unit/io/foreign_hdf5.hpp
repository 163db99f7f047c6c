#pragma once
//! Writes GADGET/SWIFT-style HDF5 IC files with the raw HDF5 C API, the way
//! other codes do (int32 counts, float32 data, 32-bit IDs, MassTable masses),
//! so the reader is tested against files it did not write itself.
#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace virial::io::test {

//! Description of a foreign file; edit the fields to make bad variants.
struct ForeignFile {
  std::array<int, 6> npart{4, 3, 0, 0, 0, 0};
  std::array<double, 6> mass_table{0, 0.25, 0, 0, 0, 0};
  std::array<unsigned, 6> high_word{};
  std::array<unsigned, 6> total_override{};  // nonzero: written as NumPart_Total instead
  int num_files = 1;
  int dimension = 0;  // 0: no Dimension attribute
  double box = 0;
  bool float_coords = true;
  bool ids32 = true;
  // datasets per group: name -> (columns, values); columns 0 = rank 1
  std::map<std::string, std::map<std::string, std::pair<int, std::vector<double>>>> data;

  //! Fills data with valid values for npart (gas: Masses + InternalEnergy; type 1: MassTable).
  void fill_valid() {
    data.clear();
    std::uint64_t id = 1;
    for (int t = 0; t < 6; ++t) {
      const int n = npart[t];
      if (n == 0) continue;
      auto& g = data["PartType" + std::to_string(t)];
      std::vector<double> x(3 * n), v(3 * n), ids(n), m(n), u(n);
      for (int i = 0; i < n; ++i) {
        for (int d = 0; d < 3; ++d) {
          x[3 * i + d] = 0.125 * (i + 1) + 0.5 * d + 0.0625 * t;
          v[3 * i + d] = -0.25 * i + d;
        }
        ids[i] = static_cast<double>(id++);
        m[i] = 0.5 + 0.125 * i;
        u[i] = 1.5 + i;
      }
      g["Coordinates"] = {3, x};
      g["Velocities"] = {3, v};
      g["ParticleIDs"] = {0, ids};
      if (mass_table[t] == 0) g["Masses"] = {0, m};
      if (t == 0) g["InternalEnergy"] = {0, u};
    }
  }

  //! Writes the file with the HDF5 C API.
  void write(const std::string& path) const {
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t hdr = H5Gcreate2(f, "/Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hsize_t six = 6;
    auto attr = [&](const char* name, hid_t ftype, hid_t mtype, hsize_t n, const void* p) {
      hid_t sp = n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
      hid_t a = H5Acreate2(hdr, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(a, mtype, p);
      H5Aclose(a);
      H5Sclose(sp);
    };
    std::array<unsigned, 6> tot{};
    for (int t = 0; t < 6; ++t) tot[t] = total_override[t] ? total_override[t] : npart[t];
    attr("NumPart_ThisFile", H5T_STD_I32LE, H5T_NATIVE_INT, six, npart.data());
    attr("NumPart_Total", H5T_STD_U32LE, H5T_NATIVE_UINT, six, tot.data());
    attr("NumPart_Total_HighWord", H5T_STD_U32LE, H5T_NATIVE_UINT, six, high_word.data());
    attr("MassTable", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, six, mass_table.data());
    const double time = 0.75, z = 0;
    attr("Time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &time);
    attr("Redshift", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &z);
    attr("BoxSize", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &box);
    attr("NumFilesPerSnapshot", H5T_STD_I32LE, H5T_NATIVE_INT, 0, &num_files);
    if (dimension) attr("Dimension", H5T_STD_I32LE, H5T_NATIVE_INT, 0, &dimension);
    H5Gclose(hdr);
    for (const auto& [gname, sets] : data) {
      hid_t g = H5Gcreate2(f, gname.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      for (const auto& [name, cv] : sets) {
        const auto& [cols, vals] = cv;
        hsize_t dims[2] = {cols ? vals.size() / cols : vals.size(), static_cast<hsize_t>(cols)};
        hid_t sp = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
        const bool is_id = name == "ParticleIDs";
        hid_t ftype = is_id ? (ids32 ? H5T_STD_U32LE : H5T_STD_U64LE)
                            : (float_coords ? H5T_IEEE_F32LE : H5T_IEEE_F64LE);
        hid_t d = H5Dcreate2(g, name.c_str(), ftype, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (is_id) {
          std::vector<std::uint64_t> ids(vals.begin(), vals.end());
          H5Dwrite(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data());
        } else {
          H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, vals.data());
        }
        H5Dclose(d);
        H5Sclose(sp);
      }
      H5Gclose(g);
    }
    H5Fclose(f);
  }
};

}  // namespace virial::io::test
