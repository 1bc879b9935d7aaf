// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: one mesh reader (the format is the compile definition PROMINENT_FUZZ_EXTENSION:
// ".ply" covers ASCII, both binary byte orders and triangle strips; ".off", ".obj", ".stl"), then what
// every command does with what it read: validation, the repair into a manifold mesh when it is needed,
// the degenerate-face count of the processing commands and, for `prominent info`, the full report.
// Any input must end in a mesh or a `Mesh_io_error`; anything else (a crash, another exception, a
// sanitizer report, an allocation beyond -malloc_limit_mb, a hang) is a bug.

#include "fuzz_support.h"

#include <prominent/io/mesh_io.h>
#include <prominent/io/mesh_report.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = prominent::fuzz::scratch_path(PROMINENT_FUZZ_EXTENSION);
  prominent::fuzz::write_file(path, data, size);
  try {
    prominent::io::Mesh mesh;
    prominent::io::Vertex_table attributes;
    prominent::io::read_mesh(path, mesh, &attributes);
    prominent::io::count_degenerate_faces(mesh);
  } catch (const prominent::io::Mesh_io_error&) {
    return 0;  // refused with a message: what a malformed file must get
  }
  // The report reads the soup as stored and repairs a copy of it in full (CGAL's repair and orientation),
  // which the reader skips on a valid mesh.
  prominent::io::compute_mesh_report(path);
  return 0;
}
