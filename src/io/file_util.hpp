#pragma once
//! File-system functions for atomic outputs: check the target folder, fsync,
//! and a guard that removes a temporary file unless the write was committed.
#include <string>

namespace virial::io {

//! Throws InputError when the folder that would hold `path` does not exist or
//! is not writable. `what` names the output in the message (e.g. "snapshot").
void check_output_folder(const std::string& path, const std::string& what);

//! True when `path` names an existing regular file.
bool file_exists(const std::string& path);

//! Flushes `path` to disk (fsync); throws RuntimeFailure on failure.
void fsync_path(const std::string& path);

//! Renames `tmp` over `path` (atomic on POSIX) and fsyncs the folder.
void commit_file(const std::string& tmp, const std::string& path);

//! Writes `text` to `path` so that a crash leaves either the old file or the
//! whole new one: PATH.tmp is written and fsync'ed, renamed over `path`, and
//! the folder fsync'ed (the rename reaches the disk). Throws RuntimeFailure
//! naming `path` when any of it fails; `path` is then untouched.
void write_text_atomically(const std::string& path, const std::string& text);

//! Removes a temporary file when destroyed unless commit() was called.
class TmpFile {
 public:
  explicit TmpFile(std::string path);
  TmpFile(const TmpFile&) = delete;
  TmpFile& operator=(const TmpFile&) = delete;
  ~TmpFile();
  //! The temporary path.
  const std::string& path() const { return path_; }
  //! Marks the file as committed (renamed away): the destructor leaves it alone.
  void commit() { committed_ = true; }

 private:
  std::string path_;
  bool committed_ = false;
};

}  // namespace virial::io
