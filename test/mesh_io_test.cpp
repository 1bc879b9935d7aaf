// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of include/prominent/io/mesh_io.h and mesh_report.h: every format reads the same octahedron,
// properties survive a round trip bit for bit, strips keep their winding, soups are repaired and say so,
// malformed files fail with one line naming the file and the problem, writes are atomic and safe.

#include <prominent/io/mesh_io.h>
#include <prominent/io/mesh_report.h>

#include "io/atomic_file.h"
#include "io/polygon_soup.h"

#include "support/test_files.h"
#include "support/test_meshes.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using prominent::io::Mesh;
using prominent::io::Mesh_io_error;
using prominent::io::Point_3;
using prominent::io::Read_report;
using prominent::io::Vertex_table;

const std::string data_dir = PROMINENT_TEST_DATA_DIR;

/// the octahedron of test/data: its vertex quality property and colours.
const std::vector<float> octahedron_quality{0.5f, 1.5f, 2.25f, -3.f, 4.f, 0.125f};
const std::vector<std::array<std::uint8_t, 3>> octahedron_colors{{255, 0, 0},  {0, 255, 0},    {0, 0, 255},
                                                                 {10, 20, 30}, {200, 100, 50}, {1, 2, 3}};

using namespace prominent::testing;

using Triangle = std::array<Point_3, 3>;

/// returns the faces of `mesh` as point triples, each rotated to start at its smallest point (which keeps
/// the orientation), sorted.
std::vector<Triangle> oriented_triangles(const Mesh& mesh) {
  std::vector<Triangle> triangles;
  for (const auto f : mesh.faces()) {
    Triangle t;
    std::size_t k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = mesh.point(v);
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

/// returns the points of `mesh` in vertex order.
std::vector<Point_3> points_of(const Mesh& mesh) {
  std::vector<Point_3> points;
  for (const auto v : mesh.vertices()) points.push_back(mesh.point(v));
  return points;
}

/// returns the faces of `mesh` as vertex index triples in face order.
std::vector<std::array<std::size_t, 3>> faces_of(const Mesh& mesh) {
  std::vector<std::array<std::size_t, 3>> faces;
  for (const auto f : mesh.faces()) {
    std::array<std::size_t, 3> face{};
    std::size_t k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) face[k++] = v.idx();
    faces.push_back(face);
  }
  return faces;
}

/// returns the message of the `Mesh_io_error` that reading `path` throws ("" if none).
std::string read_error(const std::string& path, const prominent::io::Read_options& options = {}) {
  Mesh mesh;
  try {
    prominent::io::read_mesh(path, mesh, nullptr, options);
  } catch (const Mesh_io_error& error) {
    return error.what();
  }
  return {};
}

/// returns a unit sphere mesh with `levels` subdivisions of the icosahedron.
Mesh make_sphere_mesh(int levels) {
  return prominent::test::build_mesh<Mesh>(prominent::test::make_sphere(1., levels));
}

TEST(MeshIo, EveryFormatReadsTheSameOctahedron) {
  Mesh reference;
  const Read_report off = prominent::io::read_mesh(data_dir + "/octahedron.off", reference);
  ASSERT_EQ(reference.number_of_vertices(), 6u);
  ASSERT_EQ(reference.number_of_faces(), 8u);
  EXPECT_EQ(off.format, "off");
  EXPECT_FALSE(off.repaired);
  for (const std::string name : {"octahedron.obj", "octahedron.stl", "octahedron_ascii.ply",
                                 "octahedron_binary_le.ply", "octahedron_binary_be.ply"}) {
    SCOPED_TRACE(name);
    Mesh mesh;
    const Read_report report = prominent::io::read_mesh(data_dir + "/" + name, mesh);
    EXPECT_FALSE(report.repaired);
    EXPECT_TRUE(report.vertex_order_preserved);
    EXPECT_EQ(report.input_polygons, 8u);
    EXPECT_EQ(oriented_triangles(mesh), oriented_triangles(reference));
    // STL has no shared vertices: its vertex order is that of first use, not the file's list.
    if (std::string(name) != "octahedron.stl") {
      EXPECT_EQ(points_of(mesh), points_of(reference));
      EXPECT_EQ(faces_of(mesh), faces_of(reference));
    }
  }
}

TEST(MeshIo, ReadsPlyVertexPropertiesAndColours) {
  for (const std::string name :
       {"octahedron_ascii.ply", "octahedron_binary_le.ply", "octahedron_binary_be.ply"}) {
    SCOPED_TRACE(name);
    Mesh mesh;
    Vertex_table table;
    prominent::io::read_mesh(data_dir + "/" + name, mesh, &table);
    ASSERT_EQ(table.columns.size(), 1u);
    const Vertex_table::Column* quality = table.find("quality");
    ASSERT_NE(quality, nullptr);
    EXPECT_EQ(quality->values, octahedron_quality);
    if (std::string(name) == "octahedron_binary_be.ply") {
      EXPECT_TRUE(table.colors.empty());
    } else {
      EXPECT_EQ(table.colors, octahedron_colors);
    }
  }
}

TEST(MeshIo, RoundTripsEveryVertexProperty) {
  // Sphere points are not floats, so the writer must keep them as doubles; values include extremes.
  const Mesh mesh = make_sphere_mesh(2);
  const std::size_t n = mesh.number_of_vertices();
  std::mt19937 random(3);
  std::uniform_real_distribution<float> uniform(-1e3f, 1e3f);
  Vertex_table table;
  for (const std::string name : {"k1", "k2", "t1_x", "mean_curvature"}) {
    std::vector<float> values(n);
    for (float& value : values) value = uniform(random);
    table.add(name, std::move(values));
  }
  std::vector<float> extremes(n, 0.f);
  extremes[0] = std::numeric_limits<float>::max();
  extremes[1] = std::numeric_limits<float>::denorm_min();
  extremes[2] = -0.f;
  extremes[3] = std::numeric_limits<float>::quiet_NaN();
  table.add("extremes", extremes);
  for (std::size_t v = 0; v < n; ++v)
    table.colors.push_back({std::uint8_t(v % 256), std::uint8_t((7 * v) % 256), std::uint8_t(255 - v % 256)});

  Temporary_directory directory;
  const std::string path = directory.file("sphere.ply");
  prominent::io::write_mesh(path, mesh, table);
  Mesh read;
  Vertex_table read_table;
  const Read_report report = prominent::io::read_mesh(path, read, &read_table);
  EXPECT_EQ(report.format, "ply-binary");
  EXPECT_EQ(points_of(read), points_of(mesh));
  EXPECT_EQ(faces_of(read), faces_of(mesh));
  ASSERT_EQ(read_table.columns.size(), table.columns.size());
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    EXPECT_EQ(read_table.columns[c].name, table.columns[c].name);
    ASSERT_EQ(read_table.columns[c].values.size(), n);
    EXPECT_EQ(
        std::memcmp(read_table.columns[c].values.data(), table.columns[c].values.data(), n * sizeof(float)),
        0)
        << table.columns[c].name << " differs bitwise";
  }
  EXPECT_EQ(read_table.colors, table.colors);
  EXPECT_EQ(directory.listing(), std::vector<std::string>{"sphere.ply"});  // no temporary left behind
}

