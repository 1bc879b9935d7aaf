// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `import prominent`: the compiled core (prominent/core/*.h), the mesh I/O and the renderer for Python,
// numpy arrays in and out. One light translation unit over the installed library: no generic (CGAL
// templated) header is instantiated here. Arrays go through the readers' validation and repair
// (`io::build_mesh`) and the same copy into an `Array_mesh` as a file read by the CLI, so that a
// computation on the arrays of a file gives the CLI's numbers. The GIL is released while the core runs;
// bad input raises ValueError (arrays, options) or OSError (files) with the CLI's message.

#include <prominent/core/along_field.h>
#include <prominent/core/coloring.h>
#include <prominent/core/curves.h>
#include <prominent/core/differential_quantities.h>
#include <prominent/core/enhancement.h>
#include <prominent/core/prominent_field.h>
#include <prominent/io/mesh_io.h>
#include <prominent/io/mesh_report.h>
#include <prominent/length.h>
#include <prominent/render/render.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;

namespace prominent::python {

namespace {

using Float_array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Index_array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

/// what the messages call arrays given instead of a file.
constexpr const char* array_name = "mesh";

/// A bad argument or bad arrays: raised as ValueError.
struct Value_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// returns the rows of an (n, 3) array `array` called `what`; raises ValueError for another shape.
template <typename T, typename Array>
std::vector<std::array<T, 3>> rows_of(const Array& array, const char* what) {
  if (!array || array.ndim() != 2 || array.shape(1) != 3)
    throw Value_error(std::string(what) + " must be an (n, 3) array");
  std::vector<std::array<T, 3>> rows(std::size_t(array.shape(0)));
  auto view = array.template unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) rows[i][std::size_t(k)] = T(view(py::ssize_t(i), k));
  return rows;
}

/// A mesh given as arrays, built as the CLI builds a file's.
struct Input_mesh {
  io::Mesh mesh;
  io::Read_report report;
};

/// returns the mesh of `vertices` and `triangles`; raises ValueError when they are not a mesh, or when
/// making one would change the vertices (then per-vertex results would not match the caller's vertices).
Input_mesh input_mesh(const Float_array& vertices, const Index_array& triangles) {
  const auto points = rows_of<double>(vertices, "vertices");
  const auto faces = rows_of<std::int64_t>(triangles, "triangles");
  Input_mesh input;
  try {
    input.report = io::build_mesh(array_name, points, faces, input.mesh);
  } catch (const io::Mesh_io_error& error) {
    throw Value_error(error.what());
  }
  if (!input.report.vertex_order_preserved)
    throw Value_error(std::string(array_name) + ": the repair changed the vertices (" +
                      std::to_string(input.report.input_points) + " given, " +
                      std::to_string(input.mesh.number_of_vertices()) +
                      " after it), so per-vertex results would not match them; repair first with "
                      "prominent.repair_mesh(vertices, triangles)");
  if (input.mesh.number_of_faces() > 0 &&
      io::count_degenerate_faces(input.mesh) == input.mesh.number_of_faces())
    throw Value_error(std::string(array_name) +
                      ": every face is degenerate (collinear or repeated vertices): the mesh has no area");
  return input;
}

/// returns `value` ("2.5l", "0.25" or a number) as a length; raises ValueError naming `option`.
Length length_of(const py::handle& value, const char* option) {
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    if (const auto length = parse_length(text)) return *length;
    throw Value_error(std::string(option) + ": " + invalid_length_message(text));
  }
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
    const double number = value.cast<double>();
    if (std::isfinite(number) && number > 0) return absolute_length(number);
    throw Value_error(std::string(option) + ": " +
                      invalid_length_message(py::str(value).cast<std::string>()));
  }
  throw Value_error(std::string(option) + ": expected a length, a number or a string such as '2.5l'");
}

/// returns the number `value` of `option`, checked to lie in [low, high] as the CLI checks it.
template <typename T>
T number_in(T value, const char* option, double low, double high) {
  if (!std::isfinite(double(value)) || double(value) < low || double(value) > high) {
    std::ostringstream message;
    message << option << ": " << value << " not in [" << low << " - " << high << "]";
    throw Value_error(message.str());
  }
  return value;
}

/// returns `value` as the CLI's messages print it ("0.01", "20").
std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// returns the value of `names` called `name`, raising ValueError naming `option` otherwise.
template <typename Value>
Value choice_of(const std::map<std::string, Value>& names, const std::string& name, const char* option) {
  const auto found = names.find(name);
  if (found != names.end()) return found->second;
  std::string known;
  for (const auto& [key, value] : names) known += (known.empty() ? "" : ", ") + key;
  throw Value_error(std::string(option) + ": '" + name + "' not in {" + known + "}");
}

const std::map<std::string, Field_representation> representation_names{
    {"line", Field_representation::line}, {"vector", Field_representation::vector}};
const std::map<std::string, Field_solver> solver_names{{"cg", Field_solver::conjugate_gradient},
                                                       {"direct", Field_solver::direct}};
const std::map<std::string, Curvature_scalar> scalar_names{{"prominent", Curvature_scalar::prominent},
                                                           {"mean", Curvature_scalar::mean},
                                                           {"max", Curvature_scalar::maximal},
                                                           {"max-signed", Curvature_scalar::maximal_signed}};
const std::map<std::string, Color_transfer> transfer_names{{"arctan", Color_transfer::arctan},
                                                           {"linear", Color_transfer::linear}};
const std::map<std::string, Color_map_name> colormap_names{{"grey", Color_map_name::grey},
                                                           {"inverted-grey", Color_map_name::inverted_grey},
                                                           {"uniform", Color_map_name::uniform}};
const std::map<std::string, Bilateral_filter_kind> filter_names{
    {"prominent", Bilateral_filter_kind::prominent},
    {"fleishman", Bilateral_filter_kind::fleishman},
    {"normals", Bilateral_filter_kind::normals}};
