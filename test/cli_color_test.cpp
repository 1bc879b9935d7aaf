// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of `prominent color`, `render`, `compare` and `curves` on a straight step: outputs parse
// with the documented columns and sizes, the colours follow the scalar, the SVG holds one relief edge,
// bad arguments exit 2 without output.

#include <prominent/io/mesh_io.h>
#include <prominent/render/render.h>
#include <prominent/smooth_along_field.h>

#include "support/test_meshes.h"

#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <regex>
#include <set>
#include <string>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Cli_run {
  int exit_code = -1;
  std::string err;
};

std::string quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A directory with a step mesh (height 2, half-width 1.5, edge ~1, as the field tests), removed at the end.
class Step_directory {
 public:
  Step_directory() {
    path_ =
        fs::temp_directory_path() / ("prominent_cli_color_test_" + std::to_string(std::random_device{}()));
    fs::create_directories(path_);
    const auto mesh = prominent::test::build_mesh<prominent::io::Mesh>(prominent::test::make_patch(
        [](double u, double v) { return Eigen::Vector3d(u, v, 2 * 0.5 * (1 - std::tanh(u / 1.5))); }, -15, 15,
        -15, 15, 30));
    prominent::io::write_mesh(file("step.ply"), mesh);
  }
  ~Step_directory() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  Cli_run run(const std::string& arguments) const {
    const std::string err = file("stderr.txt");
    const std::string command =
        quote(PROMINENT_CLI_PATH) + " " + arguments + " >/dev/null 2>" + quote(err) + " </dev/null";
    const int status = std::system(command.c_str());
    Cli_run result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.err = read_file(err);
    fs::remove(err);
    return result;
  }

 private:
  fs::path path_;
};

/// returns how often `needle` occurs in `text`.
std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(CliColor, WritesColorsTheScalarAndTheFieldColumns) {
  const Step_directory d;
  for (const char* const name : {"prominent", "mean", "max"}) {
    const std::string method = name;
    const std::string out = d.file("colored_" + method + ".ply");
    const Cli_run run =
        d.run("color " + quote(d.file("step.ply")) + " -o " + quote(out) + " --method " + method);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.err.find("lambda = "), std::string::npos) << run.err;
    prominent::io::Mesh mesh;
    prominent::io::Vertex_table table;
    prominent::io::read_mesh(out, mesh, &table);
    ASSERT_EQ(table.colors.size(), mesh.number_of_vertices());
    const std::string column = method == "max" ? "maximal_curvature" : method + "_curvature";
    for (const std::string& name :
         {column, std::string("prominent_x"), std::string("k1"), std::string("beta")})
      EXPECT_NE(table.find(name), nullptr) << method << ": " << name;
    // Grey levels increase with the scalar.
    const auto& scalar = table.find(column)->values;
    for (std::size_t a = 0; a < scalar.size(); a += 37)
      for (std::size_t b = 0; b < scalar.size(); b += 41)
        if (scalar[a] < scalar[b]) {
          EXPECT_LE(table.colors[a][0], table.colors[b][0]) << method;
        }
    std::set<int> greys;
    for (const auto& c : table.colors) greys.insert(c[0]);
    EXPECT_GT(greys.size(), 20u) << method;
  }
}

// --smooth-along writes, as the scalar column and the colours, the library's smooth_along_field of the
// unsmoothed scalar with the field and normals the same run writes.
TEST(CliColor, SmoothAlongAveragesTheScalarAlongTheField) {
  const Step_directory d;
  const std::string plain = d.file("plain.ply"), smoothed = d.file("smoothed.ply");
  const std::string input = quote(d.file("step.ply"));
  ASSERT_EQ(d.run("color " + input + " -o " + quote(plain)).exit_code, 0);
  const Cli_run run =
      d.run("color " + input + " -o " + quote(smoothed) + " --smooth-along 2 --smooth-across 0.5");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("smoothed along the field"), std::string::npos) << run.err;
  prominent::io::Mesh mesh, same;
  prominent::io::Vertex_table table, smoothed_table;
  prominent::io::read_mesh(plain, mesh, &table);
  prominent::io::read_mesh(smoothed, same, &smoothed_table);
  ASSERT_EQ(same.number_of_vertices(), mesh.number_of_vertices());
  const std::size_t n = mesh.number_of_vertices();
  auto column = [](const prominent::io::Vertex_table& t, const std::string& name) {
    const auto* c = t.find(name);
    EXPECT_NE(c, nullptr) << name;
    return c ? c->values : std::vector<float>();
  };
  const std::vector<float> scalar = column(table, "prominent_curvature");
  std::vector<prominent::io::Kernel::Vector_3> directions, normals;
  const auto sx = column(table, "prominent_x"), sy = column(table, "prominent_y"),
             sz = column(table, "prominent_z");
  const auto nx = column(table, "nx"), ny = column(table, "ny"), nz = column(table, "nz");
  for (std::size_t v = 0; v < n; ++v) {
    directions.emplace_back(sx[v], sy[v], sz[v]);
    normals.emplace_back(nx[v], ny[v], nz[v]);
  }
  const std::vector<double> unsmoothed(scalar.begin(), scalar.end());
  std::vector<double> expected(n);
  prominent::smooth_along_field(mesh, CGAL::make_property_map(unsmoothed),
                                CGAL::make_property_map(directions), CGAL::make_property_map(expected),
                                prominent::parameters::sigma_along(2.).sigma_across(0.5).vertex_normal_map(
                                    CGAL::make_property_map(normals)));
  const std::vector<float> written = column(smoothed_table, "prominent_curvature");
  ASSERT_EQ(written.size(), n);
  double largest = 0, changed = 0;
  for (std::size_t v = 0; v < n; ++v) largest = std::max(largest, std::abs(double(scalar[v])));
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_NEAR(written[v], expected[v], 1e-4 * largest) << v;
    changed = std::max(changed, std::abs(double(written[v]) - scalar[v]));
  }
  EXPECT_GT(changed, 1e-3 * largest);  // the option did something
}

