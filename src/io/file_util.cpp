#include "io/file_util.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/errors.hpp"

namespace virial::io {

namespace {

std::string parent_of(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string parent = p.parent_path().string();
  return parent.empty() ? std::string(".") : parent;
}

}  // namespace

void check_output_folder(const std::string& path, const std::string& what) {
  const std::string dir = parent_of(path);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw InputError("cannot write " + what + " '" + path + "': folder '" + dir +
                     "' does not exist (create it first or choose another path)");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError("cannot write " + what + " '" + path + "': folder '" + dir +
                     "' is not writable (" + std::strerror(errno) +
                     "; fix its permissions or choose another path)");
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw InputError("cannot write " + what + " '" + path +
                     "': a folder of that name exists (choose a file name)");
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

void fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw RuntimeFailure("cannot open '" + path + "' to flush it: " + std::strerror(errno));
  const int r = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems refuse fsync on folders; only regular files must succeed.
  struct stat st {};
  if (r != 0 && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    throw RuntimeFailure("cannot flush '" + path + "' to disk: " + std::strerror(err));
}

void commit_file(const std::string& tmp, const std::string& path) {
  fsync_path(tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw RuntimeFailure("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
  try {
    fsync_path(parent_of(path));
  } catch (const RuntimeFailure&) {
    // The rename has happened; a folder that cannot be fsync'ed is not an error.
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  TmpFile tmp(path + ".tmp");
  std::FILE* f = std::fopen(tmp.path().c_str(), "w");
  if (!f)
    throw RuntimeFailure("cannot write '" + path + "': cannot create '" + tmp.path() +
                         "': " + std::strerror(errno) + " (is the folder writable?)");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !written)
    throw RuntimeFailure("cannot write '" + path + "': " + std::strerror(written ? errno : err) +
                         " (is the disk full?)");
  try {
    commit_file(tmp.path(), path);
  } catch (const RuntimeFailure& e) {
    throw RuntimeFailure("cannot write '" + path + "': " + e.what());
  }
  tmp.commit();
}

TmpFile::TmpFile(std::string path) : path_(std::move(path)) {}

TmpFile::~TmpFile() {
  if (!committed_) ::unlink(path_.c_str());
}

}  // namespace virial::io
