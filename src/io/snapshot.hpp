#pragma once
//! HDF5 snapshots and IC files in the GADGET/SWIFT layout (docs/interface.md §5).
//! Writing and reading are generated from ParticleStore::for_each_field; the
//! reader also accepts other codes' GADGET/SWIFT-style HDF5 files and GADGET
//! format-1/-2 binaries (io/gadget_binary.hpp), and validates what it reads.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "core/units.hpp"

namespace virial::io {

//! A gas dataset that is not a store field but follows from each written
//! particle's density and specific energy (the cooling module's Temperature,
//! ElectronAbundance, ...): physical values in cgs, dimensionless or in K.
struct DerivedGasField {
  std::string name;                 //!< dataset name, e.g. "Temperature"
  std::string description;          //!< the Description attribute
  double temperature_exponent = 0;  //!< U_T exponent: 1 for kelvin, 0 for a number
  std::vector<double> values;       //!< one per gas particle written, in file order
};

//! Header quantities that are not particle fields.
struct SnapshotMeta {
  double time = 0;       //!< simulated time [T]
  double redshift = 0;   //!< 0 for non-cosmological runs
  double softening = 0;  //!< gravitational softening epsilon [L]; 0 = absent from the file
  UnitSystem units;      //!< code units in cgs (/Units group)
  //! The run's parameters as ("section:key", value) pairs, written as the
  //! string attributes of /Parameters (empty: an empty group).
  std::vector<std::pair<std::string, std::string>> parameters;
  //! Adiabatic index of the gas: the units of the Entropy field (A = P /
  //! rho^gamma) depend on it. Runs set hydro.gamma, `virial ic` the problem's;
  //! read_particles recovers it from the Entropy units of our own files.
  double gamma = 5.0 / 3.0;
  //! True when read_particles found gamma in the file (the Entropy units);
  //! false for files of other codes and files without gas.
  bool gamma_in_file = false;
  //! Cosmology attributes Omega0, OmegaLambda, HubbleParam (GADGET header;
  //! Omega0 = 0: not a cosmological file).
  double omega0 = 0, omega_lambda = 0, hubble_param = 1;
  //! Cosmological files: the comoving index gamma_c of the gas's equation of
  //! state (sph/eos.hpp), which sets the a-scale exponents of Pressure and
  //! Entropy (docs/interface.md); 0: gamma_c = gamma (adiabatic gas).
  double comoving_gamma = 0;
  //! Deflate level 1..9 of the particle datasets (chunked, shuffle filter
  //! first; output.compression "gzip:N"); 0 stores them uncompressed.
  int gzip_level = 0;
  //! Runs with star formation: gas carries StarFormationRates (written only then).
  bool star_formation = false;
  //! Empty, or the derived gas datasets of the gas particles with these
  //! densities and specific energies (as stored: comoving density in
  //! cosmological files), written after the store's fields.
  std::function<std::vector<DerivedGasField>(std::span<const double> rho,
                                             std::span<const double> u)>
      derived_gas = {};
};

//! SWIFT's cosmological exponents of a dataset: physical = a^a h^h x stored.
struct ScaleExponents {
  double a = 0, h = 0;
};

//! The exponents of dataset `name` of dimensions `dims` in a cosmological
//! file of `meta` (docs/interface.md "Snapshot attributes"): comoving
//! Coordinates, SmoothingLength, Density (a^1, a^1, a^-3), GADGET's sqrt(a)
//! dx/dt Velocities (a^1/2), the comoving Potential (a^-1), the comoving
//! Pressure A rho_c^gamma_c (a^(-3 gamma_c)) and Entropy (a^(3 (gamma -
//! gamma_c))), physical InternalEnergy and Acceleration; h^-(l + m + t) for
//! lengths and masses in units per h (velocities without). {0, 0} for a file
//! that is not cosmological. Throws std::logic_error for a dataset it does
//! not know (every snapshot field must be listed).
ScaleExponents scale_exponents(std::string_view name, const Dimensions& dims,
                               const SnapshotMeta& meta);

//! Writes store + box as an HDF5 snapshot (docs/interface.md §5), atomically:
//! "<path>.tmp" is written, flushed, fsync'ed and renamed to `path`. Gas goes
//! to /PartType0, collisionless particles to /PartType1 (each in store order).
//! Throws InputError when the target folder is missing or not writable,
//! RuntimeFailure when the write fails; never leaves a partial file.
template <int Dim>
void write_snapshot(const std::string& path, const ParticleStore<Dim>& store, const Box<Dim>& box,
                    const SnapshotMeta& meta);

//! Where one file sits in a snapshot of several files (GADGET's convention:
//! NAME.0.hdf5 ... NAME.(n-1).hdf5, each with its own NumPart_ThisFile;
//! io/snapshot_files.hpp).
struct FilePiece {
  int num_files = 1;                     //!< NumFilesPerSnapshot
  std::array<std::uint64_t, 6> total{};  //!< NumPart_Total: particles per type in all files
};

//! write_snapshot for one file of a multi-file snapshot: the header carries
//! `piece` (NumFilesPerSnapshot, NumPart_Total with its high words) and this
//! store's counts as NumPart_ThisFile. Atomic like write_snapshot.
template <int Dim>
void write_snapshot_piece(const std::string& path, const ParticleStore<Dim>& store,
                          const Box<Dim>& box, const SnapshotMeta& meta, const FilePiece& piece);

//! One dataset of a file, for `virial info`.
struct DatasetSummary {
  std::string group;                //!< e.g. "PartType0" (GADGET binary: block name)
  std::string name;                 //!< e.g. "Coordinates"
  std::vector<std::uint64_t> dims;  //!< shape
  std::string type;                 //!< e.g. "float64", "uint64", "float32"
  std::string units;                //!< e.g. "L^1 M^0 t^-1" or "" when unknown
};

//! What a snapshot or IC file holds (any supported format), before choosing Dim.
struct FileSummary {
  std::string format;                    //!< "HDF5", "GADGET format 1 (little-endian)", ...
  int dimension = 3;                     //!< 1, 2 or 3 (Header/Dimension; 3 when absent)
  std::array<std::uint64_t, 6> count{};  //!< particles per GADGET type (NumPart_ThisFile)
  //! NumPart_Total: particles per type in all files of the snapshot
  std::array<std::uint64_t, 6> count_total{};
  std::array<double, 6> mass_table{};  //!< MassTable (0: masses per particle)
  double time = 0;
  double redshift = 0;
  double box_size = 0;                   //!< largest side; 0 = open boundaries
  std::array<double, 3> box_sides{};     //!< BoxSize per dimension (equal for a scalar BoxSize)
  int num_files = 1;                     //!< NumFilesPerSnapshot
  double softening = 0;                  //!< Header/Softening, 0 when absent
  UnitSystem units;                      //!< from /Units, defaults when absent
  std::vector<DatasetSummary> datasets;  //!< particle datasets (and binary blocks)
  double omega0 = 0, omega_lambda = 0, hubble_param = 1;  //!< header cosmology (0: none)
};

//! Inspects the snapshot `path` (HDF5 or GADGET binary; one file, or a set
//! by its stem or any piece: find_snapshot_files) without loading particle
//! data. A set: the first piece's header and fields, `count` and
//! `count_total` the set's, `num_files` the pieces', each dataset's first
//! dimension summed over the pieces. Throws InputError when a file is
//! missing, unreadable or not a supported format, or the set is incomplete.
FileSummary inspect(const std::string& path);

//! The summary of one file that may be a piece of a multi-file snapshot
//! (NumFilesPerSnapshot > 1; `count` is then this file's, `count_total` all
//! files'). GADGET binaries: the HEAD block only (no blocks listed).
FileSummary inspect_piece(const std::string& path);

//! Particles, domain and header of a file.
template <int Dim>
struct Loaded {
  ParticleStore<Dim> store;
  Box<Dim> box;
  SnapshotMeta meta;
};

//! Reads our snapshots, GADGET/SWIFT-style HDF5 from other codes (types 1-5
//! become collisionless) and GADGET format-1/-2 binaries (3D only), in one
//! file or as a set by its stem or any piece (find_snapshot_files; read as
//! read_particle_parts of every file's rows). Gas comes first in the store. Validates everything
//! (shapes, counts, finite values, masses > 0, internal energies >= 0, unique IDs, dimension) and
//! throws InputError naming the file, the dataset or block, the problem and a fix.
//! In 1D and 2D the gas velocities' columns d >= Dim go to vel_out
//! (FieldGroup::OutOfPlane, held for any gas): the run keeps them with
//! [mhd] and says when it drops nonzero ones without it.
template <int Dim>
Loaded<Dim> read_particles(const std::string& path);

//! Rows [first[t], first[t] + count[t]) of each particle type t of one file.
struct RowRange {
  std::array<std::uint64_t, 6> first{}, count{};
};

//! Some rows of one HDF5 file.
struct FilePart {
  std::string path;
  RowRange rows;
};

//! Reads the given rows of files (HDF5 or GADGET binaries) that may be pieces
//! of a multi-file snapshot (NumFilesPerSnapshot > 1) into one store: the
//! type-0 rows of every part (gas) first, then type 1 of every part, ...; box
//! and header from the first part (HDF5 parts must agree on BoxSize and Time). Validates like
//! read_particles; IDs are unique among the rows read (read_snapshot_set
//! checks them over all processes).
template <int Dim>
Loaded<Dim> read_particle_parts(const std::vector<FilePart>& parts);

//! Checks a freshly loaded store (finite values, masses > 0, u >= 0, h >= 0,
//! unique IDs); throws InputError starting with `what` (e.g. "IC file 'x'").
template <int Dim>
void validate_particles(const ParticleStore<Dim>& store, const std::string& what);

}  // namespace virial::io