TEST(MeshIo, RoundTripsGeometryThroughOffObjAndStl) {
  const Mesh mesh = make_sphere_mesh(1);
  Temporary_directory directory;
  for (const std::string extension : {".off", ".obj"}) {
    const std::string path = directory.file("sphere" + extension);
    prominent::io::write_mesh(path, mesh);
    Mesh read;
    prominent::io::read_mesh(path, read);
    EXPECT_EQ(points_of(read), points_of(mesh)) << extension << " must keep doubles exactly";
    EXPECT_EQ(faces_of(read), faces_of(mesh)) << extension;
  }
  const std::string path = directory.file("sphere.stl");
  prominent::io::write_mesh(path, mesh);
  Mesh read;
  prominent::io::read_mesh(path, read);
  ASSERT_EQ(read.number_of_vertices(), mesh.number_of_vertices());
  ASSERT_EQ(read.number_of_faces(), mesh.number_of_faces());
  const double float_tolerance = 1e-7;  // STL stores floats
  const auto expected = oriented_triangles(mesh);
  const auto actual = oriented_triangles(read);
  for (std::size_t f = 0; f < expected.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_LT(std::sqrt(CGAL::squared_distance(expected[f][k], actual[f][k])), float_tolerance);
}

TEST(MeshIo, DecodesTriangleStripsWithAlternatingWinding) {
  Mesh strips, reference;
  const Read_report report = prominent::io::read_mesh(data_dir + "/octahedron_tristrips.ply", strips);
  prominent::io::read_mesh(data_dir + "/octahedron.off", reference);
  EXPECT_EQ(report.input_polygons, 8u);  // 13 strip triangles, 5 of them degenerate joints
  EXPECT_FALSE(report.repaired);
  EXPECT_EQ(oriented_triangles(strips), oriented_triangles(reference));
  const double octahedron_volume = 4. / 3.;
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::volume(strips), octahedron_volume, 1e-12);  // outward
}

TEST(MeshIo, TriangulatesPolygonsKeepingVertices) {
  Mesh mesh;
  const Read_report report = prominent::io::read_mesh(data_dir + "/cube_quads.off", mesh);
  EXPECT_EQ(report.input_polygons, 6u);
  EXPECT_EQ(report.triangulated_polygons, 6u);
  EXPECT_FALSE(report.repaired);
  EXPECT_TRUE(report.vertex_order_preserved);
  EXPECT_EQ(mesh.number_of_vertices(), 8u);
  EXPECT_EQ(mesh.number_of_faces(), 12u);
  EXPECT_TRUE(CGAL::is_closed(mesh));
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(mesh), 6., 1e-12);
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::volume(mesh), 1., 1e-12);
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(6)), Point_3(1, 1, 1));
}

