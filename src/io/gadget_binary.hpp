#pragma once
//! GADGET format-1 and format-2 binary IC files (as written by N-GenIC and
//! MUSIC): Fortran-record blocks HEAD, POS, VEL, ID, MASS, U; format 2 adds an
//! 8-byte label record before each block. Either byte order (detected from
//! the first record marker), 32- or 64-bit IDs and single or double precision
//! (detected from the block sizes). 3D only. Read via io::read_particles.
#include <string>

#include "io/snapshot.hpp"

namespace virial::io {

//! True when the file starts like a GADGET binary (first record marker 256, or 8 + label).
bool looks_like_gadget_binary(const std::string& path);

//! Header, blocks and their shapes of a GADGET binary (no validation of particle values).
FileSummary inspect_gadget_binary(const std::string& path);

//! The HEAD block of a GADGET binary only (counts, npartTotal, num_files,
//! time, box; no blocks listed), for finding the files of a multi-file IC.
FileSummary inspect_gadget_header(const std::string& path);

//! Reads rows [rows.first[t], + rows.count[t]) of each type t of one GADGET
//! binary (which may be one file of a multi-file IC) into out.store entries
//! from at[t] on (the store is already sized; types 1-5 become
//! collisionless), and the header into out.meta and out.box. Not validated
//! (read_particles and read_particle_parts validate the whole store). Dim
//! must be 3 (InputError otherwise).
template <int Dim>
void read_gadget_rows(const std::string& path, const RowRange& rows,
                      const std::array<std::size_t, 6>& at, Loaded<Dim>& out);

//! Reads and validates one GADGET binary file; Dim must be 3 (InputError otherwise).
template <int Dim>
Loaded<Dim> read_gadget_binary(const std::string& path);

}  // namespace virial::io
