// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// read_mesh and the Vertex_table it fills.

#include "polygon_soup.h"

namespace prominent::io {

Vertex_table::Column& Vertex_table::add(std::string name, std::vector<float> values) {
  columns.push_back(Column{std::move(name), std::move(values)});
  return columns.back();
}

Vertex_table::Column& Vertex_table::set(std::string name, std::vector<float> values) {
  for (Column& column : columns)
    if (column.name == name) {
      column.values = std::move(values);
      return column;
    }
  return add(std::move(name), std::move(values));
}

const Vertex_table::Column* Vertex_table::find(const std::string& name) const {
  for (const Column& column : columns)
    if (column.name == name) return &column;
  return nullptr;
}

Read_report read_mesh(const std::string& path, Mesh& mesh, Vertex_table* attributes,
                      const Read_options& options) {
  const internal::Polygon_soup soup = internal::read_polygon_soup(path);
  return internal::build_mesh(soup, mesh, attributes, options);
}

}  // namespace prominent::io