TEST(MeshIo, ReportsTheRepairOfANonManifoldSoup) {
  // Two triangles touching at one vertex, the first one stored twice.
  Mesh mesh;
  const Read_report report = prominent::io::read_mesh(data_dir + "/bowtie_nonmanifold.off", mesh);
  EXPECT_TRUE(report.repaired);
  EXPECT_FALSE(report.vertex_order_preserved);
  EXPECT_EQ(mesh.number_of_faces(), 2u);
  EXPECT_EQ(mesh.number_of_vertices(), 6u);  // the pinched vertex duplicated
  EXPECT_EQ(report.repairs,
            (std::vector<std::string>{"1 duplicate polygons removed",
                                      "1 points duplicated to make non-manifold vertices manifold"}));
  prominent::io::Read_options strict;
  strict.allow_repair = false;
  EXPECT_NE(read_error(data_dir + "/bowtie_nonmanifold.off", strict).find("repair is disabled"),
            std::string::npos);
}

TEST(MeshIo, CarriesPropertiesThroughARepair) {
  // A soup needing repair (a duplicate point) keeps each vertex's property value.
  Temporary_directory directory;
  const std::string path = directory.file("welded.ply");
  write_file(path,
             "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
             "property float id\nelement face 3\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0 10\n1 0 0 11\n0 1 0 12\n1 1 0 13\n1 0 0 14\n3 0 1 2\n3 4 3 2\n3 0 1 2\n");
  Mesh mesh;
  Vertex_table table;
  const Read_report report = prominent::io::read_mesh(path, mesh, &table);
  ASSERT_TRUE(report.repaired);
  EXPECT_FALSE(report.vertex_order_preserved);
  ASSERT_EQ(mesh.number_of_vertices(), 4u);
  const Vertex_table::Column* id = table.find("id");
  ASSERT_NE(id, nullptr);
  ASSERT_EQ(id->values.size(), 4u);
  for (const auto v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    const float expected = p == Point_3(0, 0, 0)   ? 10
                           : p == Point_3(1, 0, 0) ? 11
                           : p == Point_3(0, 1, 0) ? 12
                                                   : 13;
    EXPECT_EQ(id->values[v.idx()], expected) << p;
  }
}

