// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_IO_ATOMIC_FILE_H
#define PROMINENT_SRC_IO_ATOMIC_FILE_H

// Internal to the library and the CLI: how every output file (meshes, PNG images, SVG drawings) is
// written. The bytes go to a temporary file next to the target, renamed onto it only once complete and
// on disk, so that whatever happens to the process (an error, a full disk, SIGKILL) the target is either
// the previous file or the complete new one. The temporary is `.NAME.tmp-XXXXXX` (hidden) in the
// target's directory, locked (flock) while its writer lives: a later write of the same target removes
// the temporaries of writers that died, and leaves alone those of writers still running, so two runs
// writing the same output end with one complete file and nothing else.

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace prominent::io {

/// A temporary file renamed onto `path` by `commit`, removed otherwise. Throws `Mesh_io_error` (naming
/// `path`, with the system's reason) when the file cannot be created, written or renamed.
class Atomic_file {
 public:
  /// removes the stale temporaries of `path` (of writers that died) and creates a new one.
  explicit Atomic_file(const std::string& path);
  /// removes the temporary unless `commit` succeeded.
  ~Atomic_file();
  Atomic_file(const Atomic_file&) = delete;
  Atomic_file& operator=(const Atomic_file&) = delete;

  /// appends `size` bytes.
  void write(const void* data, std::size_t size);
  /// appends text.
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// returns the stream of the temporary file, for encoders that write through stdio (libpng); its
  /// errors are reported by `commit`.
  std::FILE* stream() const { return stream_; }
  /// flushes, syncs and closes the temporary file, renames it onto the target and syncs the directory.
  void commit();

  /// returns the temporary's path.
  const std::string& temporary_path() const { return temporary_; }

 private:
  [[noreturn]] void fail(int error);
  void discard();

  std::string path_;
  std::string temporary_;
  int descriptor_ = -1;  ///< holds the lock until the end
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

/// returns the prefix of the temporaries of `path`: its directory, then `.NAME.tmp-`.
std::string temporary_prefix(const std::string& path);

/// removes the temporaries of `path` that no living writer holds; returns how many were removed.
std::size_t remove_stale_temporaries(const std::string& path);

}  // namespace prominent::io

#endif  // PROMINENT_SRC_IO_ATOMIC_FILE_H
