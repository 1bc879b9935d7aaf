// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The read-only memory map the readers parse, and the error type they throw.

#include "polygon_soup.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace prominent::io::internal {

Mesh_io_error file_error(const std::string& path, const std::string& what) {
  return Mesh_io_error(path + ": " + what);
}

File_buffer::File_buffer(const std::string& path) {
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat status {};
  if (::fstat(descriptor, &status) != 0) {
    const int error = errno;
    ::close(descriptor);
    throw file_error(path, std::string("cannot read: ") + std::strerror(error));
  }
  if (S_ISDIR(status.st_mode)) {
    ::close(descriptor);
    throw file_error(path, "is a directory, not a mesh file");
  }
  if (status.st_size == 0) {
    ::close(descriptor);
    throw file_error(path, "empty file");
  }
  size_ = static_cast<std::size_t>(status.st_size);
  void* address = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, descriptor, 0);
  const int error = errno;
  ::close(descriptor);
  if (address == MAP_FAILED) throw file_error(path, std::string("cannot read: ") + std::strerror(error));
  ::madvise(address, size_, MADV_SEQUENTIAL | MADV_WILLNEED);
  data_ = static_cast<const char*>(address);
}

File_buffer::~File_buffer() {
  ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace prominent::io::internal