const std::map<std::string, Curve_type> curve_names{{"relief", Curve_type::relief_edge},
                                                    {"ridge", Curve_type::ridge},
                                                    {"valley", Curve_type::valley},
                                                    {"demarcating", Curve_type::demarcating}};
const std::map<std::string, render::Lighting> lighting_names{{"headlight", render::Lighting::headlight},
                                                             {"lambert", render::Lighting::lambert},
                                                             {"raking", render::Lighting::raking},
                                                             {"none", render::Lighting::none}};

/// The field chain's keyword arguments: the options of `prominent field`.
Field_settings field_settings_of(const py::dict& options, int threads) {
  Field_settings settings;
  const auto take = [&](const char* name) -> std::optional<py::object> {
    if (!options.contains(name) || options[name].is_none()) return std::nullopt;
    return py::reinterpret_borrow<py::object>(options[name]);
  };
  if (auto v = take("rings")) {  // an explicit neighbourhood wins over the noise's, as in `prominent field`
    settings.jets.rings = number_in(v->cast<int>(), "rings", 1, 64);
    settings.is_scale_adaptive = false;
  }
  if (auto v = take("scale_agreement"))
    settings.scale_agreement_threshold = number_in(v->cast<double>(), "scale_agreement", 0, HUGE_VAL);
  if (auto v = take("degree")) settings.jets.degree = number_in(v->cast<int>(), "degree", 2, 4);
  if (auto v = take("base_scale")) settings.base_scale = length_of(*v, "base_scale");
  if (auto v = take("fit_radius")) settings.fit_radius = length_of(*v, "fit_radius");
  if (auto v = take("curvature_threshold"))
    settings.curvature_threshold = number_in(v->cast<double>(), "curvature_threshold", 0, HUGE_VAL);
  if (auto v = take("residual_threshold"))
    settings.residual_threshold = number_in(v->cast<double>(), "residual_threshold", 0, 1);
  if (auto v = take("strength_threshold")) settings.strength_threshold = length_of(*v, "strength_threshold");
  if (auto v = take("strength_noise_factor"))
    settings.strength_noise_factor = number_in(v->cast<double>(), "strength_noise_factor", 0, HUGE_VAL);
  if (auto v = take("bend_threshold")) settings.bend_threshold = length_of(*v, "bend_threshold");
  if (auto v = take("bend_noise_factor"))
    settings.bend_noise_factor = number_in(v->cast<double>(), "bend_noise_factor", 0, HUGE_VAL);
  if (auto v = take("literal_edge_threshold"))
    settings.literal_edge_threshold = number_in(v->cast<double>(), "literal_edge_threshold", 0, HUGE_VAL);
  if (auto v = take("constraint_weight"))
    settings.smooth.constraint_weight = number_in(v->cast<double>(), "constraint_weight", 0, HUGE_VAL);
  if (auto v = take("representation"))
    settings.smooth.representation =
        choice_of(representation_names, v->cast<std::string>(), "representation");
  if (auto v = take("solver"))
    settings.smooth.solver = choice_of(solver_names, v->cast<std::string>(), "solver");
  settings.threads = threads;
  return settings;
}

/// the names of the field chain's keyword arguments.
const std::vector<std::string> field_option_names{"rings",
                                                  "scale_agreement",
                                                  "degree",
                                                  "base_scale",
                                                  "fit_radius",
                                                  "curvature_threshold",
                                                  "residual_threshold",
                                                  "strength_threshold",
                                                  "strength_noise_factor",
                                                  "bend_threshold",
                                                  "bend_noise_factor",
                                                  "literal_edge_threshold",
                                                  "constraint_weight",
                                                  "representation",
                                                  "solver"};

/// raises TypeError for a keyword argument of `options` that is neither in `names` nor a field option
/// (when `takes_field` is set).
void check_keywords(const py::dict& options, const std::vector<std::string>& names, bool takes_field,
                    const char* function) {
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    const bool is_known = std::find(names.begin(), names.end(), name) != names.end() ||
                          (takes_field && std::find(field_option_names.begin(), field_option_names.end(),
                                                    name) != field_option_names.end());
    if (!is_known)
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + name + "'");
  }
}

/// returns the keyword argument `name` of `options`, or `fallback`.
template <typename T>
T option(const py::dict& options, const char* name, T fallback) {
  if (!options.contains(name) || options[name].is_none()) return fallback;
  return options[name].cast<T>();
}

/// runs the field chain on `mesh` without the GIL; raises RuntimeError when the solve failed.
Field_values run_field(const Array_mesh& mesh, const Field_settings& settings) {
  Field_values values;
  {
    py::gil_scoped_release release;
    values = core::compute_prominent_field(mesh, settings);
  }
  if (!values.result.is_solved) {
    std::ostringstream error;
    error.precision(3);
    error << array_name << ": the field solve failed (relative residual "
          << values.result.field.relative_residual << " after " << values.result.field.iterations
          << " iterations)";
    if (settings.smooth.solver == Field_solver::conjugate_gradient) error << "; try solver='direct'";
    throw std::runtime_error(error.str());
  }
  return values;
}

/// returns a 1-d float64 array of `values[v]` mapped through `value_of`.
template <typename Values, typename Value_of>
py::array_t<double> column(const Values& values, const Value_of& value_of) {
  py::array_t<double> out(py::ssize_t(values.size()));
  auto view = out.mutable_unchecked<1>();
  for (std::size_t v = 0; v < values.size(); ++v) view(py::ssize_t(v)) = double(value_of(values[v]));
  return out;
}

