#pragma once
//! The output folder of a new run: created and checked writable, and refused
//! when it holds another run's outputs, unless the run was asked to replace
//! them (`virial run --overwrite`), which then deletes exactly those files.
#include <string>
#include <vector>

namespace virial::driver {

//! The files in `dir` that a run writes (snapshot_NNNN.h5 and the pieces
//! snapshot_NNNN.K.hdf5 (or .K.h5) of sets, statistics.txt, sinks.txt, params-used.toml,
//! the checkpoints under restart/, and their .tmp files), as paths relative
//! to `dir`, sorted. Anything else in the folder is not a run's.
std::vector<std::string> run_outputs(const std::string& dir);

//! Throws InputError, naming the folder, a few of the files and --overwrite,
//! when `dir` holds another run's outputs and `overwrite` is false.
void check_output_dir_unused(const std::string& dir, bool overwrite);

//! Deletes run_outputs(dir) except the files `keep` names and every file of
//! a kept snapshot (the pieces NAME.K.hdf5 or NAME.K.h5 of a set kept by its
//! stem or a piece: the run's own IC file may be an old snapshot or set
//! there), then the folders under restart/ that
//! are left empty. Throws RuntimeFailure naming the file it cannot delete.
void clear_run_outputs(const std::string& dir, const std::vector<std::string>& keep);

//! Creates `dir` (and its parents) and checks that files can be made in it;
//! InputError naming it otherwise.
void make_output_dir(const std::string& dir);

}  // namespace virial::driver