TEST(MeshIo, DecidesLikeCgalWhetherASoupIsAMesh) {
  Temporary_directory directory;
  const std::vector<std::pair<std::string, std::string>> soups{
      {"flipped", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 2 3\n"},
      {"tetrahedron", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
      {"fin", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"},
      {"repeated", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 1 3\n"},
      {"strip", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 2 1 3\n"},
  };
  std::vector<std::string> paths;
  for (const auto& [name, text] : soups) {
    paths.push_back(directory.file(name + ".off"));
    write_file(paths.back(), text);
  }
  for (const std::string name : {"octahedron.off", "cube_quads.off", "bowtie_nonmanifold.off"})
    paths.push_back(data_dir + "/" + name);
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    std::vector<Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    ASSERT_TRUE(CGAL::IO::read_polygon_soup(path, points, polygons));
    const bool is_mesh = CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons);
    Mesh mesh;
    EXPECT_EQ(prominent::io::read_mesh(path, mesh).repaired, !is_mesh);
  }
}

TEST(MeshIo, MalformedFilesFailWithOneLineNamingFileAndProblem) {
  Temporary_directory directory;
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string binary = read_file(data_dir + "/octahedron_binary_le.ply");
  struct Case {
    std::string name, bytes, expected;
  };
  const std::vector<Case> cases{
      {"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "vertex 1 has a non-finite y"},
      {"inf.ply", ply_head + "0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n", "vertex 2 has a non-finite y"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "face 0 refers to vertex 7"},
      {"negative.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 -2 1\n",
       "face 0 has the negative vertex index -2"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "face 1 refers to vertex 4"},
      {"relative.obj", "v 0 0 0\nv 1 0 0\nf 1 2 -3\n", "reaches before the first vertex"},
      {"truncated.ply", binary.substr(0, binary.size() - 40), "truncated"},
      {"truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n", "truncated"},
      {"empty.ply", "", "empty file"},
      {"mesh.xyz", "0 0 0\n", "unknown file extension '.xyz'"},
      {"points.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n",
       "no faces"},
      {"edge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "face 0 has 2 vertices"},
      {"header.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "no end_header"},
      // counts the file cannot hold: refused before anything is allocated (was std::bad_alloc)
      {"huge_binary.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 2147483647\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n" +
           std::string(200, '\0'),
       "truncated: the header declares 2147483647 vertex elements but the file ends in vertex 16"},
      {"huge_ascii.ply",
       "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n",
       "the header declares 4000000000 vertex elements but the file holds at most 1"},
      {"huge_faces.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1000000000\nproperty list uchar int vertex_indices\nend_header\n" +
           std::string(36, '\0'),
       "the header declares 1000000000 face elements but the file holds at most 0"},
      {"overflow.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 768614336404564651\nproperty double x\n"
       "property double y\nproperty double z\nend_header\n" +
           std::string(48, '\0'),
       "truncated"},  // 768614336404564651 x 24 bytes wraps around 2^64 to 8
      // the other readers and limits (issue 16): counts, list lengths and index widths
      {"huge.off", "OFF\n2147483647 1 0\n0 0 0\n",
       "truncated: the header declares 2147483647 vertices but the file holds at most 1"},
      {"huge_faces.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "truncated: the header declares 1000000000 faces but the file holds at most 4"},
      {"wide.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n",
       "invalid index '99999999999999999999' in face 0"},
      {"minimum.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n",
       "relative face index -9223372036854775808 reaches before the first vertex"},
      {"long_list.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3000000000000 0 1 2\n",
       "truncated: face 0 declares a vertex_indices list of 3000000000000 items but the file holds at most "
       "4"},
      {"long_list_binary.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n" +
           std::string(36, '\0') + "\xff\xff\xff\xff" + std::string(12, '\0'),
       "truncated: the header declares 1 face elements but the file ends in face 0"},
      {"huge_strips.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "element tristrips 4000000000\nproperty list int int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "the header declares 4000000000 tristrips elements but the file holds at most 5"},
      {"wide_index.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 4294967295\n",
       "face 0 refers to vertex 4294967295 but there are only 3 vertices"},
      {"wider_index.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n",
       "invalid integer '99999999999999999999' in face 0"},
      {"count.stl", std::string(80, '\0') + "\xff\xff\xff\xff" + std::string(50, '\0'),
       "truncated or malformed binary STL: size does not match its triangle count"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = directory.file(c.name);
    write_file(path, c.bytes);
    const std::string message = read_error(path);
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(read_file(path), c.bytes);
  }
  const std::string missing = directory.file("missing.off");
  EXPECT_NE(read_error(missing).find(missing + ": cannot open: No such file"), std::string::npos);
}

TEST(MeshIo, AsciiPlyColoursOutOfRangeAreClampedAndEmptyElementsSkipped) {
  // A uchar written as any number in an ASCII file: clamped to [0, 255] (converting it unclamped is
  // undefined behaviour, found by UBSan). An element without properties declaring 10^18 instances has
  // nothing to read: skipped at once.
  Temporary_directory directory;
  const std::string path = directory.file("colours.ply");
  write_file(
      path,
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement nothing 1000000000000000000\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 300 -5 1e300\n1 0 0 nan 12.7 255\n0 1 0 0 128 -1e300\n3 0 1 2\n");
  Mesh mesh;
  Vertex_table table;
  prominent::io::read_mesh(path, mesh, &table);
  EXPECT_EQ(mesh.number_of_faces(), 1u);
  EXPECT_EQ(table.colors,
            (std::vector<std::array<std::uint8_t, 3>>{{255, 0, 255}, {0, 12, 255}, {0, 128, 0}}));
}

TEST(MeshIo, VertexOfVeryHighDegreeIsReadWithoutQuadraticCost) {
  // A disk of 200,000 triangles around one vertex. The fan test was quadratic in the degree (4e10
  // comparisons here) and so was CGAL's polygon_soup_to_polygon_mesh, which looks for each new edge around
  // its vertex (93 s for this disk); both are linear now (make_polygon_mesh: the CLI reads it in 0.14 s).
  // The disk is a valid mesh, read as it is.
  constexpr std::size_t rim = 200000;
  std::string off = "OFF\n" + std::to_string(rim + 1) + " " + std::to_string(rim) + " 0\n0 0 0\n";
  for (std::size_t k = 0; k < rim; ++k) {
    const double angle = 2 * M_PI * double(k) / double(rim);
    off += std::to_string(std::cos(angle)) + " " + std::to_string(std::sin(angle)) + " 0\n";
  }
  for (std::size_t k = 0; k < rim; ++k)
    off += "3 0 " + std::to_string(1 + k) + " " + std::to_string(1 + (k + 1) % rim) + "\n";
  Temporary_directory directory;
  const std::string path = directory.file("fan.off");
  write_file(path, off);
  Mesh mesh;
  const Read_report report = prominent::io::read_mesh(path, mesh);
  EXPECT_FALSE(report.repaired);
  EXPECT_EQ(mesh.number_of_vertices(), rim + 1);
  EXPECT_EQ(mesh.number_of_faces(), rim);
  EXPECT_EQ(mesh.degree(Mesh::Vertex_index(0)), rim);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
}

/// returns the number of differences between the connectivity (and points) of `a` and `b`, index for index.
std::size_t count_differences(const Mesh& a, const Mesh& b) {
  if (a.number_of_vertices() != b.number_of_vertices() ||
      a.number_of_halfedges() != b.number_of_halfedges() || a.number_of_faces() != b.number_of_faces())
    return std::numeric_limits<std::size_t>::max();
  std::size_t differences = 0;
  for (const auto v : a.vertices())
    differences += (a.point(v) != b.point(v)) + (a.halfedge(v) != b.halfedge(v));
  for (const auto h : a.halfedges())
    differences += (a.target(h) != b.target(h)) + (a.next(h) != b.next(h)) + (a.prev(h) != b.prev(h)) +
                   (a.face(h) != b.face(h));
  for (const auto f : a.faces()) differences += a.halfedge(f) != b.halfedge(f);
  return differences;
}

/// expects `make_polygon_mesh` to make CGAL's mesh of the valid soup (`points`, `polygons`), also from
/// the triangle array when every polygon is a triangle.
void expect_cgal_mesh(const std::vector<Point_3>& points,
                      const std::vector<std::vector<std::size_t>>& polygons) {
  ASSERT_TRUE(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons));
  Mesh expected, made;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, expected);
  prominent::io::internal::make_polygon_mesh(points, polygons, made);
  EXPECT_EQ(count_differences(expected, made), 0u);
  if (!std::all_of(polygons.begin(), polygons.end(), [](const auto& p) { return p.size() == 3; })) return;
  std::vector<std::array<std::size_t, 3>> triangles;
  for (const auto& p : polygons) triangles.push_back({p[0], p[1], p[2]});
  prominent::io::internal::make_polygon_mesh(points, triangles, made);
  EXPECT_EQ(count_differences(expected, made), 0u);
}

TEST(MeshIo, LinearMeshBuildingMakesCgalsMeshIndexForIndex) {
  // read_mesh builds its meshes with make_polygon_mesh instead of polygon_soup_to_polygon_mesh (quadratic
  // in a vertex's degree): the same vertex, halfedge and face indices and the same links, so that every
  // output is unchanged. Polygons in a shuffled order make add_face join separate fans around a vertex.
  using prominent::test::Soup;
  std::mt19937 random(16);
  const auto check = [&](const std::vector<Point_3>& points, std::vector<std::vector<std::size_t>> polygons) {
    expect_cgal_mesh(points, polygons);
    for (int shuffle = 0; shuffle < 3; ++shuffle) {
      std::shuffle(polygons.begin(), polygons.end(), random);
      expect_cgal_mesh(points, polygons);
    }
  };
  const auto from = [](const Soup& soup, std::vector<Point_3>& points) {
    points.clear();
    for (const auto& p : soup.points) points.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> polygons;
    for (const auto& t : soup.triangles) polygons.push_back({t[0], t[1], t[2]});
    return polygons;
  };
  std::vector<Point_3> points;
  {
    SCOPED_TRACE("closed sphere");
    const auto polygons = from(prominent::test::make_sphere(1., 3), points);
    check(points, polygons);
  }
  {
    SCOPED_TRACE("open height field, with an isolated point");
    auto polygons =
        from(prominent::test::make_height_field(30, 0.2, 5, [](double, double) { return 0.; }), points);
    points.emplace_back(100, 100, 100);
    check(points, polygons);
  }
  {
    SCOPED_TRACE("two components and a fan of 2000 triangles");
    auto polygons = from(prominent::test::make_sphere(1., 1), points);
    const std::size_t centre = points.size(), rim = 2000;
    points.emplace_back(5, 0, 0);
    for (std::size_t k = 0; k < rim; ++k)
      points.emplace_back(5 + std::cos(2 * M_PI * double(k) / rim), std::sin(2 * M_PI * double(k) / rim), 0);
    for (std::size_t k = 0; k < rim; ++k)
      polygons.push_back({centre, centre + 1 + k, centre + 1 + (k + 1) % rim});
    check(points, polygons);
  }
  {
    SCOPED_TRACE("triangles, quads, pentagons and hexagons");
    constexpr std::size_t n = 12;
    points.clear();
    for (std::size_t j = 0; j <= n; ++j)
      for (std::size_t i = 0; i <= n; ++i) points.emplace_back(double(i), double(j), 0);
    std::vector<std::vector<std::size_t>> polygons;
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; i += 2) {
        const std::size_t a = j * (n + 1) + i;
        // over two cells of the grid: a hexagon, a pentagon and a triangle, or two quads
        if ((i + j) % 4 == 0) {
          polygons.push_back({a, a + 1, a + 2, a + n + 3, a + n + 2, a + n + 1});
        } else if ((i + j) % 4 == 2) {
          polygons.push_back({a, a + 1, a + 2, a + n + 3, a + n + 2});
          polygons.push_back({a, a + n + 2, a + n + 1});
        } else {
          polygons.push_back({a, a + 1, a + n + 2, a + n + 1});
          polygons.push_back({a + 1, a + 2, a + n + 3, a + n + 2});
        }
      }
    check(points, polygons);
  }
  for (const std::string name : {"octahedron.off", "cube_quads.off", "bowtie_nonmanifold.off"}) {
    SCOPED_TRACE(name);
    const prominent::io::internal::Polygon_soup soup =
        prominent::io::internal::read_polygon_soup(data_dir + "/" + name);
    points = soup.points;
    std::vector<std::vector<std::size_t>> polygons;
    for (std::size_t f = 0; f < soup.number_of_polygons(); ++f)
      polygons.emplace_back(soup.indices.begin() + std::ptrdiff_t(soup.offsets[f]),
                            soup.indices.begin() + std::ptrdiff_t(soup.offsets[f + 1]));
    if (!prominent::io::internal::is_polygon_mesh(soup))
      prominent::io::internal::repair_and_orient(points, polygons);
    check(points, polygons);
  }
}

TEST(MeshIo, SelfOverlappingPolygonsFoundByFuzzingGiveAValidMeshOrAMessage) {
  // Inputs found by the fuzz targets (test/fuzz): polygons of 5 and more corners that fold over themselves.
  // CGAL's constrained-Delaunay triangulation of such a face bound a reference to a null face (UBSan,
  // fuzz_read_stl) or left faces whose halfedges never close, so that `prominent info` looped for ever
  // (fuzz_read_obj); such faces are now filled as holes, and a mesh that is still not valid is refused. The
  // third is simple in rounded plane coordinates but not in the projection CGAL uses, where its
  // triangulation read an uninitialised flag (UBSan, fuzz_repair_mesh): simplicity is now also checked there.
  for (const std::string name : {"fuzz_self_overlapping_facet.stl", "fuzz_self_overlapping_face.obj",
                                 "fuzz_projection_not_simple.off"}) {
    SCOPED_TRACE(name);
    const std::string path = data_dir + "/" + name;
    Mesh mesh;
    try {
      prominent::io::read_mesh(path, mesh);
    } catch (const Mesh_io_error& error) {
      EXPECT_EQ(std::string(error.what()).rfind(path + ": ", 0), 0u) << error.what();
      continue;
    }
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
    EXPECT_TRUE(CGAL::is_triangle_mesh(mesh));
    const prominent::io::Mesh_report report = prominent::io::compute_mesh_report(path);
    EXPECT_EQ(report.mesh.faces, mesh.number_of_faces());
  }
}

TEST(MeshIo, ATriangulationThatJoinsTwoVerticesTwiceIsRefused) {
  // Found by fuzz_repair_mesh: three degenerate polygons (repeated corners) whose triangulation adds, as
  // a diagonal, an edge another polygon already has. The mesh held two edges between the same vertices;
  // written, it read back as another, non-manifold mesh (5 vertices became 7). Refused with its reason.
  const std::string path = data_dir + "/fuzz_diagonal_on_an_edge.off";
  Mesh mesh;
  try {
    prominent::io::read_mesh(path, mesh);
    ADD_FAILURE() << "read";
  } catch (const Mesh_io_error& error) {
    EXPECT_EQ(std::string(error.what()).rfind(path + ": ", 0), 0u) << error.what();
    EXPECT_NE(std::string(error.what()).find("joins two vertices by two edges"), std::string::npos)
        << error.what();
  }
}

TEST(MeshIo, PolygonsOfFiveCornersAndMoreAreTriangulatedAndCanBeWritten) {
  // A pentagon and a hexagon sharing an edge: their triangulation left removed faces in the mesh, which
  // write_mesh refused ("a mesh with garbage"), found by fuzz_repair_mesh.
  Temporary_directory directory;
  const std::string input = directory.file("polygons.off"), output = directory.file("polygons.ply");
  write_file(
      input,
      "OFF\n9 2 0\n0 0 0\n1 0 0\n1.5 1 0\n0.5 1.8 0\n-0.5 1 0\n2.5 0.5 0\n3 1.5 0\n2.5 2.5 0\n1.5 2 0\n"
      "5 0 1 2 3 4\n6 1 5 6 7 8 2\n");
  Mesh mesh;
  const Read_report report = prominent::io::read_mesh(input, mesh);
  EXPECT_EQ(report.triangulated_polygons, 2u);
  EXPECT_FALSE(mesh.has_garbage());
  EXPECT_EQ(mesh.number_of_faces(), 3u + 4u);
  EXPECT_EQ(points_of(mesh)[3], Point_3(0.5, 1.8, 0));  // vertex order kept
  prominent::io::write_mesh(output, mesh);
  Mesh read;
  prominent::io::read_mesh(output, read);
  EXPECT_EQ(faces_of(read), faces_of(mesh));
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(read), CGAL::Polygon_mesh_processing::area(mesh), 1e-12);
}

TEST(MeshIo, WritesAtomicallyAndRefusesTheInput) {
  Temporary_directory directory;
  const std::string input = directory.file("input.ply");
  write_file(input, read_file(data_dir + "/octahedron_binary_le.ply"));
  const std::string original = read_file(input);
  Mesh mesh;
  prominent::io::read_mesh(input, mesh);
  prominent::io::Write_options options;
  options.refuse_path = input;
  fs::create_hard_link(input, directory.file("link.ply"));
  for (const std::string& target : {input, directory.file("./input.ply"), directory.file("link.ply")}) {
    SCOPED_TRACE(target);
    EXPECT_THROW(prominent::io::write_mesh(target, mesh, {}, options), Mesh_io_error);
    EXPECT_EQ(read_file(input), original);
  }
  Vertex_table wrong;
  wrong.add("k1", std::vector<float>(5));  // the mesh has 6 vertices
  EXPECT_THROW(prominent::io::write_mesh(directory.file("out.ply"), mesh, wrong), Mesh_io_error);
  EXPECT_THROW(prominent::io::write_mesh(directory.file("missing/out.ply"), mesh), Mesh_io_error);
  EXPECT_THROW(prominent::io::write_mesh(directory.file("out.xyz"), mesh), Mesh_io_error);
  EXPECT_EQ(directory.listing(), (std::vector<std::string>{"input.ply", "link.ply"}));
  prominent::io::write_mesh(directory.file("out.ply"), mesh, {}, options);
  EXPECT_TRUE(fs::exists(directory.file("out.ply")));
}

/// returns the names in `directory` that are temporaries of `name` (".NAME.tmp-XXXXXX").
std::vector<std::string> temporaries_of(const Temporary_directory& directory, const std::string& name) {
  std::vector<std::string> found;
  for (const std::string& entry : directory.listing())
    if (entry.rfind("." + name + ".tmp-", 0) == 0) found.push_back(entry);
  return found;
}

/// waits for the child `pid`; returns its exit code, or -signal if a signal ended it.
int wait_for(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1000;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(AtomicFile, KilledWriterLeavesThePreviousFileAndTheNextWriteRemovesItsTemporary) {
  Temporary_directory directory;
  const std::string path = directory.file("out.ply");
  write_file(path, "previous");
  const pid_t writer = ::fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {  // dies by SIGKILL in the middle of its write
    prominent::io::Atomic_file file(path);
    file.write(std::string(1 << 16, 'x'));
    std::fflush(file.stream());
    ::raise(SIGKILL);
    ::_exit(1);
  }
  EXPECT_EQ(wait_for(writer), -SIGKILL);
  EXPECT_EQ(read_file(path), "previous");
  ASSERT_EQ(temporaries_of(directory, "out.ply").size(), 1u);  // hidden, and its writer is dead
  EXPECT_EQ(fs::file_size(directory.file(temporaries_of(directory, "out.ply")[0])), 1u << 16);

  const Mesh mesh = make_sphere_mesh(1);
  prominent::io::write_mesh(path, mesh);
  EXPECT_EQ(directory.listing(), std::vector<std::string>{"out.ply"});
  Mesh read;
  prominent::io::read_mesh(path, read);
  EXPECT_EQ(read.number_of_vertices(), mesh.number_of_vertices());
}

TEST(AtomicFile, ConcurrentWritersEndWithOneCompleteFileAndLeaveEachOthersTemporaryAlone) {
  Temporary_directory directory;
  const std::string path = directory.file("out.ply");
  int ready[2], go[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(go), 0);
  const pid_t writer = ::fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {  // writes, waits while the parent writes the same file, then commits
    prominent::io::Atomic_file file(path);
    file.write(std::string("the child's complete file"));
    char byte = 1;
    if (::write(ready[1], &byte, 1) != 1 || ::read(go[0], &byte, 1) != 1) ::_exit(3);
    try {
      file.commit();
    } catch (const Mesh_io_error&) {
      ::_exit(2);  // its temporary was removed under it
    }
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  const Mesh mesh = make_sphere_mesh(1);
  prominent::io::write_mesh(path, mesh);  // its clean-up must leave the living writer's temporary alone
  EXPECT_EQ(temporaries_of(directory, "out.ply").size(), 1u);
  Mesh read;
  prominent::io::read_mesh(path, read);
  EXPECT_EQ(read.number_of_vertices(), mesh.number_of_vertices());
  ASSERT_EQ(::write(go[1], &byte, 1), 1);
  EXPECT_EQ(wait_for(writer), 0);
  EXPECT_EQ(read_file(path), "the child's complete file");  // the last rename wins, complete
  EXPECT_EQ(directory.listing(), std::vector<std::string>{"out.ply"});
  for (int descriptor : {ready[0], ready[1], go[0], go[1]}) ::close(descriptor);
}

TEST(AtomicFile, FullDiskGivesItsReasonAndLeavesThePreviousFileAndNoTemporary) {
  // A full disk simulated by a file-size limit (RLIMIT_FSIZE, as `ulimit -f`) in a child process: the
  // write fails with EFBIG as it would with ENOSPC. (A real full tmpfs: the CLI test of the same name.)
  Temporary_directory directory;
  const std::string path = directory.file("out.ply");
  write_file(path, "previous");
  const Mesh mesh = make_sphere_mesh(3);  // a PLY of about 20 KB
  const pid_t writer = ::fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::signal(SIGXFSZ, SIG_IGN);
    try {
      prominent::io::write_mesh(path, mesh);
    } catch (const Mesh_io_error& error) {
      const std::string message = error.what();
      const bool is_clear = message.rfind(path + ": cannot write: File too large (nothing written", 0) == 0;
      ::_exit(is_clear ? 0 : 1);
    }
    ::_exit(2);
  }
  EXPECT_EQ(wait_for(writer), 0);
  EXPECT_EQ(read_file(path), "previous");
  EXPECT_EQ(directory.listing(), std::vector<std::string>{"out.ply"});
}

TEST(MeshReport, CountsWhatIsWrongOnSoupAndMesh) {
  const prominent::io::Mesh_report octahedron =
      prominent::io::compute_mesh_report(data_dir + "/octahedron.off");
  EXPECT_EQ(octahedron.mesh.vertices, 6u);
  EXPECT_EQ(octahedron.mesh.edges, 12u);
  EXPECT_EQ(octahedron.mesh.border_edges, 0u);
  EXPECT_EQ(octahedron.mesh.connected_components, 1u);
  EXPECT_NEAR(octahedron.mesh.median_edge_length, std::sqrt(2.), 1e-12);
  EXPECT_EQ(octahedron.mesh.bounding_box.min, (std::array<double, 3>{-1, -1, -1}));
  EXPECT_TRUE(octahedron.problems.empty());
  EXPECT_TRUE(octahedron.full_repair.empty());

  const prominent::io::Mesh_report bowtie =
      prominent::io::compute_mesh_report(data_dir + "/bowtie_nonmanifold.off");
  EXPECT_EQ(bowtie.soup.points, 5u);
  EXPECT_EQ(bowtie.soup.polygons, 3u);
  EXPECT_EQ(bowtie.soup.non_manifold_vertices, 1u);
  EXPECT_EQ(bowtie.soup.duplicate_polygons, 1u);
  EXPECT_EQ(bowtie.soup.connected_components, 1u);  // through the shared vertex
  EXPECT_EQ(bowtie.mesh.connected_components, 2u);  // through edges, after the vertex is split
  EXPECT_EQ(bowtie.mesh.boundary_loops, 2u);
  EXPECT_EQ(bowtie.mesh.border_edges, 6u);
  EXPECT_TRUE(bowtie.read.repaired);

  // A degenerate (collinear) triangle and an isolated and a duplicate point.
  Temporary_directory directory;
  const std::string path = directory.file("degenerate.off");
  write_file(path, "OFF\n6 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n5 5 5\n0 1 0\n3 0 1 2\n3 0 1 3\n");
  const prominent::io::Mesh_report degenerate = prominent::io::compute_mesh_report(path);
  EXPECT_EQ(degenerate.soup.degenerate_polygons, 1u);
  EXPECT_EQ(degenerate.mesh.degenerate_faces, 1u);
  EXPECT_EQ(degenerate.soup.isolated_points, 2u);
  EXPECT_EQ(degenerate.soup.duplicate_points, 1u);

  const nlohmann::json json = nlohmann::json::parse(prominent::io::write_mesh_report_json(bowtie));
  EXPECT_EQ(json["soup"]["non_manifold_vertices"], 1);
  EXPECT_EQ(json["mesh"]["faces"], 2);
  EXPECT_EQ(json["read"]["repaired"], true);
  EXPECT_EQ(json["problems"].size(), bowtie.problems.size());
}

}  // namespace

namespace {

TEST(VertexTable, SetReplacesAColumnOrAppendsIt) {
  prominent::io::Vertex_table table;
  table.add("k1", {1.f, 2.f});
  table.add("k2", {3.f, 4.f});
  table.set("k1", {5.f, 6.f});
  ASSERT_EQ(table.columns.size(), 2u);
  EXPECT_EQ(table.columns[0].name, "k1");
  EXPECT_EQ(table.find("k1")->values, (std::vector<float>{5.f, 6.f}));
  EXPECT_EQ(table.find("k2")->values, (std::vector<float>{3.f, 4.f}));
  table.set("beta", {7.f, 8.f});
  ASSERT_EQ(table.columns.size(), 3u);
  EXPECT_EQ(table.columns[2].name, "beta");
  EXPECT_EQ(table.find("beta")->values, (std::vector<float>{7.f, 8.f}));
}

}  // namespace