/// adds to `out` the three columns `prefix`x, y, z of `vectors`.
void add_vector(py::dict& out, const std::string& prefix, const std::vector<Eigen::Vector3d>& vectors) {
  out[py::str(prefix + "x")] = column(vectors, [](const Eigen::Vector3d& d) { return d.x(); });
  out[py::str(prefix + "y")] = column(vectors, [](const Eigen::Vector3d& d) { return d.y(); });
  out[py::str(prefix + "z")] = column(vectors, [](const Eigen::Vector3d& d) { return d.z(); });
}

/// returns the columns `prominent field` writes, with its names and in its order.
py::dict field_columns(const Field_values& values) {
  py::dict out;
  const auto& dq = values.differential_quantities;
  out["nx"] = column(dq, [](const Jet_quantities& q) { return q.normal.x(); });
  out["ny"] = column(dq, [](const Jet_quantities& q) { return q.normal.y(); });
  out["nz"] = column(dq, [](const Jet_quantities& q) { return q.normal.z(); });
  out["k1"] = column(dq, [](const Jet_quantities& q) { return q.k1; });
  out["k2"] = column(dq, [](const Jet_quantities& q) { return q.k2; });
  out["t1_x"] = column(dq, [](const Jet_quantities& q) { return q.t1.x(); });
  out["t1_y"] = column(dq, [](const Jet_quantities& q) { return q.t1.y(); });
  out["t1_z"] = column(dq, [](const Jet_quantities& q) { return q.t1.z(); });
  add_vector(out, "base_n", values.base_normals);
  add_vector(out, "relief_", values.relief_directions);
  const auto identity = [](double x) { return x; };
  out["relief_residual"] = column(values.relief_residuals, identity);
  out["relief_strength"] = column(values.relief_strengths, identity);
  out["relief_bend"] = column(values.relief_bends, identity);
  out["alpha"] = column(values.alphas, identity);
  out["beta"] = column(values.betas, identity);
  add_vector(out, "prominent_", values.prominent_directions);
  out["prominent_curvature"] = column(values.prominent_curvatures, identity);
  return out;
}

