// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of the `prominent` executable: exit codes, the one-line error naming the file and the
// problem, no output written and the input untouched on failure, `info --json` counts, a curvature
// output that parses with every documented property and the curvature of a sphere, and a field output
// with every documented property, unit tangent directions perpendicular to a straight step edge.

#include <prominent/io/mesh_io.h>

#include "support/test_files.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const std::string data_dir = PROMINENT_TEST_DATA_DIR;

using namespace prominent::testing;

/// runs every (arguments, expected message) case: exit code 2, the message on stderr, none of `outputs`
/// written in `directory`, and `input` unchanged.
void expect_usage_errors(const Temporary_directory& directory,
                         const std::vector<std::pair<std::string, std::string>>& cases,
                         const std::string& input, const std::vector<std::string>& outputs) {
  const std::string original = read_file(input);
  for (const auto& [arguments, expected] : cases) {
    SCOPED_TRACE(arguments);
    const Cli_run run = directory.run(arguments);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
    for (const std::string& output : outputs) EXPECT_FALSE(fs::exists(directory.file(output))) << output;
    EXPECT_EQ(read_file(input), original);
  }
}

TEST(Cli, MalformedInputsExitOneNamingFileAndProblemWithoutOutput) {
  Temporary_directory directory;
  const std::string binary = read_file(data_dir + "/octahedron_binary_le.ply");
  struct Case {
    std::string name, bytes, expected;
  };
  const std::vector<Case> cases{
      {"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "vertex 1 has a non-finite y coordinate"},
      {"inf.obj", "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", "vertex 2 has a non-finite z coordinate"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
       "face 0 refers to vertex 3 but there are only 3"},
      {"negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "negative vertex index -1"},
      {"truncated.ply", binary.substr(0, 200), "truncated"},
      {"empty.off", "", "empty file"},
      {"mesh.xyz", "OFF\n", "unknown file extension"},
      {"nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
  };
  for (const Case& c : cases) {
    for (const auto& [command, extension] : std::vector<std::pair<std::string, std::string>>{
             {"curvature", ".ply"}, {"field", ".ply"}, {"enhance", ".off"}, {"info", ""}}) {
      SCOPED_TRACE(c.name + " " + command);
      const std::string input = directory.file(c.name), output = directory.file("out" + extension);
      write_file(input, c.bytes);
      const Cli_run run =
          directory.run(command + " " + quote(input) + (extension.empty() ? "" : " -o " + quote(output)));
      EXPECT_EQ(run.exit_code, 1);
      EXPECT_EQ(run.err.rfind("prominent: error: " + input + ": ", 0), 0u) << run.err;
      EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
      EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
      EXPECT_FALSE(fs::exists(output));
      EXPECT_EQ(read_file(input), c.bytes);
      EXPECT_EQ(std::distance(fs::directory_iterator(directory.file("")), fs::directory_iterator()), 1)
          << "only the input is left";
      fs::remove(input);
    }
  }
  const std::string missing = directory.file("missing.ply");
  const Cli_run run =
      directory.run("curvature " + quote(missing) + " -o " + quote(directory.file("out.ply")));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("prominent: error: " + missing + ": cannot open"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(directory.file("out.ply")));
}

TEST(Cli, AMeshWithoutAreaExitsOneWithoutOutput) {
  Temporary_directory directory;
  // two triangles, each with collinear vertices: a valid file, but every face is degenerate
  const std::string input = directory.file("flat.off");
  write_file(input, "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 0 1 2\n3 1 3 2\n");
  for (const auto& [command, extension] :
       std::vector<std::pair<std::string, std::string>>{{"curvature", ".ply"},
                                                        {"field", ".ply"},
                                                        {"enhance", ".off"},
                                                        {"color", ".ply"},
                                                        {"render", ".png"}}) {
    SCOPED_TRACE(command);
    const std::string output = directory.file("out" + extension);
    const Cli_run run = directory.run(command + " " + quote(input) + " -o " + quote(output));
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find(input + ": every face is degenerate"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(output));
  }
}

TEST(Cli, BadArgumentsExitTwoWithoutOutput) {
  Temporary_directory directory;
  const std::string input = directory.file("octahedron.off");
  write_file(input, read_file(data_dir + "/octahedron.off"));
  const std::string output = quote(directory.file("out.ply"));
  const std::string mesh = quote(input);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "A subcommand is required"},
      {"frobnicate " + mesh, "A subcommand is required"},
      {"curvature " + mesh, "--output is required"},
      {"curvature " + mesh + " -o " + output + " --degree 7", "--degree"},
      {"curvature " + mesh + " -o " + output + " --rings 0", "--rings"},
      {"curvature " + mesh + " -o " + output + " --radius abc", "invalid length 'abc'"},
      {"curvature " + mesh + " -o " + output + " --radius -2l", "--radius"},
      {"curvature " + mesh + " -o " + output + " --radius 2l --rings 3", "excludes"},
      {"curvature " + mesh + " -o " + output + " --threads x", "--threads"},
      {"curvature " + mesh + " -o " + quote(directory.file("out.off")), "output must be a .ply, .glb file"},
      {"info", "mesh is required"},
  };
  expect_usage_errors(directory, cases, input, {"out.ply", "out.off"});
}

TEST(Cli, EverySubcommandHasHelp) {
  Temporary_directory directory;
  for (const std::string command : {"", "info ", "curvature "}) {
    SCOPED_TRACE(command);
    const Cli_run run = directory.run(command + "--help");
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_NE(run.out.find("Usage:"), std::string::npos) << run.out;
  }
  const Cli_run run = directory.run("curvature --help");
  for (const std::string option :
       {"--output", "--rings", "--radius", "--degree", "--cgal-svd", "--threads", "--quiet"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(Cli, InfoJsonHasTheCounts) {
  Temporary_directory directory;
  const Cli_run octahedron = directory.run("info --json " + quote(data_dir + "/octahedron_tristrips.ply"));
  ASSERT_EQ(octahedron.exit_code, 0) << octahedron.err;
  const nlohmann::json json = nlohmann::json::parse(octahedron.out);
  EXPECT_EQ(json["format"], "ply-binary");
  EXPECT_EQ(json["mesh"]["vertices"], 6);
  EXPECT_EQ(json["mesh"]["faces"], 8);
  EXPECT_EQ(json["mesh"]["edges"], 12);
  EXPECT_EQ(json["mesh"]["border_edges"], 0);
  EXPECT_EQ(json["mesh"]["connected_components"], 1);
  EXPECT_NEAR(json["mesh"]["median_edge_length"].get<double>(), std::sqrt(2.), 1e-6);
  EXPECT_TRUE(json["problems"].empty());

  const Cli_run bowtie = directory.run("info --json " + quote(data_dir + "/bowtie_nonmanifold.off"));
  ASSERT_EQ(bowtie.exit_code, 0) << bowtie.err;
  const nlohmann::json repaired = nlohmann::json::parse(bowtie.out);
  EXPECT_EQ(repaired["soup"]["polygons"], 3);
  EXPECT_EQ(repaired["soup"]["non_manifold_vertices"], 1);
  EXPECT_EQ(repaired["soup"]["duplicate_polygons"], 1);
  EXPECT_EQ(repaired["mesh"]["faces"], 2);
  EXPECT_EQ(repaired["mesh"]["vertices"], 6);
  EXPECT_EQ(repaired["read"]["repaired"], true);
  EXPECT_EQ(repaired["read"]["vertex_order_preserved"], false);
  EXPECT_FALSE(repaired["problems"].empty());

  const Cli_run text = directory.run("info " + quote(data_dir + "/cube_quads.off"));
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("faces of > 3 vertices"), std::string::npos);
  EXPECT_NE(text.out.find("problems: none"), std::string::npos) << text.out;

  // --quiet and --threads are accepted by every subcommand; info's report still goes to stdout
  const Cli_run quiet = directory.run("info --quiet --threads 1 " + quote(data_dir + "/cube_quads.off"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, text.out);
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
}

// Noise correlated along scan lines: the JSON report and the text name the anisotropy and apply it; white
// noise leaves the 2-ring reading as it is.
TEST(Cli, InfoReportsTheNoiseAnisotropyOfScanLines) {
  Temporary_directory directory;
  const auto height = [](double x, double y) { return 3 * std::sin(x / 8) * std::cos(y / 10); };
  prominent::test::Soup lines = prominent::test::make_height_field(70, 0.2, 3, height);
  prominent::test::add_scan_line_noise(lines, 70, 0.3, 25, 3);
  prominent::test::write_off(lines, directory.file("lines.off"));
  const Cli_run json_run = directory.run("info --json " + quote(directory.file("lines.off")));
  ASSERT_EQ(json_run.exit_code, 0) << json_run.err;
  const nlohmann::json mesh = nlohmann::json::parse(json_run.out)["mesh"];
  EXPECT_TRUE(mesh["is_noise_anisotropic"].get<bool>());
  EXPECT_GT(mesh["noise_anisotropy"].get<double>(), 1.15);
  EXPECT_GT(mesh["noise_anisotropy_error"].get<double>(), 0);
  EXPECT_NEAR(mesh["noise"].get<double>(),
              mesh["isotropic_noise"].get<double>() * mesh["noise_anisotropy"].get<double>(), 1e-9);
  const Cli_run text_run = directory.run("info " + quote(directory.file("lines.off")));
  ASSERT_EQ(text_run.exit_code, 0) << text_run.err;
  EXPECT_NE(text_run.out.find("noise anisotropy"), std::string::npos) << text_run.out;
  EXPECT_NE(text_run.out.find("correlated along one direction"), std::string::npos) << text_run.out;

  prominent::test::Soup white = prominent::test::make_height_field(70, 0.2, 3, height);
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0, 0.3);
  for (auto& p : white.points) p.z() += noise(random);
  prominent::test::write_off(white, directory.file("white.off"));
  const Cli_run white_run = directory.run("info --json " + quote(directory.file("white.off")));
  ASSERT_EQ(white_run.exit_code, 0) << white_run.err;
  const nlohmann::json white_mesh = nlohmann::json::parse(white_run.out)["mesh"];
  EXPECT_FALSE(white_mesh["is_noise_anisotropic"].get<bool>());
  EXPECT_EQ(white_mesh["noise"].get<double>(), white_mesh["isotropic_noise"].get<double>());
  const Cli_run white_text = directory.run("info " + quote(directory.file("white.off")));
  ASSERT_EQ(white_text.exit_code, 0) << white_text.err;
  EXPECT_NE(white_text.out.find("no more than relief alone reads"), std::string::npos) << white_text.out;
}

TEST(Cli, RefusesToOverwriteTheInput) {
  Temporary_directory directory;
  const std::string input = directory.file("input.ply");
  write_file(input, read_file(data_dir + "/octahedron_binary_le.ply"));
  const std::string original = read_file(input);
  fs::create_hard_link(input, directory.file("link.ply"));
  for (const std::string& output : {input, directory.file("link.ply")}) {
    SCOPED_TRACE(output);
    const Cli_run run = directory.run("curvature " + quote(input) + " -o " + quote(output));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("prominent: error: " + output + ": refusing to overwrite the input"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(read_file(input), original);
  }
}

TEST(Cli, CurvatureWritesEveryPropertyWithTheCurvatureOfASphere) {
  Temporary_directory directory;
  const double radius = 2;
  const std::string input = directory.file("sphere.ply");
  const auto sphere =
      prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_sphere(radius, 4));
  prominent::io::Vertex_table input_table;
  input_table.add("quality", std::vector<float>(sphere.number_of_vertices(), 0.25f));
  prominent::io::write_mesh(input, sphere, input_table);
  const std::string original = read_file(input);
  const std::string output = directory.file("curvature.ply");

  const Cli_run run =
      directory.run("curvature " + quote(input) + " -o " + quote(output) + " --radius 3l --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("neighbourhood radius"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("(3 l)"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos) << "no progress indicator when stderr is not a terminal";
  EXPECT_EQ(read_file(input), original);

  prominent::io::Mesh mesh;
  prominent::io::Vertex_table table;
  const prominent::io::Read_report report = prominent::io::read_mesh(output, mesh, &table);
  EXPECT_FALSE(report.repaired);
  ASSERT_EQ(mesh.number_of_vertices(), sphere.number_of_vertices());
  ASSERT_EQ(mesh.number_of_faces(), sphere.number_of_faces());
  for (const auto v : mesh.vertices()) ASSERT_EQ(mesh.point(v), sphere.point(v));
  const std::vector<std::string> names{"quality",
                                       "nx",
                                       "ny",
                                       "nz",
                                       "k1",
                                       "k2",
                                       "t1_x",
                                       "t1_y",
                                       "t1_z",
                                       "t2_x",
                                       "t2_y",
                                       "t2_z",
                                       "mean_curvature",
                                       "gaussian_curvature",
                                       "b0",
                                       "b1",
                                       "b2",
                                       "b3"};
  ASSERT_EQ(table.columns.size(), names.size());
  for (std::size_t c = 0; c < names.size(); ++c) EXPECT_EQ(table.columns[c].name, names[c]);
  const auto column = [&](const std::string& name) { return table.find(name)->values; };
  const auto nx = column("nx"), ny = column("ny"), nz = column("nz"), k1 = column("k1"), k2 = column("k2");
  const auto mean = column("mean_curvature"), gaussian = column("gaussian_curvature");
  const double curvature_tolerance = 0.02 / radius;  // jet fit over 3 l on a level-4 icosphere: 1.5% measured
  const double normal_tolerance = 1e-3;
  for (const auto v : mesh.vertices()) {
    const std::size_t i = v.idx();
    const auto& p = mesh.point(v);
    EXPECT_NEAR(nx[i] * p.x() + ny[i] * p.y() + nz[i] * p.z(), radius, normal_tolerance * radius);  // outward
    EXPECT_NEAR(k1[i], 1 / radius, curvature_tolerance);
    EXPECT_NEAR(k2[i], 1 / radius, curvature_tolerance);
    EXPECT_NEAR(mean[i], (k1[i] + k2[i]) / 2, 1e-6);
    EXPECT_NEAR(gaussian[i], k1[i] * k2[i], 1e-6);
  }

  const Cli_run quiet =
      directory.run("curvature " + quote(input) + " -o " + quote(output) + " --degree 2 --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  prominent::io::Vertex_table degree_two;
  prominent::io::read_mesh(output, mesh, &degree_two);
  EXPECT_EQ(degree_two.find("b0"), nullptr) << "no third-order coefficients below degree 3";
  EXPECT_NE(degree_two.find("gaussian_curvature"), nullptr);
}

// ---- CliField: `prominent field` ----

/// the straight step of the field tests: height H (1 - tanh(x / w)) / 2 over a plane, edge along y.
constexpr double field_step_height = 2, field_step_width = 1.5;
/// a 41 x 41 jittered grid of unit spacing over [-20, 20]^2, so l ~ 1.
constexpr int field_grid_cells = 40;
constexpr double field_grid_half_size = 20;

double field_step(double x) {
  return field_step_height * 0.5 * (1 - std::tanh(x / field_step_width));
}

/// the unit tangent across the step at abscissa x (the direction the field must follow there).
Eigen::Vector3d across_field_step(double x) {
  const double c = std::cosh(x / field_step_width);
  return Eigen::Vector3d(1, 0, -field_step_height * 0.5 / (field_step_width * c * c)).normalized();
}

/// true near the step edge, away from the border, where neither the fit disk nor the base-normal support
/// leaves the mesh.
bool is_near_field_step(const prominent::io::Point_3& p) {
  return std::abs(p.x()) < field_step_width && std::abs(p.y()) < 12;
}

prominent::io::Mesh make_field_step_mesh() {
  return prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_patch(
      [](double u, double v) { return Eigen::Vector3d(u, v, field_step(u)); }, -field_grid_half_size,
      field_grid_half_size, -field_grid_half_size, field_grid_half_size, field_grid_cells, 0.3, 11));
}

/// the properties `prominent field` writes, in order (README.md).
const std::vector<std::string> field_properties{"nx",
                                                "ny",
                                                "nz",
                                                "k1",
                                                "k2",
                                                "t1_x",
                                                "t1_y",
                                                "t1_z",
                                                "base_nx",
                                                "base_ny",
                                                "base_nz",
                                                "relief_x",
                                                "relief_y",
                                                "relief_z",
                                                "relief_residual",
                                                "relief_strength",
                                                "relief_bend",
                                                "alpha",
                                                "beta",
                                                "prominent_x",
                                                "prominent_y",
                                                "prominent_z",
                                                "prominent_curvature"};

/// float columns are exact to ~1e-7; quantities recombined from them to this.
constexpr double float_tolerance = 1e-5;
/// measured on this mesh: median 1.1 degrees with the defaults, 0.35 in the vector/direct/soft run; the
/// spec of `prominent field` (issue 3) asks for 5.
constexpr double step_median_tolerance_degrees = 5;

/// A field output read back: the mesh and one column per property.
struct Field_output {
  prominent::io::Mesh mesh;
  prominent::io::Vertex_table table;
  prominent::io::Read_report report;
  const std::vector<float>& column(const std::string& name) const {
    const auto* found = table.find(name);
    if (!found) throw std::runtime_error("no column " + name);
    return found->values;
  }
  Eigen::Vector3d vector(const std::string& prefix, std::size_t i) const {
    return {column(prefix + "x")[i], column(prefix + "y")[i], column(prefix + "z")[i]};
  }
};

Field_output read_field_output(const std::string& path) {
  Field_output output;
  output.report = prominent::io::read_mesh(path, output.mesh, &output.table);
  return output;
}

/// the median over the vertices near the step of the line angle (degrees) between the prominent
/// direction and the direction across the step.
double median_step_angle_degrees(const Field_output& output) {
  std::vector<double> angles;
  for (const auto v : output.mesh.vertices()) {
    const auto& p = output.mesh.point(v);
    if (!is_near_field_step(p)) continue;
    const Eigen::Vector3d s = output.vector("prominent_", v.idx()).normalized();
    angles.push_back(std::acos(std::min(1., std::abs(s.dot(across_field_step(p.x()))))) * 180 / M_PI);
  }
  if (angles.empty()) return 180;
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return angles[angles.size() / 2];
}

/// checks that `output` has the mesh `input`, exactly the documented properties, and unit tangent
/// prominent directions whose curvature is the normal curvature from k1, k2, t1.
void expect_field_output(const Field_output& output, const prominent::io::Mesh& input) {
  EXPECT_FALSE(output.report.repaired);
  ASSERT_EQ(output.mesh.number_of_vertices(), input.number_of_vertices());
  ASSERT_EQ(output.mesh.number_of_faces(), input.number_of_faces());
  for (const auto v : output.mesh.vertices()) ASSERT_EQ(output.mesh.point(v), input.point(v));
  for (const auto f : output.mesh.faces()) {
    std::vector<std::size_t> written, original;
    for (const auto v : vertices_around_face(output.mesh.halfedge(f), output.mesh))
      written.push_back(v.idx());
    for (const auto v : vertices_around_face(input.halfedge(f), input)) original.push_back(v.idx());
    std::rotate(written.begin(), std::min_element(written.begin(), written.end()), written.end());
    std::rotate(original.begin(), std::min_element(original.begin(), original.end()), original.end());
    ASSERT_EQ(written, original) << "face " << f.idx();
  }
  ASSERT_EQ(output.table.columns.size(), field_properties.size());
  for (std::size_t c = 0; c < field_properties.size(); ++c)
    EXPECT_EQ(output.table.columns[c].name, field_properties[c]);
  EXPECT_TRUE(output.table.colors.empty());

  const auto &k1 = output.column("k1"), &k2 = output.column("k2"), &alpha = output.column("alpha"),
             &beta = output.column("beta"), &residual = output.column("relief_residual"),
             &curvature = output.column("prominent_curvature");
  for (const auto v : output.mesh.vertices()) {
    const std::size_t i = v.idx();
    const Eigen::Vector3d n = output.vector("n", i), t1 = output.vector("t1_", i),
                          s = output.vector("prominent_", i);
    EXPECT_NEAR(s.norm(), 1., float_tolerance) << "vertex " << i;
    EXPECT_NEAR(s.dot(n), 0., float_tolerance) << "vertex " << i;
    EXPECT_NEAR(n.norm(), 1., float_tolerance);
    EXPECT_NEAR(output.vector("base_n", i).norm(), 1., float_tolerance);
    EXPECT_NEAR(output.vector("relief_", i).norm(), 1., float_tolerance);
    EXPECT_GE(std::abs(k1[i]), std::abs(k2[i]));
    EXPECT_TRUE(beta[i] == 0 || beta[i] == 1) << beta[i];
    EXPECT_GE(alpha[i], 0);
    EXPECT_LE(alpha[i], 1);
    EXPECT_GE(residual[i], 0);
    EXPECT_LE(residual[i], 1);
    const double c1 = s.dot(t1), c2 = s.dot(n.cross(t1));
    EXPECT_NEAR(curvature[i], k1[i] * c1 * c1 + k2[i] * c2 * c2, float_tolerance * (1 + std::abs(k1[i])));
  }
}

TEST(CliField, WritesEveryPropertyAndIsPerpendicularToAStep) {
  Temporary_directory directory;
  const std::string input = directory.file("step.ply");
  const prominent::io::Mesh step = make_field_step_mesh();
  prominent::io::write_mesh(input, step);
  const std::string original = read_file(input);
  const std::string output = directory.file("field.ply");

  const Cli_run run = directory.run("field " + quote(input) + " -o " + quote(output) + " --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // the defaults are relative lengths, printed resolved with their multiple of l
  EXPECT_TRUE(std::regex_search(run.err, std::regex("base scale sigma_b = [0-9.e+-]+ \\([0-9.]+ l\\)\n")))
      << run.err;
  EXPECT_TRUE(std::regex_search(run.err, std::regex("fit radius R = [0-9.e+-]+ \\([0-9.]+ l\\)\n")))
      << run.err;
  for (const std::string expected :
       {"c_kappa / l = ", "relative residual below", "step strength above", "line field",
        "soft constraints, weight 0.1", "Eq. 2 (alpha)", "Eq. 4 (beta)", "field solve: converged",
        "timings: read", "relief directions", "wrote"})
    EXPECT_NE(run.err.find(expected), std::string::npos) << expected << " in\n" << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos) << "no progress indicator when stderr is not a terminal";
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  EXPECT_EQ(read_file(input), original);

  const Field_output field = read_field_output(output);
  expect_field_output(field, step);
  EXPECT_LT(median_step_angle_degrees(field), step_median_tolerance_degrees);
  // the step is a feature: most vertices on it are constrained
  std::size_t on_step = 0, constrained = 0;
  for (const auto v : field.mesh.vertices())
    if (is_near_field_step(field.mesh.point(v))) ++on_step, constrained += field.column("beta")[v.idx()] == 1;
  EXPECT_GT(constrained, on_step / 2);
}

TEST(CliField, VectorRepresentationDirectSolverAndAbsoluteLengthsWork) {
  Temporary_directory directory;
  const std::string input = directory.file("step.off");
  const prominent::io::Mesh step = make_field_step_mesh();
  prominent::io::write_mesh(input, step);
  const std::string output = directory.file("field.ply");

  const Cli_run run =
      directory.run("field " + quote(input) + " -o " + quote(output) +
                    " --representation vector --solver direct --base-scale 5 --fit-radius 2.5l" +
                    " --rings 2 --degree 4 --constraint-weight 0.1 --threads 1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const std::string expected : {"vector field", "solver direct", "soft constraints, weight 0.1",
                                     "jets: degree 4, 2 rings", "field solve: converged"})
    EXPECT_NE(run.err.find(expected), std::string::npos) << expected << " in\n" << run.err;
  EXPECT_EQ(run.err.find("(5 l)"), std::string::npos) << "an absolute base scale: " << run.err;
  const Field_output field = read_field_output(output);
  expect_field_output(field, step);
  EXPECT_LT(median_step_angle_degrees(field), step_median_tolerance_degrees);

  const Cli_run literal = directory.run("field " + quote(input) + " -o " + quote(output) +
                                        " --literal-edge-threshold 2 --curvature-threshold 3 --quiet");
  ASSERT_EQ(literal.exit_code, 0) << literal.err;
  EXPECT_TRUE(literal.err.empty()) << literal.err;
  expect_field_output(read_field_output(output), step);
}

TEST(CliField, BadOptionValuesExitTwoWithoutOutput) {
  Temporary_directory directory;
  const std::string input = directory.file("octahedron.off");
  write_file(input, read_file(data_dir + "/octahedron.off"));
  const std::string ply_input = directory.file("octahedron.ply");
  write_file(ply_input, read_file(data_dir + "/octahedron_binary_le.ply"));
  const std::string field = "field " + quote(input) + " -o " + quote(directory.file("out.ply"));
  const std::vector<std::pair<std::string, std::string>> cases{
      {"field " + quote(input), "--output is required"},
      {field + " --rings 0", "--rings"},
      {field + " --degree 5", "--degree"},
      {field + " --base-scale abc", "invalid length 'abc'"},
      {field + " --base-scale -1l", "--base-scale"},
      {field + " --fit-radius 0", "--fit-radius"},
      {field + " --strength-threshold 1x", "--strength-threshold"},
      {field + " --curvature-threshold -1", "--curvature-threshold"},
      {field + " --curvature-threshold nan", "--curvature-threshold"},
      {field + " --residual-threshold 1.5", "--residual-threshold"},
      {field + " --literal-edge-threshold -2", "--literal-edge-threshold"},
      {field + " --constraint-weight inf", "--constraint-weight"},
      {field + " --representation curve", "--representation"},
      {field + " --solver lu", "--solver"},
      {field + " --threads -1", "--threads"},
      {"field " + quote(input) + " -o " + quote(directory.file("out.off")),
       "output must be a .ply, .glb file"},
      {"field " + quote(ply_input) + " -o " + quote(ply_input), "refusing to overwrite the input"},
  };
  expect_usage_errors(directory, cases, input, {"out.ply", "out.off"});
}

TEST(CliField, HelpListsTheOptions) {
  Temporary_directory directory;
  const Cli_run run = directory.run("field --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("Usage:"), std::string::npos) << run.out;
  for (const std::string option :
       {"--output", "--rings", "--degree", "--base-scale", "--fit-radius", "--curvature-threshold",
        "--residual-threshold", "--strength-threshold", "--literal-edge-threshold", "--constraint-weight",
        "--representation", "--solver", "--threads", "--quiet"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  EXPECT_TRUE(std::regex_search(run.out, std::regex("--base-scale TEXT:LENGTH=[0-9.]+l")))
      << "the default base scale, relative: " << run.out;
  const Cli_run top = directory.run("--help");
  EXPECT_NE(top.out.find("field"), std::string::npos) << top.out;
}

/// the step mesh with seeded noise along z of `sigma` (l ~ 1).
prominent::io::Mesh make_noisy_step_mesh(double sigma) {
  prominent::io::Mesh mesh = make_field_step_mesh();
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0, sigma);
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    mesh.point(v) = prominent::io::Point_3(p.x(), p.y(), p.z() + noise(random));
  }
  return mesh;
}

/// checks that `output` has the vertices (count) and faces of `input`, and returns how many moved.
std::size_t expect_same_mesh_moved(const prominent::io::Mesh& output, const prominent::io::Mesh& input) {
  EXPECT_EQ(output.number_of_vertices(), input.number_of_vertices());
  EXPECT_EQ(output.number_of_faces(), input.number_of_faces());
  if (output.number_of_faces() != input.number_of_faces()) return 0;
  for (const auto f : output.faces()) {
    std::vector<std::size_t> written, original;
    for (const auto v : vertices_around_face(output.halfedge(f), output)) written.push_back(v.idx());
    for (const auto v : vertices_around_face(input.halfedge(f), input)) original.push_back(v.idx());
    std::rotate(written.begin(), std::min_element(written.begin(), written.end()), written.end());
    std::rotate(original.begin(), std::min_element(original.begin(), original.end()), original.end());
    EXPECT_EQ(written, original) << "face " << f.idx();
  }
  std::size_t moved = 0;
  for (const auto v : output.vertices()) {
    const double distance = std::sqrt(CGAL::squared_distance(output.point(v), input.point(v)));
    EXPECT_LT(distance, 2.) << "vertex " << v.idx() << " moved by more than 2 l";
    moved += distance > 1e-6;
  }
  return moved;
}

TEST(CliEnhance, WritesTheMeshWithItsVerticesAndFacesInEveryFormat) {
  Temporary_directory directory;
  const std::string input = directory.file("step.ply");
  const prominent::io::Mesh step = make_noisy_step_mesh(0.2);
  prominent::io::write_mesh(input, step);
  const std::string original = read_file(input);
  for (const std::string extension : {".ply", ".off", ".obj", ".stl"}) {
    SCOPED_TRACE(extension);
    const std::string output = directory.file("enhanced" + extension);
    const Cli_run run = directory.run("enhance " + quote(input) + " -o " + quote(output) + " --threads 2");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(std::regex_search(
        run.err,
        std::regex(
            "step 1: guided normal filter, sigma_s = [0-9.e+-]+ \\(0.6 l\\), sigma_r = auto \\(a "
            "multiple of the typical difference of neighbouring guidance normals, from the feature "
            "scale\\), iterations until the fitted surface is 1 x the estimated noise from the input")))
        << run.err;
    // the automatic range sigma of the first and the last iteration, and the factor the feature scale chose
    EXPECT_TRUE(std::regex_search(
        run.err, std::regex("vertices held back; sigma_r [0-9.e+-]+ to [0-9.e+-]+ \\([0-9.]+ x the typical "
                            "difference\\)\n")))
        << run.err;
    EXPECT_TRUE(
        std::regex_search(run.err, std::regex("feature scale (\\(estimated\\): [0-9.]+ l|: not measured)")))
        << run.err;
    for (const std::string expected :
         {"step 0: outliers: ", "step 2: flow off (--steps bilateral,flow", "field (computed once",
          "; then planar regions onto their plane where the input departs from it by under 1 x the estimated "
          "noise",
          "field solve: converged", "noise (estimated from ",
          "normal filter: ", "safety check: ", "largest move of a vertex", "timings: read", "wrote"})
      EXPECT_NE(run.err.find(expected), std::string::npos) << expected << " in\n" << run.err;
    if (extension == ".ply") {  // the paper's two steps, asked for
      const Cli_run paper = directory.run("enhance " + quote(input) + " -o " + quote(output) +
                                          " --threads 2 --filter prominent --steps bilateral,flow");
      ASSERT_EQ(paper.exit_code, 0) << paper.err;
      EXPECT_TRUE(std::regex_search(
          paper.err, std::regex("step 1: prominent bilateral filter, sigma_c = "
                                "[0-9.e+-]+ \\([0-9.]+ l\\), 4 iterations \\(auto\\), over a ball "
                                "of 2 sigma_c, each "
                                "followed by an inflating pass \\(mu = 1\\)\n")))
          << paper.err;
      for (const std::string expected : {"step 2: inverse-curvature flow, tau = ", "at most 5 iterations",
                                         "bilateral: ", "flow: ", "frozen "})
        EXPECT_NE(paper.err.find(expected), std::string::npos) << expected << " in\n" << paper.err;
    }
    EXPECT_EQ(read_file(input), original);
    if (extension == ".stl") continue;  // STL does not keep shared vertices: read back, it is a soup
    prominent::io::Mesh enhanced;
    prominent::io::read_mesh(output, enhanced);
    EXPECT_GT(expect_same_mesh_moved(enhanced, step), step.number_of_vertices() / 2);
  }
}

TEST(CliEnhance, FleishmanFilterAloneAndFlowAloneRun) {
  Temporary_directory directory;
  const std::string input = directory.file("step.off");
  const prominent::io::Mesh step = make_noisy_step_mesh(0.2);
  prominent::io::write_mesh(input, step);
  const std::string output = directory.file("out.off");

  const Cli_run fleishman =
      directory.run("enhance " + quote(input) + " -o " + quote(output) +
                    " --filter fleishman --steps bilateral --sigma-c 1.2 --bilateral-iterations 2");
  ASSERT_EQ(fleishman.exit_code, 0) << fleishman.err;
  for (const std::string expected : {"step 1: fleishman bilateral filter, sigma_c = 1.2, 2 iterations",
                                     "step 2: flow off", "bilateral: 2 iterations"})
    EXPECT_NE(fleishman.err.find(expected), std::string::npos) << expected << " in\n" << fleishman.err;
  EXPECT_EQ(fleishman.err.find("field (computed"), std::string::npos)
      << "Fleishman needs no field: " << fleishman.err;
  prominent::io::Mesh filtered;
  prominent::io::read_mesh(output, filtered);
  EXPECT_GT(expect_same_mesh_moved(filtered, step), step.number_of_vertices() / 2);

  const Cli_run flow =
      directory.run("enhance " + quote(input) + " -o " + quote(output) +
                    " --steps flow --flow-iterations 3 --flow-step 0.1l --flow-cap 0.2l --quiet");
  ASSERT_EQ(flow.exit_code, 0) << flow.err;
  EXPECT_TRUE(flow.err.empty()) << flow.err;
  const Cli_run verbose =
      directory.run("enhance " + quote(input) + " -o " + quote(output) + " --steps flow --flow-iterations 3");
  for (const std::string expected : {"step 1: bilateral filter skipped", "at most 3 iterations", "flow: "})
    EXPECT_NE(verbose.err.find(expected), std::string::npos) << expected << " in\n" << verbose.err;
}

TEST(CliEnhance, BadOptionValuesExitTwoWithoutOutput) {
  Temporary_directory directory;
  const std::string input = directory.file("octahedron.off");
  write_file(input, read_file(data_dir + "/octahedron.off"));
  const std::string enhance = "enhance " + quote(input) + " -o " + quote(directory.file("out.ply"));
  const std::vector<std::pair<std::string, std::string>> cases{
      {"enhance " + quote(input), "--output is required"},
      {enhance + " --sigma-c abc", "invalid length 'abc'"},
      {enhance + " --sigma-c -1l", "--sigma-c"},
      {enhance + " --sigma-c 0", "--sigma-c"},
      {enhance + " --bilateral-iterations -1", "--bilateral-iterations"},
      {enhance + " --flow-iterations often", "invalid --flow-iterations 'often'"},
      {enhance + " --flow-iterations -3", "invalid --flow-iterations '-3'"},
      {enhance + " --steps smooth", "invalid --steps 'smooth'"},
      {enhance + " --normal-range-factor wide", "invalid --normal-range-factor 'wide'"},
      {enhance + " --normal-range-factor 0.1", "invalid --normal-range-factor '0.1'"},
      {enhance + " --steps ,", "no step given"},
      {enhance + " --plane-flatness -1", "--plane-flatness"},
      {enhance + " --filter median", "--filter"},
      {enhance + " --flow-step x", "--flow-step"},
      {enhance + " --flow-cap -1", "--flow-cap"},
      {enhance + " --height-radius 0l", "--height-radius"},
      {enhance + " --base-scale abc", "invalid length 'abc'"},
      {enhance + " --residual-threshold 2", "--residual-threshold"},
      {enhance + " --threads -1", "--threads"},
      {"enhance " + quote(input) + " -o " + quote(directory.file("out.xyz")),
       "output must be a .ply, .glb, .off, .obj, .stl file"},
      {"enhance " + quote(input) + " -o " + quote(input), "refusing to overwrite the input"},
  };
  expect_usage_errors(directory, cases, input, {"out.ply", "out.xyz"});
}

TEST(CliEnhance, HelpListsTheOptions) {
  Temporary_directory directory;
  const Cli_run run = directory.run("enhance --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const std::string option :
       {"--output", "--sigma-c", "--bilateral-iterations", "--flow-iterations", "--steps", "--filter",
        "--pre-smoothing", "--flow-step", "--flow-cap", "--height-radius", "--base-scale", "--fit-radius",
        "--solver", "--threads", "--quiet", "--plane-flatness", "--outlier-threshold"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  const Cli_run top = directory.run("--help");
  EXPECT_NE(top.out.find("enhance"), std::string::npos) << top.out;
}

}  // namespace

namespace {

/// starts `prominent` with `arguments` in the background (stdout and stderr to /dev/null); returns its pid.
pid_t start_cli(const std::vector<std::string>& arguments) {
  std::vector<char*> argv{const_cast<char*>(PROMINENT_CLI_PATH)};
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, PROMINENT_CLI_PATH, &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

/// waits for the child `pid`; returns its exit code, or -signal if a signal ended it.
int wait_for(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1000;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// returns the entries of `directory` that are not hidden (temporaries are: ".NAME.tmp-XXXXXX").
std::vector<std::string> visible_entries(const Temporary_directory& directory) {
  std::vector<std::string> names = directory.listing();
  names.erase(
      std::remove_if(names.begin(), names.end(), [](const std::string& name) { return name[0] == '.'; }),
      names.end());
  return names;
}

/// A sphere of 10,242 vertices in `directory`/in.ply and what `prominent curvature` writes for it.
struct Curvature_case {
  std::string input, reference;
  std::vector<std::string> arguments(const std::string& output) const {
    return {"curvature", input, "-o", output, "--threads", "1", "--quiet"};
  }
  explicit Curvature_case(const Temporary_directory& directory) : input(directory.file("in.ply")) {
    prominent::io::write_mesh(
        input, prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_sphere(1, 5)));
    const std::string output = directory.file("reference.ply");
    EXPECT_EQ(wait_for(start_cli(arguments(output))), 0);
    reference = read_file(output);
    fs::remove(output);
  }
};

TEST(CliOutput, KilledAtAnyMomentLeavesThePreviousOrTheCompleteOutputAndTheNextRunNoLitter) {
  Temporary_directory directory;
  const Curvature_case run(directory);
  const std::string output = directory.file("out.ply");
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_for(start_cli(run.arguments(output))), 0);
  const auto duration = std::chrono::steady_clock::now() - start;
  ASSERT_EQ(read_file(output), run.reference);  // deterministic: what a complete run writes
  std::string previous = "a previous output";
  write_file(output, previous);
  // SIGKILL at moments spread over a whole run: start-up, reading, computing, writing, renaming
  constexpr int kills = 12;
  for (int k = 0; k < kills; ++k) {
    SCOPED_TRACE("killed after " + std::to_string(k) + "/" + std::to_string(kills - 1) + " of a run");
    const pid_t pid = start_cli(run.arguments(output));
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(duration * k / (kills - 1));
    ::kill(pid, SIGKILL);
    wait_for(pid);
    const std::string now = read_file(output);
    EXPECT_TRUE(now == previous || now == run.reference) << now.size() << " bytes";
    previous = now;  // a run that completed before the signal is the previous output of the next
    EXPECT_EQ(visible_entries(directory), (std::vector<std::string>{"in.ply", "out.ply"}));
  }
  ASSERT_EQ(wait_for(start_cli(run.arguments(output))), 0);
  EXPECT_EQ(read_file(output), run.reference);
  EXPECT_EQ(directory.listing(),
            (std::vector<std::string>{"in.ply", "out.ply"}));  // stale temporaries removed
}

TEST(CliOutput, TwoRunsWritingTheSameOutputEndWithOneCompleteFile) {
  Temporary_directory directory;
  const Curvature_case run(directory);
  const std::string output = directory.file("out.ply");
  const pid_t first = start_cli(run.arguments(output)), second = start_cli(run.arguments(output));
  EXPECT_EQ(wait_for(first), 0);
  EXPECT_EQ(wait_for(second), 0);
  EXPECT_EQ(read_file(output), run.reference);
  EXPECT_EQ(directory.listing(), (std::vector<std::string>{"in.ply", "out.ply"}));
}

TEST(CliOutput, FullDiskExitsOneWithTheReasonAndNoPartialOutput) {
  // A real full disk: a 64 KB tmpfs when this user may mount one (root); always, a file-size limit
  // (`ulimit -f`), on which a write fails as on a full disk (EFBIG; the CLI ignores SIGXFSZ).
  Temporary_directory directory;
  const Curvature_case run(directory);  // its output is ~1 MB
  const std::string disk = directory.file("disk");
  fs::create_directory(disk);
  const bool is_mounted =
      std::system(("mount -t tmpfs -o size=64k prominent_test " + quote(disk) + " 2>/dev/null").c_str()) == 0;
  struct Case {
    std::string name, output, prefix, reason;
  };
  std::vector<Case> cases{{"ulimit -f", directory.file("out.ply"), "ulimit -f 128; exec ", "File too large"}};
  if (is_mounted) cases.push_back({"full tmpfs", disk + "/out.ply", "exec ", "No space left on device"});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_file(c.output, "a previous output");
    const std::string command = c.prefix + quote(PROMINENT_CLI_PATH) + " curvature " + quote(run.input) +
                                " -o " + quote(c.output) + " --threads 1 --quiet";
    const Cli_run result = directory.run_program("/bin/sh", "-c " + quote(command));
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(result.err, "prominent: error: " + c.output + ": cannot write: " + c.reason +
                              " (nothing written: a previous file of this name is unchanged)\n");
    EXPECT_EQ(read_file(c.output), "a previous output");
    std::vector<std::string> entries;
    for (const auto& entry : fs::directory_iterator(fs::path(c.output).parent_path()))
      entries.push_back(entry.path().filename().string());
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, c.name == "ulimit -f" ? (std::vector<std::string>{"disk", "in.ply", "out.ply"})
                                             : std::vector<std::string>{"out.ply"});
  }
  if (is_mounted) std::system(("umount " + quote(disk)).c_str());
}

TEST(Cli, RefusesARunEstimatedNotToFitInMemoryWithTheEstimateAndTheWayOut) {
  Temporary_directory directory;
  const std::string input = directory.file("sphere.ply"), output = directory.file("out.ply");
  prominent::io::write_mesh(
      input, prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_sphere(1, 3)));
  const Cli_run small = directory.run("field " + quote(input) + " -o " + quote(output) + " --max-memory 1M");
  EXPECT_EQ(small.exit_code, 1);
  EXPECT_EQ(
      small.err.rfind("prominent: error: " + input +
                          ": not started: `prominent field` on 642 vertices needs about 63.9 MB of memory",
                      0),
      0u)
      << small.err;  // 1.1 x (60 MB + 642 x 1350 B)
  EXPECT_NE(small.err.find("but the limit is 1 MB (--max-memory); free memory or use a larger machine"),
            std::string::npos)
      << small.err;
  EXPECT_FALSE(fs::exists(output));
  EXPECT_EQ(
      directory.run("field " + quote(input) + " -o " + quote(output) + " --max-memory 0 --quiet").exit_code,
      0);
  EXPECT_EQ(
      directory.run("field " + quote(input) + " -o " + quote(output) + " --max-memory 1G --quiet").exit_code,
      0);
  const Cli_run wrong = directory.run("field " + quote(input) + " -o " + quote(output) + " --max-memory 12Q");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("invalid memory size '12Q'"), std::string::npos) << wrong.err;

  // 10^9 vertices declared, in a sparse file that could hold them: refused against the memory available
  // now, before anything is read
  const std::string huge = directory.file("huge.ply");
  write_file(
      huge,
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n");
  fs::resize_file(huge, 12'000'000'300);
  const Cli_run refused = directory.run("enhance " + quote(huge) + " -o " + quote(directory.file("out.off")));
  fs::remove(huge);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("not started: `prominent enhance` on 1000000000 vertices needs about"),
            std::string::npos)
      << refused.err;
  EXPECT_TRUE(refused.err.find("(MemAvailable)") != std::string::npos ||
              refused.err.find("(the cgroup's memory limit)") != std::string::npos)
      << refused.err;
}

TEST(Cli, EveryCommandThatReadsAMeshIsRefusedBeforeReadingWhenItDoesNotFit) {
  // --max-memory 1K: every estimate is larger; the refusal comes before the mesh is read (the message is
  // that of the declared size check) and nothing is written.
  Temporary_directory directory;
  const std::string input = directory.file("sphere.ply");
  prominent::io::write_mesh(
      input, prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_sphere(1, 3)));
  const std::vector<std::pair<std::string, std::string>> commands{{"info", ""},
                                                                  {"curvature", ".ply"},
                                                                  {"field", ".ply"},
                                                                  {"enhance", ".ply"},
                                                                  {"color", ".ply"},
                                                                  {"render", ".png"},
                                                                  {"compare", ".png"},
                                                                  {"curves", ".svg"},
                                                                  {"plate", ".pdf"},
                                                                  {"view", ".html"},
                                                                  {"sheet --kind directions", ".png"},
                                                                  {"sheet --kind enhancement", ".png"},
                                                                  {"sheet --kind bilateral", ".png"},
                                                                  {"sheet --kind colorings", ".png"}};
  for (const auto& [command, extension] : commands) {
    SCOPED_TRACE(command);
    const std::string output = directory.file("out" + extension);
    const Cli_run run = directory.run(command + " " + quote(input) +
                                      (extension.empty() ? "" : " -o " + quote(output)) + " --max-memory 1K");
    if (run.err.find("no cairo") != std::string::npos || run.err.find("no three.js") != std::string::npos)
      continue;  // a build without the library: refused for that reason
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.err.rfind("prominent: error: " + input + ": not started: `prominent " + command +
                                "` on 642 " + "vertices needs about ",
                            0),
              0u)
        << run.err;
    EXPECT_NE(run.err.find("but the limit is 1 KB (--max-memory); free memory or use a larger machine"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(run.out, "");
    if (!extension.empty()) {
      EXPECT_FALSE(fs::exists(output));
    }
  }
}

TEST(Cli, BatchIsRefusedWhenTheMeshesRunAtOnceDoNotFitAndEachJobChecksItsMesh) {
  Temporary_directory directory;
  const std::string meshes = directory.file("meshes"), output = directory.file("out");
  fs::create_directories(meshes);
  const auto sphere = prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_sphere(1, 3));
  prominent::io::write_mesh(meshes + "/a.ply", sphere);
  prominent::io::write_mesh(meshes + "/b.ply", sphere);
  // one mesh alone does not fit: nothing is read, no output directory
  Cli_run run = directory.run("batch " + quote(meshes) + " -o " + quote(output) + " --max-memory 1K");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("prominent: error: batch: not started: " + meshes + "/a.ply (642 vertices) alone " +
                              "needs about ",
                          0),
            0u)
      << run.err;
  EXPECT_NE(run.err.find("(`prominent info`'s report and `prominent field`), but the limit is 1 KB "
                         "(--max-memory); free memory or use a larger machine"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(output));
  // a sheet's figure is that of its kind
  run = directory.run("batch " + quote(meshes) + " -o " + quote(output) +
                      " --command 'sheet --kind colorings' --max-memory 1K");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("(`prominent info`'s report and `prominent sheet --kind colorings`)"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(output));
  // each job of `prominent field` on 642 vertices: about 63.9 MB (field's figure, above info's); two at once
  // do not fit in 100 MB, one does
  run = directory.run("batch " + quote(meshes) + " -o " + quote(output) + " --jobs 2 --max-memory 100M");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err.rfind("prominent: error: batch: not started: 2 jobs at once on the largest meshes (" + meshes +
                        "/a.ply 642 vertices, " + meshes + "/b.ply 642 vertices) need about 128 MB of " +
                        "memory (`prominent info`'s report and `prominent field` on each), but the " +
                        "limit is 100 MB (--max-memory); run at most 1 at once (--jobs 1)",
                    0),
      0u)
      << run.err;
  EXPECT_FALSE(fs::exists(output));
  // the job of one mesh (as the Dask entry point runs it) checks its mesh before reading it: an error record
  const std::string record = directory.file("records/a.json"), job_output = directory.file("a.field.ply");
  run = directory.run("batch --job " + quote(meshes + "/a.ply") + " " + quote(job_output) + " " +
                      quote(record) + " " + quote(directory.file("logs/a.log")) +
                      " --command field --max-memory 1K");
  EXPECT_EQ(run.exit_code, 0) << run.err;  // the supervisor always leaves a record
  const nlohmann::json entry = nlohmann::json::parse(read_file(record));
  EXPECT_EQ(entry["outcome"], "error");
  EXPECT_EQ(
      entry["message"].get<std::string>().rfind(
          meshes + "/a.ply: not started: `prominent info`'s report and `prominent field` on 642 vertices " +
              "need about ",
          0),
      0u)
      << entry.dump();
  EXPECT_FALSE(fs::exists(job_output));
  // without a limit, both run
  run = directory.run("batch " + quote(meshes) + " -o " + quote(output) + " --jobs 2 --max-memory 0 --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::exists(output + "/a.field.ply"));
}

}  // namespace
