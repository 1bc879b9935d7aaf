// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of the `prominent` executable: exit codes, the one-line error naming the file and the
// problem, no output written and the input untouched on failure, `info --json` counts, and a curvature
// output that parses with every documented property and the curvature of a sphere.

#include <prominent/io/mesh_io.h>

#include "support/test_meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

const std::string cli = PROMINENT_CLI_PATH;
const std::string data_dir = PROMINENT_TEST_DATA_DIR;

/// What running the CLI gave.
struct Cli_run {
  int exit_code = -1;
  std::string out, err;
};

/// returns `text` quoted for the shell.
std::string quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// returns the bytes of `path`.
std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// writes `bytes` to `path`.
void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

/// A fresh directory for one test's files, removed at the end.
class Temporary_directory {
 public:
  Temporary_directory() {
    std::random_device device;
    path_ = fs::temp_directory_path() / ("prominent_cli_test_" + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~Temporary_directory() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// runs `prominent` with `arguments` (already quoted), capturing stdout and stderr.
  Cli_run run(const std::string& arguments) const {
    const std::string out = file("stdout.txt"), err = file("stderr.txt");
    const std::string command =
        quote(cli) + " " + arguments + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
    const int status = std::system(command.c_str());
    Cli_run result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return result;
  }

 private:
  fs::path path_;
};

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
    for (const std::string command : {"curvature", "info"}) {
      SCOPED_TRACE(c.name + " " + command);
      const std::string input = directory.file(c.name), output = directory.file("out.ply");
      write_file(input, c.bytes);
      const Cli_run run = directory.run(command + " " + quote(input) +
                                        (command == std::string("curvature") ? " -o " + quote(output) : ""));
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

TEST(Cli, BadArgumentsExitTwoWithoutOutput) {
  Temporary_directory directory;
  const std::string input = directory.file("octahedron.off");
  write_file(input, read_file(data_dir + "/octahedron.off"));
  const std::string original = read_file(input);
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
      {"curvature " + mesh + " -o " + quote(directory.file("out.off")), "output must be a .ply file"},
      {"info", "mesh is required"},
  };
  for (const auto& [arguments, expected] : cases) {
    SCOPED_TRACE(arguments);
    const Cli_run run = directory.run(arguments);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(directory.file("out.ply")));
    EXPECT_FALSE(fs::exists(directory.file("out.off")));
    EXPECT_EQ(read_file(input), original);
  }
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

}  // namespace