/// returns the vertices of `mesh` as an (n, 3) float64 array.
py::array_t<double> vertex_array(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({py::ssize_t(points.size()), py::ssize_t(3)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) view(py::ssize_t(i), k) = points[i][k];
  return out;
}

/// returns the triangles of `mesh` as an (m, 3) int64 array.
py::array_t<std::int64_t> triangle_array(const Array_mesh& mesh) {
  py::array_t<std::int64_t> out({py::ssize_t(mesh.triangles.size()), py::ssize_t(3)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) view(py::ssize_t(f), k) = mesh.triangles[f][std::size_t(k)];
  return out;
}

/// returns colours as an (n, 3) uint8 array.
py::array_t<std::uint8_t> color_array(const std::vector<Rgb>& colors) {
  py::array_t<std::uint8_t> out({py::ssize_t(colors.size()), py::ssize_t(3)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < colors.size(); ++i)
    for (int k = 0; k < 3; ++k) view(py::ssize_t(i), k) = colors[i][std::size_t(k)];
  return out;
}

// ---- the module's functions ----

py::object read_mesh(const std::string& path, bool properties) {
  io::Mesh mesh;
  io::Vertex_table table;
  {
    py::gil_scoped_release release;
    io::read_mesh(path, mesh, &table);
  }
  const Array_mesh arrays = io::to_array_mesh(mesh);
  py::array_t<double> vertices = vertex_array(arrays.points);
  py::array_t<std::int64_t> triangles = triangle_array(arrays);
  if (!properties) return py::make_tuple(vertices, triangles);
  py::dict columns;
  for (const io::Vertex_table::Column& c : table.columns) {
    py::array_t<float> values(py::ssize_t(c.values.size()));
    std::copy(c.values.begin(), c.values.end(), values.mutable_data());
    columns[py::str(c.name)] = values;
  }
  if (!table.colors.empty()) columns["colors"] = color_array(table.colors);
  return py::make_tuple(vertices, triangles, columns);
}

void write_mesh(const std::string& path, const Float_array& vertices, const Index_array& triangles,
                const std::optional<py::dict>& properties) {
  io::Mesh mesh;
  try {
    io::build_mesh(path, rows_of<double>(vertices, "vertices"), rows_of<std::int64_t>(triangles, "triangles"),
                   mesh, io::Read_options{false});
  } catch (const io::Mesh_io_error& error) {
    throw Value_error(error.what());
  }
  io::Vertex_table table;
  const std::size_t n = mesh.number_of_vertices();
  if (properties)
    for (const auto& [key, value] : *properties) {
      const std::string name = py::str(key);
      if (name == "colors") {
        const auto rows = rows_of<int>(
            py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(value), "colors");
        if (rows.size() != n)
          throw Value_error(path + ": colors has " + std::to_string(rows.size()) + " rows for " +
                            std::to_string(n) + " vertices");
        for (const auto& row : rows) {
          for (int channel : row)
            if (channel < 0 || channel > 255) throw Value_error(path + ": colors must lie in 0..255");
          table.colors.push_back(Rgb{std::uint8_t(row[0]), std::uint8_t(row[1]), std::uint8_t(row[2])});
        }
        continue;
      }
      const auto values = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
      if (!values || values.ndim() != 1 || std::size_t(values.shape(0)) != n)
        throw Value_error(path + ": property " + name + " must be a 1-d array of " + std::to_string(n) +
                          " values");
      table.add(name, std::vector<float>(values.data(), values.data() + n));
    }
  py::gil_scoped_release release;
  io::write_mesh(path, mesh, table);
}

py::tuple repair_mesh(const Float_array& vertices, const Index_array& triangles) {
  io::Mesh mesh;
  io::Read_report report;
  try {
    report = io::build_mesh(array_name, rows_of<double>(vertices, "vertices"),
                            rows_of<std::int64_t>(triangles, "triangles"), mesh);
  } catch (const io::Mesh_io_error& error) {
    throw Value_error(error.what());
  }
  const Array_mesh arrays = io::to_array_mesh(mesh);
  return py::make_tuple(vertex_array(arrays.points), triangle_array(arrays), report.repairs);
}

py::object info(const std::string& path) {
  std::string json;
  {
    py::gil_scoped_release release;
    json = io::write_mesh_report_json(io::compute_mesh_report(path));
  }
  return py::module_::import("json").attr("loads")(json);
}

py::dict curvature(const Float_array& vertices, const Index_array& triangles, int rings, py::object radius,
                   int degree, bool cgal_svd, int threads) {
  Differential_quantities_settings settings;
  settings.rings = number_in(rings, "rings", 1, 64);
  if (!radius.is_none()) settings.radius = length_of(radius, "radius");
  settings.degree = number_in(degree, "degree", 2, 4);
  if (cgal_svd) settings.solver = Jet_solver::cgal_svd;
  settings.threads = number_in(threads, "threads", 0, 4096);
  const Input_mesh input = input_mesh(vertices, triangles);
  std::vector<Jet_quantities> q;
  Differential_quantities_result result;
  {
    py::gil_scoped_release release;
    result = core::estimate_differential_quantities(io::to_array_mesh(input.mesh), settings, q);
  }
  py::dict out;
  out["nx"] = column(q, [](const Jet_quantities& j) { return j.normal.x(); });
  out["ny"] = column(q, [](const Jet_quantities& j) { return j.normal.y(); });
  out["nz"] = column(q, [](const Jet_quantities& j) { return j.normal.z(); });
  out["k1"] = column(q, [](const Jet_quantities& j) { return j.k1; });
  out["k2"] = column(q, [](const Jet_quantities& j) { return j.k2; });
  out["t1_x"] = column(q, [](const Jet_quantities& j) { return j.t1.x(); });
  out["t1_y"] = column(q, [](const Jet_quantities& j) { return j.t1.y(); });
  out["t1_z"] = column(q, [](const Jet_quantities& j) { return j.t1.z(); });
  out["t2_x"] = column(q, [](const Jet_quantities& j) { return j.t2.x(); });
  out["t2_y"] = column(q, [](const Jet_quantities& j) { return j.t2.y(); });
  out["t2_z"] = column(q, [](const Jet_quantities& j) { return j.t2.z(); });
  out["mean_curvature"] = column(q, [](const Jet_quantities& j) { return (j.k1 + j.k2) / 2; });
  out["gaussian_curvature"] = column(q, [](const Jet_quantities& j) { return j.k1 * j.k2; });
  if (result.jet_degree >= 3)
    for (std::size_t k = 0; k < 4; ++k)
      out[py::str("b" + std::to_string(k))] = column(q, [k](const Jet_quantities& j) { return j.b[k]; });
  return out;
}

py::dict field(const Float_array& vertices, const Index_array& triangles, int threads,
               const py::kwargs& options) {
  check_keywords(options, {}, true, "field");
  const Field_settings settings = field_settings_of(options, number_in(threads, "threads", 0, 4096));
  const Input_mesh input = input_mesh(vertices, triangles);
  return field_columns(run_field(io::to_array_mesh(input.mesh), settings));
}

py::array_t<double> enhance(const Float_array& vertices, const Index_array& triangles, int threads,
                            const py::kwargs& options) {
  check_keywords(options,
                 {"sigma_c",
                  "bilateral_iterations",
                  "inflation",
                  "flow_iterations",
                  "steps",
                  "filter",
                  "normal_iterations",
                  "normal_discrepancy",
                  "normal_scale",
                  "normal_range",
                  "normal_range_factor",
                  "normal_along",
                  "vertex_iterations",
                  "flow_on_features",
                  "pre_smoothing",
                  "flow_step",
                  "flow_cap",
                  "height_radius",
                  "tangential_iterations",
                  "outlier_threshold",
                  "plane_flatness"},
                 true, "enhance");
  Enhance_settings settings;
  settings.threads = number_in(threads, "threads", 0, 4096);
  settings.field = field_settings_of(options, settings.threads);
  const auto length = [&](const char* name, Length& target) {
    if (options.contains(name) && !options[name].is_none()) target = length_of(options[name], name);
  };
  const auto iterations = [&](const char* name, int& target) {
    if (!options.contains(name) || options[name].is_none()) return;
    if (py::isinstance<py::str>(options[name]) && options[name].cast<std::string>() == "auto")
      target = automatic_iterations;
    else if (py::isinstance<py::int_>(options[name]))
      target = number_in(options[name].cast<int>(), name, 0, 1000000);
    else
      throw Value_error(std::string(name) + ": expected 'auto' or a non-negative integer");
  };
  length("sigma_c", settings.filter_scale);
  iterations("bilateral_iterations", settings.bilateral_iterations);
  iterations("tangential_iterations", settings.tangential_iterations);
  settings.inflation_factor =
      number_in(option(options, "inflation", settings.inflation_factor), "inflation", 0, 2);
  settings.flow_iterations = default_flow_iterations;  // when `steps` asks for the flow
  iterations("flow_iterations", settings.flow_iterations);
  iterations("normal_iterations", settings.normal_iterations);
  if (options.contains("filter") && !options["filter"].is_none())
    settings.filter_kind = choice_of(filter_names, options["filter"].cast<std::string>(), "filter");
  settings.normal_discrepancy = number_in(option(options, "normal_discrepancy", settings.normal_discrepancy),
                                          "normal_discrepancy", 0.1, 10);
  length("normal_scale", settings.normal_scale);
  // "auto" (0) or a number in [low, high]
  const auto automatic_or_number = [&](const char* name, double& target, double low, double high) {
    if (!options.contains(name) || options[name].is_none()) return;
    const py::handle value = options[name];
    if (py::isinstance<py::str>(value) && value.cast<std::string>() == "auto")
      target = 0;
    else if (py::isinstance<py::str>(value))
      throw py::value_error(std::string(name) + ": expected \"auto\" or a number from " + number_text(low) +
                            " to " + number_text(high));
    else
      target = number_in(value.cast<double>(), name, low, high);
  };
  automatic_or_number("normal_range", settings.normal_range_sigma, 0.01, 2);
  automatic_or_number("normal_range_factor", settings.normal_range_factor, 0.5, 20);
  settings.normal_along_factor =
      number_in(option(options, "normal_along", settings.normal_along_factor), "normal_along", 1, 10);
  settings.outlier_threshold = number_in(option(options, "outlier_threshold", settings.outlier_threshold),
                                         "outlier_threshold", 0, 1000);
  settings.plane_flatness =
      number_in(option(options, "plane_flatness", settings.plane_flatness), "plane_flatness", 0, 100);
  settings.vertex_iterations = number_in(option(options, "vertex_iterations", settings.vertex_iterations),
                                         "vertex_iterations", 0, 1000);
  settings.is_flow_on_features_only = option(options, "flow_on_features", settings.is_flow_on_features_only);
  settings.pre_smoothing_iterations =
      number_in(option(options, "pre_smoothing", settings.pre_smoothing_iterations), "pre_smoothing", 0, 100);
  length("flow_step", settings.flow_step);
  length("flow_cap", settings.flow_step_cap);
  length("height_radius", settings.height_range_radius);
  const std::string steps = option(options, "steps", std::string("bilateral"));
  {
    bool bilateral = false, flow = false;
    std::stringstream list(steps);
    for (std::string step; std::getline(list, step, ',');) {
      if (step == "bilateral")
        bilateral = true;
      else if (step == "flow")
        flow = true;
      else if (!step.empty())
        throw Value_error("steps: invalid '" + steps +
                          "': expected a comma-separated list of bilateral, flow");
    }
    if (!bilateral && !flow) throw Value_error("steps: invalid '" + steps + "': no step given");
    if (!bilateral) settings.bilateral_iterations = 0;
    if (!flow) settings.flow_iterations = 0;
  }
  const Input_mesh input = input_mesh(vertices, triangles);
  Array_mesh mesh = io::to_array_mesh(input.mesh);
  Enhancement_result result;
  {
    py::gil_scoped_release release;
    result = core::enhance_relief(mesh, settings);
  }
  if (!(result.median_edge_length > 0))
    throw Value_error(std::string(array_name) + ": the median edge length is zero");
  if (result.is_field_computed && !result.field.is_solved)
    throw std::runtime_error(std::string(array_name) + ": the field solve failed");
  return vertex_array(mesh.points);
}

/// returns the curvature scalars `kind` of `values`, smoothed along the field if `along` is set.
std::vector<double> scalars_of(const Array_mesh& mesh, const Field_values& values, Curvature_scalar kind,
                               const std::optional<Length>& along, const Length& across, int threads) {
  std::vector<double> scalars(values.differential_quantities.size());
  for (std::size_t v = 0; v < scalars.size(); ++v)
    scalars[v] = curvature_scalar(values.differential_quantities[v], kind, values.prominent_directions[v]);
  if (!along) return scalars;
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(scalars.size());
  for (const auto& q : values.differential_quantities) normals.push_back(q.normal);
  Along_field_settings settings;
  settings.sigma_along = *along;
  settings.sigma_across = across;
  settings.threads = threads;
  py::gil_scoped_release release;
  return core::smooth_along_field(mesh, scalars, values.prominent_directions, normals, settings);
}

/// returns the colour mapping of the coloring keyword arguments for `scalars`.
Color_mapping mapping_of(const std::vector<double>& scalars, double lambda, const std::string& transfer,
                         const std::string& colormap) {
  Coloring_settings settings;
  settings.lambda = number_in(lambda, "lambda_", 0, HUGE_VAL);
  settings.transfer = choice_of(transfer_names, transfer, "transfer");
  settings.colormap = choice_of(colormap_names, colormap, "colormap");
  return core::make_color_mapping(scalars, settings);
}

py::dict color(const Float_array& vertices, const Index_array& triangles, const std::string& method,
               double lambda, const std::string& transfer, const std::string& colormap,
               py::object smooth_along, py::object smooth_across, int threads, const py::kwargs& options) {
  check_keywords(options, {}, true, "color");
  threads = number_in(threads, "threads", 0, 4096);
  const Curvature_scalar kind = choice_of(scalar_names, method, "method");
  const std::optional<Length> along =
      smooth_along.is_none() ? std::nullopt : std::optional<Length>(length_of(smooth_along, "smooth_along"));
  const Length across = smooth_across.is_none() ? Along_field_settings{}.sigma_across
                                                : length_of(smooth_across, "smooth_across");
  const Field_settings settings = field_settings_of(options, threads);
  const Input_mesh input = input_mesh(vertices, triangles);
  const Array_mesh mesh = io::to_array_mesh(input.mesh);
  const Field_values values = run_field(mesh, settings);
  const std::vector<double> scalars = scalars_of(mesh, values, kind, along, across, threads);
  const Color_mapping mapping = mapping_of(scalars, lambda, transfer, colormap);
  std::vector<Rgb> colors;
  core::compute_coloring(scalars, mapping, colors);
  py::dict out = field_columns(values);
  out[py::str(curvature_scalar_column(kind))] = column(scalars, [](double x) { return x; });
  out["red"] = column(colors, [](const Rgb& c) { return c[0]; }).attr("astype")("uint8");
  out["green"] = column(colors, [](const Rgb& c) { return c[1]; }).attr("astype")("uint8");
  out["blue"] = column(colors, [](const Rgb& c) { return c[2]; }).attr("astype")("uint8");
  out["colors"] = color_array(colors);
  out["lambda"] = mapping.lambda();
  return out;
}

/// returns the (width, height) of `size`: "WxH" or a pair.
std::pair<int, int> size_of(const py::object& size) {
  int width = 0, height = 0;
  if (py::isinstance<py::str>(size)) {
    const std::string text = size.cast<std::string>();
    const std::size_t x = text.find_first_of("xX");
    try {
      std::size_t used_w = 0, used_h = 0;
      if (x != std::string::npos) {
        width = std::stoi(text.substr(0, x), &used_w);
        height = std::stoi(text.substr(x + 1), &used_h);
        if (used_w != x || used_h != text.size() - x - 1) width = height = 0;
      }
    } catch (const std::exception&) {
      width = height = 0;
    }
  } else {
    const auto pair = size.cast<std::pair<int, int>>();
    width = pair.first, height = pair.second;
  }
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw Value_error("size: expected WIDTHxHEIGHT or (width, height), 16 to 16384 each");
  return {width, height};
}

py::array_t<std::uint8_t> render_mesh(const Float_array& vertices, const Index_array& triangles,
                                      const std::string& color_by, py::object colors, double lambda,
                                      const std::string& transfer, const std::string& colormap,
                                      const std::string& view, py::object azimuth, py::object elevation,
                                      double roll, bool perspective, double fov, py::object size,
                                      double scale, bool transparent, const std::string& lighting,
                                      int supersample, int threads, const py::kwargs& options) {
  check_keywords(options, {}, true, "render");
  threads = number_in(threads, "threads", 0, 4096);
  supersample = number_in(supersample, "supersample", 1, 4);
  const auto [width, height] = size_of(size);
  const Input_mesh input = input_mesh(vertices, triangles);
  const Array_mesh mesh = io::to_array_mesh(input.mesh);
  render::Scene scene;
  for (const auto& p : mesh.points) scene.positions.push_back({p.x(), p.y(), p.z()});
  for (const auto& t : mesh.triangles) scene.triangles.push_back({t[0], t[1], t[2]});
  if (!colors.is_none()) {
    const auto rows =
        rows_of<int>(py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(colors), "colors");
    if (rows.size() != mesh.size()) throw Value_error("colors: one row per vertex expected");
    for (const auto& row : rows)
      scene.colors.push_back(render::Rgb{std::uint8_t(std::clamp(row[0], 0, 255)),
                                         std::uint8_t(std::clamp(row[1], 0, 255)),
                                         std::uint8_t(std::clamp(row[2], 0, 255))});
  } else if (color_by != "none") {
    const Curvature_scalar kind = choice_of(scalar_names, color_by, "color_by");
    const Field_values values = run_field(mesh, field_settings_of(options, threads));
    const std::vector<double> scalars = scalars_of(mesh, values, kind, std::nullopt, Length{}, threads);
    std::vector<Rgb> mapped;
    core::compute_coloring(scalars, mapping_of(scalars, lambda, transfer, colormap), mapped);
    scene.colors.assign(mapped.begin(), mapped.end());
  }
  render::Render_settings settings;
  settings.width = width * supersample, settings.height = height * supersample;
  const render::Projection projection =
      perspective ? render::Projection::perspective : render::Projection::orthographic;
  if (view == "auto") {
    // as the CLI: against the mean normal when it is at least a fifth of the summed areas, else front
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double area = 0;
    for (Index f = 0; f < mesh.triangles.size(); ++f) {
      const Eigen::Vector3d n = face_area_normal(mesh, f);
      sum += n, area += n.norm();
    }
    settings.view = sum.norm() > 0.2 * area
                        ? render::view_from_direction({sum.x(), sum.y(), sum.z()}, projection)
                        : render::view_preset("front");
  } else {
    try {
      settings.view = render::view_preset(view);
    } catch (const std::invalid_argument&) {
      throw Value_error("view: '" + view + "' not in {auto, front, back, left, right, top, bottom}");
    }
  }
  settings.view.projection = projection;
  settings.view.field_of_view_degrees = number_in(fov, "fov", 1, 170);
  if (!azimuth.is_none())
    settings.view.azimuth_degrees = number_in(azimuth.cast<double>(), "azimuth", -360, 360);
  if (!elevation.is_none())
    settings.view.elevation_degrees = number_in(elevation.cast<double>(), "elevation", -90, 90);
  settings.view.roll_degrees = number_in(roll, "roll", -360, 360);
  settings.pixels_per_unit = number_in(scale, "scale", 0, HUGE_VAL) * supersample;
  settings.is_transparent = transparent;
  settings.lighting = choice_of(lighting_names, lighting, "lighting");
  settings.threads = threads;
  render::Image image;
  {
    py::gil_scoped_release release;
    image = render::downsample(render::render(scene, settings).image, supersample);
  }
  const int channels = transparent ? 4 : 3;
  py::array_t<std::uint8_t> out({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(channels)});
  auto view_out = out.mutable_unchecked<3>();
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < channels; ++c) view_out(y, x, c) = image.pixel(x, y)[c];
  return out;
}

py::list curves(const Float_array& vertices, const Index_array& triangles, const std::string& type,
                double threshold, int min_segments, int threads, const py::kwargs& options) {
  check_keywords(options, {}, true, "curves");
  const Curve_type kind = choice_of(curve_names, type, "type");
  Curves_settings settings;
  settings.type = kind;
  settings.minimal_segments = std::size_t(number_in(min_segments, "min_segments", 1, 1000000));
  threshold = number_in(threshold, "threshold", 0, HUGE_VAL);
  const Field_settings field_settings = field_settings_of(options, number_in(threads, "threads", 0, 4096));
  const Input_mesh input = input_mesh(vertices, triangles);
  const Array_mesh mesh = io::to_array_mesh(input.mesh);
  const Field_values values = run_field(mesh, field_settings);
  const Prominent_field_result& r = values.result;
  if ((kind == Curve_type::ridge || kind == Curve_type::demarcating) &&
      r.differential_quantities.jet_degree < 3)
    throw Value_error(type + " curves need jets of degree 3 or more (degree)");
  // the CLI's defaults (curve_lines.cpp): the step strength, 1 / l, or 0.5 / l^2
  if (!(threshold > 0)) {
    const double l = r.median_edge_length;
    if (kind == Curve_type::relief_edge)
      threshold = r.strength_threshold;
    else if (kind == Curve_type::demarcating)
      threshold = 0.5 / (l * l);
    else
      threshold = 1.0 / l;
  }
  settings.strength_threshold = threshold;
  std::vector<Feature_polyline<>> polylines;
  {
    py::gil_scoped_release release;
    core::extract_curves(mesh, values.differential_quantities, values.relief_curvatures,
                         values.relief_strengths, settings, polylines);
  }
  py::list out;
  for (const Feature_polyline<>& line : polylines) {
    py::dict curve;
    curve["points"] = vertex_array(line.points);
    curve["strengths"] = column(line.strengths, [](double x) { return x; });
    curve["closed"] = line.is_closed;
    out.append(curve);
  }
  return out;
}

}  // namespace

}  // namespace prominent::python

