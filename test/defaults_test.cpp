// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Every documented default is the code's default: the table of doc/method.md §12, the defaults the README
// states and those the settings' comments state are read from the source tree and compared with the member
// initialisers of the settings structs (Field_settings{}, Enhance_settings{}, ...). A default changed in
// the code but not in the documentation, or the other way round, fails here.

#include <prominent/core/along_field.h>
#include <prominent/core/coloring.h>
#include <prominent/core/curves.h>
#include <prominent/core/enhancement.h>
#include <prominent/core/field_types.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// returns the text of `path`, relative to the source tree.
std::string read_source_file(const std::string& path) {
  std::ifstream in(std::string(PROMINENT_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// returns `text` without comment markers (`///<`, `///`, `//`) and with every run of white space made one
/// space, so that a phrase of a comment is found whatever its line breaks.
std::string as_prose(const std::string& text) {
  const std::string uncommented = std::regex_replace(text, std::regex("//+<?"), " ");
  return std::regex_replace(uncommented, std::regex("\\s+"), " ");
}

/// returns `format` with the `%g`, `%d` conversions filled from `values` (printf formatting).
template <typename... Values>
std::string phrase(const char* format, Values... values) {
  char text[512];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

/// A default as the code has it: a number, and whether it is a multiple of the mesh scale l.
struct Code_default {
  double value = 0;
  bool is_relative = false;
};

Code_default of(double value) {
  return {value, false};
}
Code_default of(const prominent::Length& length) {
  return {length.value, length.is_relative};
}

/// the settings documented in the table of doc/method.md §12, by the name the table gives them.
std::map<std::string, Code_default> code_defaults() {
  const prominent::Differential_quantities_settings jets;
  const prominent::Base_normals_settings base;
  const prominent::Relief_directions_settings relief;
  const prominent::Field_settings field;
  const prominent::Smooth_field_settings smooth;
  const prominent::Enhance_settings enhance;
  const prominent::Along_field_settings along;
  const prominent::Coloring_settings coloring;
  const prominent::Curves_settings curves;
  return {
      {"Differential_quantities_settings::rings", of(jets.rings)},
      {"Differential_quantities_settings::degree", of(jets.degree)},
      {"Base_normals_settings::base_scale", of(base.base_scale)},
      {"Relief_directions_settings::fit_radius", of(relief.fit_radius)},
      {"Field_settings::curvature_threshold", of(field.curvature_threshold)},
      {"Field_settings::residual_threshold", of(field.residual_threshold)},
      {"Field_settings::strength_threshold", of(field.strength_threshold)},
      {"Field_settings::strength_noise_factor", of(field.strength_noise_factor)},
      {"Field_settings::bend_threshold", of(field.bend_threshold)},
      {"Field_settings::bend_noise_factor", of(field.bend_noise_factor)},
      {"Field_settings::literal_edge_threshold", of(field.literal_edge_threshold)},
      {"Field_settings::smooth.constraint_weight", of(field.smooth.constraint_weight)},
      {"Smooth_field_settings::constraint_weight", of(smooth.constraint_weight)},
      {"Smooth_field_settings::tolerance", of(smooth.tolerance)},
      {"Smooth_field_settings::maximal_iterations", of(smooth.maximal_iterations)},
      {"Enhance_settings::filter_scale", of(enhance.filter_scale)},
      {"prominent::automatic_bilateral_iterations", of(double(prominent::automatic_bilateral_iterations))},
      {"prominent::automatic_tangential_iterations", of(double(prominent::automatic_tangential_iterations))},
      {"prominent::tangential_step", of(prominent::tangential_step)},
      {"Enhance_settings::inflation_factor", of(enhance.inflation_factor)},
      {"Enhance_settings::pre_smoothing_iterations", of(enhance.pre_smoothing_iterations)},
      {"Enhance_settings::flow_iterations", of(enhance.flow_iterations)},
      {"prominent::default_flow_iterations", of(double(prominent::default_flow_iterations))},
      {"Enhance_settings::flow_step", of(enhance.flow_step)},
      {"Enhance_settings::flow_step_cap", of(enhance.flow_step_cap)},
      {"Enhance_settings::height_range_radius", of(enhance.height_range_radius)},
      {"Enhance_settings::vertex_iterations", of(enhance.vertex_iterations)},
      {"Enhance_settings::normal_scale", of(enhance.normal_scale)},
      {"Enhance_settings::normal_range_sigma", of(enhance.normal_range_sigma)},
      {"Enhance_settings::normal_range_factor", of(enhance.normal_range_factor)},
      {"Feature_adapted_range_factor::narrow_feature_scale",
       of(prominent::Feature_adapted_range_factor::narrow_feature_scale)},
      {"Feature_adapted_range_factor::wide_feature_scale",
       of(prominent::Feature_adapted_range_factor::wide_feature_scale)},
      {"Feature_adapted_range_factor::narrow_factor",
       of(prominent::Feature_adapted_range_factor::narrow_factor)},
      {"Feature_adapted_range_factor::wide_factor", of(prominent::Feature_adapted_range_factor::wide_factor)},
      {"Enhance_settings::normal_along_factor", of(enhance.normal_along_factor)},
      {"Enhance_settings::normal_unguided_spread_factor", of(enhance.normal_unguided_spread_factor)},
      {"Enhance_settings::normal_discrepancy", of(enhance.normal_discrepancy)},
      {"Enhance_settings::outlier_threshold", of(enhance.outlier_threshold)},
      {"Enhance_settings::plane_flatness", of(enhance.plane_flatness)},
      {"Along_field_settings::sigma_along", of(along.sigma_along)},
      {"Along_field_settings::sigma_across", of(along.sigma_across)},
      {"Coloring_settings::lambda", of(coloring.lambda)},
      {"Curves_settings::minimal_segments", of(double(curves.minimal_segments))},
  };
}

TEST(Defaults, MethodTableIsTheCode) {
  const std::string method = read_source_file("doc/method.md");
  const std::size_t section = method.find("## 12. Defaults");
  ASSERT_NE(section, std::string::npos) << "doc/method.md has no section 12, Defaults";
  // a row: | `Struct::member` | 3.5 l | reason |
  const std::regex row("\\| `([A-Za-z_]+::[A-Za-z_.]+)` \\| ([-+0-9.e]+)( l)? \\|");
  std::map<std::string, Code_default> expected = code_defaults();
  std::size_t rows = 0;
  const std::string table = method.substr(section);
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator(); ++it) {
    ++rows;
    const std::string name = (*it)[1];
    const auto found = expected.find(name);
    if (found == expected.end()) {
      ADD_FAILURE() << "doc/method.md §12 documents " << name << ", which this test does not check";
      continue;
    }
    EXPECT_DOUBLE_EQ(std::stod((*it)[2]), found->second.value) << name;
    EXPECT_EQ((*it)[3].matched, found->second.is_relative) << name << ": relative to l or not";
    expected.erase(found);
  }
  EXPECT_GT(rows, 0u);
  for (const auto& [name, value] : expected) ADD_FAILURE() << name << " is missing from doc/method.md §12";
}

TEST(Defaults, ReadmeStatesTheCodeDefaults) {
  const std::string readme = as_prose(read_source_file("README.md"));
  const prominent::Field_settings field;
  ASSERT_TRUE(field.base_scale.is_relative && field.fit_radius.is_relative &&
              field.strength_threshold.is_relative);
  const char* representation =
      field.smooth.representation == prominent::Field_representation::line ? "line field" : "vector field";
  const char* solver = field.smooth.solver == prominent::Field_solver::conjugate_gradient ? "CG" : "direct";
  EXPECT_NE(
      readme.find(phrase("%d rings, degree %d, `S = %gl`, `R = %gl`, `C = %g`, `E = %g`, `H = %gl`, "
                         "`W = %g`, %s, %s",
                         field.jets.rings, field.jets.degree, field.base_scale.value, field.fit_radius.value,
                         field.curvature_threshold, field.residual_threshold, field.strength_threshold.value,
                         field.smooth.constraint_weight, representation, solver)),
      std::string::npos)
      << "the field command's defaults";

  const prominent::Enhance_settings enhance;
  using F = prominent::Feature_adapted_range_factor;
  for (const std::string& stated :
       {phrase("`sigma_c = S`, default %g l", enhance.filter_scale.value),
        phrase("`--bilateral-iterations N`, default `auto`: %d", prominent::automatic_bilateral_iterations),
        phrase("default `MU` = %g", enhance.inflation_factor),
        phrase("`tau = T l`, default %g l²", enhance.flow_step.value),
        phrase("at most `--flow-iterations` iterations, default %d", prominent::default_flow_iterations),
        phrase("spatial sigma `--normal-scale`, default %g l", enhance.normal_scale.value),
        phrase("`--normal-along A` times wider along the field's feature curves, default %g",
               enhance.normal_along_factor),
        std::string("range sigma `--normal-range`, default `auto`: each iteration `--normal-range-factor` "
                    "times"),
        phrase(
            "`--normal-range-factor` defaults to `auto`: from the scan's feature scale (printed), %g for "
            "features narrower than %g l, rising linearly to %g for features wider than %g l and where the "
            "feature scale is not measured",
            F::narrow_factor, F::narrow_feature_scale, F::wide_factor, F::wide_feature_scale),
        phrase("`--vertex-iterations` times (default %d)", enhance.vertex_iterations)})
    EXPECT_NE(readme.find(stated), std::string::npos) << "README: " << stated;

  const prominent::Along_field_settings along;
  EXPECT_NE(readme.find(phrase("`--smooth-across`, default %g l", along.sigma_across.value)),
            std::string::npos);
  const prominent::Curves_settings curves;
  EXPECT_NE(readme.find(phrase("`N` segments (default %d)", int(curves.minimal_segments))),
            std::string::npos);
}

TEST(Defaults, SettingsCommentsStateTheCodeDefaults) {
  const std::string field_types = as_prose(read_source_file("include/prominent/core/field_types.h"));
  const prominent::Field_settings field;
  for (const std::string& stated :
       {phrase("%g l: the field benchmark's sweep", prominent::Base_normals_settings{}.base_scale.value),
        phrase("%g l holds ~40 neighbours", prominent::Relief_directions_settings{}.fit_radius.value),
        phrase("the prominent field chain uses %g (`Field_settings::smooth`)",
               field.smooth.constraint_weight),
        phrase("The chain's constraint weight is %g", field.smooth.constraint_weight),
        phrase("alone defaults to %g", prominent::Smooth_field_settings{}.constraint_weight)})
    EXPECT_NE(field_types.find(stated), std::string::npos) << "field_types.h: " << stated;
  EXPECT_EQ(prominent::Smooth_field_settings{}.tolerance, prominent::default_solver_tolerance);

  const std::string enhancement = as_prose(read_source_file("include/prominent/core/enhancement.h"));
  const prominent::Enhance_settings enhance;
  for (const std::string& stated :
       {phrase("%g l and %d iterations", enhance.filter_scale.value,
               prominent::automatic_bilateral_iterations),
        phrase("`edge_lengths(%g)` is tau = %g l^2", enhance.flow_step.value, enhance.flow_step.value)})
    EXPECT_NE(enhancement.find(stated), std::string::npos) << "enhancement.h: " << stated;

  const std::string along_field = as_prose(read_source_file("include/prominent/core/along_field.h"));
  const prominent::Along_field_settings along;
  EXPECT_NE(along_field.find(
                phrase("with %g l along and %g l across", along.sigma_along.value, along.sigma_across.value)),
            std::string::npos);
}

/// returns the enumerator of `enum class Name { ... }` in `header` whose documentation says "(default)":
/// a trailing `///<` comment on its line or a leading `///` comment above it.
std::string documented_default_enumerator(const std::string& header, const std::string& name) {
  const std::size_t begin = header.find("enum class " + name + " {");
  if (begin == std::string::npos) return "enum " + name + " not found";
  const std::size_t end = header.find("};", begin);
  std::istringstream block(header.substr(begin, end - begin));
  std::string line, found;
  bool is_pending = false;
  const std::regex enumerator("^\\s*([a-z_]+)\\s*[,=]?(.*)$");
  for (std::getline(block, line); std::getline(block, line);) {
    std::smatch match;
    const bool is_default = line.find("(default)") != std::string::npos;
    if (std::regex_match(line, match, enumerator)) {
      if (is_pending || is_default) found += (found.empty() ? "" : " ") + match[1].str();
      is_pending = false;
    } else if (is_default) {
      is_pending = true;  // a leading comment: the next enumerator is the default
    }
  }
  return found;
}

TEST(Defaults, EnumeratorsMarkedDefaultAreTheCodeDefaults) {
  const std::string header = read_source_file("include/prominent/core/field_types.h");
  const prominent::Differential_quantities_settings jets;
  const prominent::Smooth_field_settings smooth;
  EXPECT_EQ(documented_default_enumerator(header, "Jet_solver"),
            jets.solver == prominent::Jet_solver::normal_equations ? "normal_equations" : "cgal_svd");
  EXPECT_EQ(documented_default_enumerator(header, "Field_representation"),
            smooth.representation == prominent::Field_representation::line ? "line" : "vector");
  EXPECT_EQ(documented_default_enumerator(header, "Field_solver"),
            smooth.solver == prominent::Field_solver::conjugate_gradient ? "conjugate_gradient" : "direct");
}

}  // namespace