TEST(CliColor, TheScanNoiseChoosesTheScaleUnlessTheUserDoes) {
  const Step_directory d;
  // the step with noise 0.3 l along z
  prominent::io::Mesh mesh;
  prominent::io::read_mesh(d.file("step.ply"), mesh);
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0, 0.3);
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    mesh.point(v) = prominent::io::Kernel::Point_3(p.x(), p.y(), p.z() + noise(random));
  }
  prominent::io::write_mesh(d.file("noisy.ply"), mesh);
  const std::string noisy = quote(d.file("noisy.ply")), out = quote(d.file("out.ply"));
  const Cli_run adaptive = d.run("color " + noisy + " -o " + out);
  ASSERT_EQ(adaptive.exit_code, 0) << adaptive.err;
  EXPECT_NE(adaptive.err.find("radius"), std::string::npos) << adaptive.err;
  EXPECT_NE(adaptive.err.find("chosen by the scan's noise"), std::string::npos) << adaptive.err;
  EXPECT_NE(adaptive.err.find("(as the scan's noise asks)"), std::string::npos) << adaptive.err;
  for (const char* fixed : {"--rings 2", "--radius 2.5l", "--fixed-scale"}) {
    const Cli_run run = d.run("color " + noisy + " -o " + out + " " + std::string(fixed));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err.find("chosen by the scan's noise"), std::string::npos) << fixed << run.err;
  }
  const Cli_run unsmoothed = d.run("color " + noisy + " -o " + out + " --smooth-along 0");
  ASSERT_EQ(unsmoothed.exit_code, 0) << unsmoothed.err;
  EXPECT_EQ(unsmoothed.err.find("smoothed along the field"), std::string::npos) << unsmoothed.err;
  // the clean step keeps the paper's 2-ring jets and no smoothing
  const Cli_run clean = d.run("color " + quote(d.file("step.ply")) + " -o " + out);
  ASSERT_EQ(clean.exit_code, 0) << clean.err;
  EXPECT_NE(clean.err.find("2 rings"), std::string::npos) << clean.err;
  EXPECT_EQ(clean.err.find("smoothed along the field"), std::string::npos) << clean.err;
}

TEST(CliColor, RenderAndCompareWritePngsOfTheRequestedSize) {
  const Step_directory d;
  const std::string colored = d.file("colored.ply");
  ASSERT_EQ(d.run("color " + quote(d.file("step.ply")) + " -o " + quote(colored)).exit_code, 0);
  const std::string png = d.file("render.png");
  const Cli_run rendered =
      d.run("render " + quote(colored) + " -o " + quote(png) +
            " --color-by prominent_curvature --size 320x240 --field --scale-bar --view front");
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  EXPECT_NE(rendered.err.find("field: the input's prominent_x"), std::string::npos) << rendered.err;
  const prominent::render::Image image = prominent::render::read_png(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
  std::size_t red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      red += p[0] > 150 && p[1] < 60 && p[2] < 60;
    }
  EXPECT_GT(red, 200u) << "field glyphs drawn";

  const std::string sheet = d.file("sheet.png");
  const Cli_run compare =
      d.run("compare " + quote(d.file("step.ply")) + " -o " + quote(sheet) + " --size 200x150");
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  const prominent::render::Image s = prominent::render::read_png(sheet);
  // the panels are cropped together to the object plus 6 pixels, 12 pixels apart
  std::smatch panel;
  ASSERT_TRUE(std::regex_search(compare.err, panel, std::regex("4 panels of ([0-9]+)x([0-9]+)")))
      << compare.err;
  const int panel_width = std::stoi(panel[1]), panel_height = std::stoi(panel[2]);
  EXPECT_LE(panel_width, 200);
  EXPECT_LE(panel_height, 150);
  EXPECT_GT(panel_height, 150 - 2 * 6 - 4);  // the step fills the fitted height
  EXPECT_EQ(s.width, 12 + 4 * (panel_width + 12));
  EXPECT_GT(s.height, panel_height);
}