// The docstrings (the functions and their keyword arguments, as in python/prominent/__init__.pyi).
namespace prominent::python {
constexpr const char* read_mesh_doc = R"doc(read_mesh(path, properties=False)

Reads an OFF, PLY, OBJ or STL file as the command line does (polygons triangulated, a mesh that is not a
valid oriented manifold repaired). Returns ``(vertices, triangles)``, float64 (n, 3) and int64 (m, 3);
with ``properties=True``, ``(vertices, triangles, properties)``, the dict of the PLY file's own float
vertex properties (float32 arrays) and ``"colors"`` (uint8 (n, 3)) when it has red green blue.
Raises OSError naming the file and the problem.)doc";
constexpr const char* write_mesh_doc = R"doc(write_mesh(path, vertices, triangles, properties=None)

Writes a mesh, the format by the extension: ``.ply`` (binary, with every array of ``properties`` as a
float vertex property and ``properties["colors"]`` (n, 3) as red green blue), ``.glb`` (binary glTF 2.0:
the same arrays as custom attributes ``_NAME`` and COLOR_0, positions relative to the node's translation),
``.off``, ``.obj``, ``.stl``. Atomic: a temporary file, then a rename. The mesh is written as given: arrays that are not a valid,
consistently oriented manifold mesh raise ValueError (see repair_mesh).)doc";
constexpr const char* repair_mesh_doc = R"doc(repair_mesh(vertices, triangles)

