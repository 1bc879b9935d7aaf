// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent field MESH -o OUT.ply`: the prominent field (paper §3, METHOD.md §1-5) and every quantity it
// is built from, written as float vertex properties of a binary PLY.

#include "common.h"

#include <prominent/surface_mesh/compute_field.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

namespace prominent::cli {

namespace {

struct Field_command_options {
  std::string input;
  std::string output;
  Field_options field;
  Common_options common;
};

/// returns the output columns, exactly the documented properties of `prominent field`, in their order.
io::Vertex_table make_table(const surface_mesh::Field_values& values) {
  const std::size_t n = values.differential_quantities.size();
  io::Vertex_table table;
  auto add = [&](const std::string& name, const auto& value_of) {
    std::vector<float> column(n);
    for (std::size_t v = 0; v < n; ++v) column[v] = static_cast<float>(value_of(v));
    table.add(name, std::move(column));
  };
  auto add_vector = [&](const std::string& prefix,
                        const std::vector<surface_mesh::Kernel::Vector_3>& vectors) {
    add(prefix + "x", [&](std::size_t v) { return vectors[v].x(); });
    add(prefix + "y", [&](std::size_t v) { return vectors[v].y(); });
    add(prefix + "z", [&](std::size_t v) { return vectors[v].z(); });
  };
  const auto& dq = values.differential_quantities;
  add("nx", [&](std::size_t v) { return dq[v].normal.x(); });
  add("ny", [&](std::size_t v) { return dq[v].normal.y(); });
  add("nz", [&](std::size_t v) { return dq[v].normal.z(); });
  add("k1", [&](std::size_t v) { return dq[v].k1; });
  add("k2", [&](std::size_t v) { return dq[v].k2; });
  add("t1_x", [&](std::size_t v) { return dq[v].t1.x(); });
  add("t1_y", [&](std::size_t v) { return dq[v].t1.y(); });
  add("t1_z", [&](std::size_t v) { return dq[v].t1.z(); });
  add_vector("base_n", values.base_normals);
  add_vector("relief_", values.relief_directions);
  add("relief_residual", [&](std::size_t v) { return values.relief_residuals[v]; });
  add("alpha", [&](std::size_t v) { return values.alphas[v]; });
  add("beta", [&](std::size_t v) { return values.betas[v]; });
  add_vector("prominent_", values.prominent_directions);
  add("prominent_curvature", [&](std::size_t v) { return values.prominent_curvatures[v]; });
  return table;
}

/// runs the subcommand.
int run_field(const Field_command_options& options) {
  check_output_path(options.output, options.input, {".ply"});
  const Messages messages(options.common.is_quiet);
  const Thread_limit thread_limit(options.common.threads);
  surface_mesh::Field_settings settings = resolve_field_options(options.field);
  settings.threads = options.common.threads;

  const auto read_start = std::chrono::steady_clock::now();
  Loaded_mesh loaded = load_mesh(options.input, messages);
  const double read_seconds = seconds_since(read_start);

  surface_mesh::Field_values values;
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress("field", messages.shows_progress());
    settings.progress = [&progress](double fraction) { progress.update(fraction); };
    values = surface_mesh::compute_field(loaded.mesh, settings);
  }
  const double seconds = seconds_since(start);
  const Prominent_field_result& result = values.result;
  if (values.prominent_directions.size() != loaded.mesh.number_of_vertices())
    throw std::runtime_error("the field has " + std::to_string(values.prominent_directions.size()) +
                             " values for " + std::to_string(loaded.mesh.number_of_vertices()) + " vertices");

  print_field_parameters(messages, settings, result);
  print_field_summary(messages, result);
  if (!result.is_solved) {
    std::ostringstream error;
    error.precision(3);
    error << options.input << ": the field solve failed (relative residual " << result.field.relative_residual
          << " after " << result.field.iterations << " iterations)";
    if (settings.solver == Field_solver::conjugate_gradient) error << "; try --solver direct";
    throw std::runtime_error(error.str());
  }

  const auto write_start = std::chrono::steady_clock::now();
  io::write_mesh(options.output, loaded.mesh, make_table(values), io::Write_options{options.input});
  const double write_seconds = seconds_since(write_start);

  std::ostringstream timings;
  timings.precision(3);
  timings << "timings: read " << read_seconds << " s";
  for (const auto& [stage, stage_seconds] : values.stage_seconds)
    timings << ", " << stage << " " << stage_seconds << " s";
  timings << ", write " << write_seconds << " s";
  messages.print(timings.str());
  if (!loaded.attributes.columns.empty() || !loaded.attributes.colors.empty())
    messages.print("note: the input's own vertex properties are not carried over");
  std::ostringstream summary;
  summary.precision(3);
  summary << "field: " << result.number_of_vertices << " vertices in " << seconds << " s; wrote "
          << options.output;
  messages.print(summary.str());
  return exit_success;
}

}  // namespace

Command add_field_command(CLI::App& app) {
  auto options = std::make_shared<Field_command_options>();
  CLI::App* command = app.add_subcommand(
      "field", "compute the prominent field and the quantities it is built from (binary PLY output)");
  command->add_option("mesh", options->input, "input mesh (.ply, .off, .obj, .stl)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "output .ply with the quantities as float vertex properties")
      ->required();
  add_field_options(*command, options->field);
  add_common_options(*command, options->common);
  return Command{command, [options] { return run_field(*options); }};
}

}  // namespace prominent::cli