TEST(CliColor, CurvesSvgHoldsTheOneReliefEdge) {
  const Step_directory d;
  const std::string svg = d.file("edges.svg");
  const Cli_run run =
      d.run("curves " + quote(d.file("step.ply")) + " -o " + quote(svg) + " --type relief --view front");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string text = read_file(svg);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(text, "<svg "), 1u);
  EXPECT_EQ(count(text, "</svg>"), 1u);
  EXPECT_EQ(count(text, "<polyline "), 1u) << text.substr(0, 400);
  EXPECT_EQ(count(text, "<polyline "), count(text, "/>"));
  // Every point parses and lies inside the image.
  const std::regex point(R"((-?[0-9.e+-]+),(-?[0-9.e+-]+))");
  std::size_t points = 0;
  const std::string polyline = text.substr(text.find("points=\""));
  for (auto it = std::sregex_iterator(polyline.begin(), polyline.end(), point); it != std::sregex_iterator();
       ++it) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    EXPECT_TRUE(x >= 0 && x <= 1600 && y >= 0 && y <= 1200) << x << "," << y;
    ++points;
  }
  EXPECT_GT(points, 20u);

  const std::string ply = d.file("edges.ply");
  ASSERT_EQ(d.run("curves " + quote(d.file("step.ply")) + " -o " + quote(ply) + " --type relief").exit_code,
            0);
  const std::string header = read_file(ply).substr(0, 300);
  EXPECT_NE(header.find("element edge "), std::string::npos) << header;
  EXPECT_NE(header.find("property float strength"), std::string::npos) << header;
}

TEST(CliColor, RidgeCurvesKeepTheirThresholdWhatever_c_kappa) {
  // The ridge and valley curves' default threshold is 1 / l, their own: it used to be the field's
  // c_kappa / l, which at the paper's c_kappa = 3 (now the field's default) would drop nearly every ridge.
  const Step_directory d;
  std::string thresholds[2], outputs[2];
  const char* c_kappas[2] = {"1", "3"};
  for (int k = 0; k < 2; ++k) {
    const std::string ply = d.file("ridges_" + std::to_string(k) + ".ply");
    const Cli_run run = d.run("curves " + quote(d.file("step.ply")) + " -o " + quote(ply) +
                              " --type ridge --curvature-threshold " + c_kappas[k]);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::smatch match;
    ASSERT_TRUE(std::regex_search(run.err, match, std::regex("ridge curves: threshold ([0-9.e+-]+)")))
        << run.err;
    thresholds[k] = match[1];
    outputs[k] = read_file(ply);
  }
  EXPECT_EQ(thresholds[0], thresholds[1]);
  EXPECT_EQ(outputs[0], outputs[1]);
  // and it is 1 / l: the field prints c_kappa / l, here at c_kappa = 1
  const Cli_run field = d.run("field " + quote(d.file("step.ply")) + " -o " + quote(d.file("field.ply")) +
                              " --curvature-threshold 1");
  ASSERT_EQ(field.exit_code, 0) << field.err;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(field.err, match, std::regex("c_kappa / l = ([0-9.e+-]+)"))) << field.err;
  EXPECT_NEAR(std::stod(thresholds[0]), std::stod(match[1]), 0.01 * std::stod(match[1]));
}

TEST(CliColor, BadArgumentsExitTwoWithoutOutput) {
  const Step_directory d;
  const std::string input = quote(d.file("step.ply"));
  const std::string png = d.file("bad.png");
  for (const std::string& arguments :
       {"render " + input + " -o " + quote(png) + " --size 12x",
        "render " + input + " -o " + quote(png) + " --size 0x100",
        "render " + input + " -o " + quote(png) + " --color-by curvyness",
        "render " + input + " -o " + quote(png) + " --view sideways",
        "render " + input + " -o " + quote(d.file("bad.ply")), "color " + input + " -o " + input,
        "color " + input + " -o " + quote(d.file("bad.ply")) + " --method median",
        "color " + input + " -o " + quote(d.file("bad.ply")) + " --smooth-along -1",
        "color " + input + " -o " + quote(d.file("bad.ply")) + " --smooth-along 2l --smooth-across nan",
        "curves " + input + " -o " + quote(d.file("bad.txt")),
        "compare " + input + " -o " + quote(png) + " --colormap rainbow"}) {
    const Cli_run run = d.run(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.err;
    EXPECT_FALSE(fs::exists(png)) << arguments;
    EXPECT_FALSE(fs::exists(d.file("bad.ply"))) << arguments;
  }
}

}  // namespace