Returns ``(vertices, triangles, repairs)``: the mesh the readers make of these arrays (duplicate points
merged, degenerate and duplicate triangles removed, orientation made consistent, non-manifold vertices
split) and one line per repair made (empty when none was needed).)doc";
constexpr const char* info_doc = R"doc(info(path)

Returns what ``prominent info --json PATH`` prints, as a dict: the counts of the soup as stored and of the
mesh read, the bounding box, the median edge length, the estimated noise (``mesh["noise"]`` in l; the
2-ring fits' ``mesh["isotropic_noise"]``, times ``mesh["noise_anisotropy"]`` where
``mesh["is_noise_anisotropic"]``), the relief's feature scale
(``mesh["feature_scale"]`` in l, 0 when not measured, with ``mesh["feature_jet_radius"]``), the repairs and
the problems.)doc";
constexpr const char* curvature_doc =
    R"doc(curvature(vertices, triangles, *, rings=2, radius=None, degree=3, cgal_svd=False, threads=0)

Jet fitting (``prominent curvature``): a dict of float64 arrays named like its PLY properties: ``nx ny nz
k1 k2 t1_x t1_y t1_z t2_x t2_y t2_z mean_curvature gaussian_curvature`` and, for degree >= 3,
``b0 b1 b2 b3``. ``|k1| >= |k2|``; positive on convex bulges with outward normals.)doc";
constexpr const char* field_doc =
    R"doc(field(vertices, triangles, *, rings=None, scale_agreement=1.1, degree=3, base_scale="8l", fit_radius="3.5l",
      curvature_threshold=3.0, residual_threshold=0.5, strength_threshold="1l", strength_noise_factor=3.0,
      bend_threshold="0l", bend_noise_factor=0.0,
      literal_edge_threshold=0.0, constraint_weight=0.1, representation="line", solver="cg", threads=0)

The prominent field (``prominent field``): without ``rings`` the jets' neighbourhood follows the scan's
noise, and ``scale_agreement`` is the scale test's threshold (``--scale-agreement``; 0: off). A dict of
float64 arrays named like the PLY properties it
writes: ``nx ny nz k1 k2 t1_x t1_y t1_z base_nx base_ny base_nz relief_x relief_y relief_z
relief_residual relief_strength relief_bend alpha beta prominent_x prominent_y prominent_z
prominent_curvature``. The prominent
direction is a line field (v and -v are the same direction). Raises RuntimeError when the solve fails.)doc";
constexpr const char* enhance_doc =
    R"doc(enhance(vertices, triangles, *, sigma_c="1.75l", bilateral_iterations="auto", inflation=1.0,
        flow_iterations=5, steps="bilateral", filter="normals", normal_iterations="auto",
        normal_discrepancy=1.0, normal_scale="0.6l", normal_range="auto", normal_range_factor="auto", normal_along=3.0,
        vertex_iterations=10, outlier_threshold=6.0, plane_flatness=1.0, flow_on_features=False, pre_smoothing=1, flow_step="0.08l",
        flow_cap="0.1l", height_radius="3l", threads=0, **field_options)

Relief enhancement (``prominent enhance``): returns the enhanced vertices, float64 (n, 3), same order;
the triangles do not change. Step 1 is the guided normal filter steered by the field (``filter="prominent"``:
the paper's bilateral filter); the inverse-curvature flow runs only when ``steps`` names it
(``steps="bilateral,flow"``, for a relief known to be eroded). ``bilateral_iterations``, ``flow_iterations``
and ``normal_iterations`` take ``"auto"``
(``bilateral_iterations``: 4, or 0 on a scan whose estimated noise is below 0.05 l), and so does
``tangential_iterations`` (the relaxation before the filter: 1, or 0 below 0.05 l). ``normal_range="auto"``:
each iteration ``normal_range_factor`` times how much the guidance normals of neighbouring faces typically
differ, as ``--normal-range auto``; ``normal_range_factor="auto"``: from the scan's feature scale, 2 to 4, as
``--normal-range-factor auto``. ``outlier_threshold``: the outlier step before the filter, as
``--outlier-threshold`` (6 estimated noise deviations; 0: none). ``plane_flatness``: the plane step after
the normal filter, as ``--plane-flatness`` (1 estimated noise deviation; 0: none).)doc";
constexpr const char* color_doc =
    R"doc(color(vertices, triangles, *, method="prominent", lambda_=0.0, transfer="arctan",
      colormap="grey", smooth_along=None, smooth_across=None, threads=0, **field_options)

Prominent coloring (``prominent color``; ``lambda_`` is ``--lambda``): the columns of field, the scalar
column (``prominent_curvature``, ``mean_curvature``, ``maximal_curvature`` or
``maximal_signed_curvature``, smoothed if asked), ``red green blue`` (uint8), ``colors`` (uint8 (n, 3))
and ``lambda``, the transfer's lambda.)doc";
constexpr const char* render_doc =
    R"doc(render(vertices, triangles, *, color_by="none", colors=None, lambda_=0.0, transfer="arctan",
       colormap="grey", view="auto", azimuth=None, elevation=None, roll=0.0, perspective=False,
       fov=30.0, size="1600x1200", scale=0.0, transparent=False, lighting="raking",
       supersample=1, threads=0, **field_options)

A headless rendering (``prominent render``): an (h, w, 3) uint8 image, (h, w, 4) with
``transparent=True``. ``colors`` (n, 3) colours the vertices; ``color_by`` is one of none, prominent,
mean, max, max-signed. ``size`` is "WxH" or (w, h).)doc";
constexpr const char* curves_doc =
    R"doc(curves(vertices, triangles, *, type="relief", threshold=0.0, min_segments=3, threads=0,
       **field_options)

Feature curves (``prominent curves``): a list of dicts, one per polyline: ``points`` float64 (k, 3),
``strengths`` float64 (k,), ``closed`` bool. ``type`` is relief, ridge, valley or demarcating;
``threshold`` 0 takes the type's default.)doc";
}  // namespace prominent::python

PYBIND11_MODULE(_prominent, m) {
  using namespace prominent::python;
  namespace py = pybind11;
  py::options options;
  options.disable_function_signatures();  // the docstrings give them, with the keyword arguments
  m.doc() = "The compiled core of prominent (see the package prominent for the documented functions).";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const Value_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const prominent::io::Mesh_io_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.def("read_mesh", &read_mesh, py::arg("path"), py::arg("properties") = false, read_mesh_doc);
  m.def("write_mesh", &write_mesh, py::arg("path"), py::arg("vertices"), py::arg("triangles"),
        py::arg("properties") = py::none(), write_mesh_doc);
  m.def("repair_mesh", &repair_mesh, py::arg("vertices"), py::arg("triangles"), repair_mesh_doc);
  m.def("info", &info, py::arg("path"), info_doc);
  m.def("curvature", &curvature, py::arg("vertices"), py::arg("triangles"), py::kw_only(),
        py::arg("rings") = 2, py::arg("radius") = py::none(), py::arg("degree") = 3,
        py::arg("cgal_svd") = false, py::arg("threads") = 0, curvature_doc);
  m.def("field", &field, py::arg("vertices"), py::arg("triangles"), py::kw_only(), py::arg("threads") = 0,
        field_doc);
  m.def("enhance", &enhance, py::arg("vertices"), py::arg("triangles"), py::kw_only(), py::arg("threads") = 0,
        enhance_doc);
  m.def("color", &color, py::arg("vertices"), py::arg("triangles"), py::kw_only(),
        py::arg("method") = "prominent", py::arg("lambda_") = 0.0, py::arg("transfer") = "arctan",
        py::arg("colormap") = "grey", py::arg("smooth_along") = py::none(),
        py::arg("smooth_across") = py::none(), py::arg("threads") = 0, color_doc);
  m.def("render", &render_mesh, py::arg("vertices"), py::arg("triangles"), py::kw_only(),
        py::arg("color_by") = "none", py::arg("colors") = py::none(), py::arg("lambda_") = 0.0,
        py::arg("transfer") = "arctan", py::arg("colormap") = "grey", py::arg("view") = "auto",
        py::arg("azimuth") = py::none(), py::arg("elevation") = py::none(), py::arg("roll") = 0.0,
        py::arg("perspective") = false, py::arg("fov") = 30.0, py::arg("size") = "1600x1200",
        py::arg("scale") = 0.0, py::arg("transparent") = false, py::arg("lighting") = "raking",
        py::arg("supersample") = 1, py::arg("threads") = 0, render_doc);
  m.def("curves", &curves, py::arg("vertices"), py::arg("triangles"), py::kw_only(),
        py::arg("type") = "relief", py::arg("threshold") = 0.0, py::arg("min_segments") = 3,
        py::arg("threads") = 0, curves_doc);
}
