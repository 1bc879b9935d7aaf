// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SYNTHETIC_SYNTHETIC_RELIEF_H
#define PROMINENT_SYNTHETIC_SYNTHETIC_RELIEF_H

// Synthetic reliefs with ground truth for the tests and the benchmarks (BENCHMARKS.md, "Synthetic reliefs
// with ground truth"). Independent of the code under test: only Eigen and the standard library.
//
// A relief is a smooth base surface X(u, v) (plane, cylinder, sphere patch) parameterised by a 2-D domain in
// length units, plus a height along the base's outward normal N:
//     P(u, v) = X(u, v) + H s(d(u, v) / w) N(u, v),
// where d is the signed distance in the domain to a motif (negative inside), H the relief height (positive:
// the motif is raised; negative: incised), w the step's half-width and s a step profile falling from 1 inside
// to 0 outside, or a ridge along the outline (`Step_profile`). Conventions (doc/method.md §1):
//  - normals are outward: +z for the plane, away from the axis for the cylinder, from the centre for the
//  sphere;
//  - curvature is positive on convex bulges for outward normals (a sphere of radius R has +1/R);
//  - the ground-truth direction is a line field: v and -v are the same direction.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace prominent::synthetic {

inline constexpr double pi = 3.14159265358979323846;

/// A stream of random numbers that is identical on every platform: the raw output of `std::mt19937_64`
/// (fully specified by the standard) turned into numbers by the formulas below, never by the
/// implementation-defined `std::*_distribution`.
class Random_stream {
 public:
  explicit Random_stream(std::uint64_t seed) : engine_(seed) {}
  /// returns the next raw 64-bit output of the engine.
  std::uint64_t next_raw() { return engine_(); }
  /// returns a uniform double in [0, 1) (the top 53 bits of one raw output).
  double uniform();
  /// returns a uniform double in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// returns a fair coin toss (the top bit of one raw output).
  bool coin() { return (engine_() >> 63) != 0; }
  /// returns a standard normal deviate (Marsaglia's polar method; deviates come in pairs).
  double normal();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// returns a well-mixed 64-bit value derived from `seed` and `stream` (SplitMix64), so that independent
/// streams (triangulation, noise) can be drawn from one user seed.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

/// The smooth base surface. The domain coordinates (u, v) are length units: arc length along the directrix of
/// the cylinder, geodesic polar coordinates (azimuthal equidistant map) on the sphere.
enum class Base_kind { plane, cylinder, sphere };

/// Position, outward unit normal and their first derivatives of the base at one domain point.
struct Base_frame {
  Eigen::Vector3d position, normal, position_u, position_v, normal_u, normal_v;
};

/// The base surface: plane z = 0 (X = (u, v, 0)); cylinder of radius R around the y axis
/// (X = (R sin(u/R), v, R cos(u/R))); sphere of radius R centred at the origin, touching (0, 0, R) at u = v =
/// 0.
struct Base_surface {
  Base_kind kind = Base_kind::plane;
  double radius = 1.0;  ///< R for the cylinder and the sphere; unused for the plane

  /// returns the position, normal and first derivatives at `uv` (exact formulas).
  Base_frame frame(const Eigen::Vector2d& uv) const;
  /// returns the base point at `uv`.
  Eigen::Vector3d position(const Eigen::Vector2d& uv) const { return frame(uv).position; }
  /// returns the outward unit normal of the base at `uv`.
  Eigen::Vector3d normal(const Eigen::Vector2d& uv) const { return frame(uv).normal; }
};

/// returns "plane", "cylinder" or "sphere".
std::string base_kind_name(Base_kind kind);

/// The cross-section of the step, s(t) with t = d / w, falling from 1 (inside) to 0 (outside):
///  - `tanh`: (1 - tanh t) / 2, smooth, most of the fall within |t| < 2;
///  - `ramp`: a linear fall over |t| < 1 with creases at t = -1 and 1 (worked stone, CAD-like edges); the
///    creases are rounded over |t -+ 1| < 0.1 only so that the truth's curvature stays finite there;
///  - `rounded`: (1 - sin(pi t / 2)) / 2 over |t| < 1, flat outside: rounded shoulders, tangent-continuous;
///  - `ridge`: not a step but a ridge along the motif's outline, (1 + cos(pi t)) / 2 over |t| < 1, 0 inside
///    and outside: raised, a ridge whose crest bends by pi^2 H / (2 w^2); incised, a valley (an incised
///    outline). Its crest is where Eq. 2 and 4 of the paper take their ridge branch.
enum class Step_profile { tanh, ramp, rounded, ridge };

/// returns "tanh", "ramp", "rounded" or "ridge".
std::string step_profile_name(Step_profile profile);

/// returns s(t) and, in `derivative` if given, s'(t) of `profile`.
double step_profile_value(Step_profile profile, double t, double* derivative = nullptr);

/// The signed distance of a motif at one domain point.
struct Motif_distance {
  double value = 0.0;                                  ///< signed distance d (negative inside the motif)
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< unit gradient of d in the domain; zero on a
                                                       ///< piece's skeleton, where it is undefined
  int piece = -1;                                      ///< the piece attaining the minimum
};

/// A motif: a union of thick curves ("pieces") in the domain, whose signed distance is the minimum of the
/// pieces' exact signed distances (a segment capsule, a thick circular arc, an annulus). The distance is
/// exact outside the motif; it is smooth except on the pieces' skeletons (medial curves, arc centres, the
/// ray of an arc facing its opening), at the inner bisectors of polyline corners and on the seams where two
/// pieces cross. `singular_distance` bounds the distance to that set from below.
class Motif {
 public:
  enum class Piece_kind { segment, arc, ring };
  /// One piece: the points within `half_thickness` of a segment [a, b], of an arc (centre, radius, from
  /// `start_angle` counter-clockwise over `sweep` radians) or of a full circle.
  struct Piece {
    Piece_kind kind = Piece_kind::segment;
    Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  ///< segment ends
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();                          ///< arc and ring
    double radius = 0.0, start_angle = 0.0, sweep = 0.0;                       ///< arc and ring
    double half_thickness = 0.0;
    int previous = -1, next = -1;  ///< neighbours along a path (joined end to start), or -1
  };

  /// adds the capsule of half-thickness `half_thickness` around the segment [a, b] (a disc when a == b).
  void add_stroke(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half_thickness);
  /// adds a disc.
  void add_disc(const Eigen::Vector2d& centre, double radius) { add_stroke(centre, centre, radius); }
  /// adds an annulus: the points within `half_thickness` of the circle (centre, radius).
  void add_ring(const Eigen::Vector2d& centre, double radius, double half_thickness);
  /// adds a thick arc from `start_angle` counter-clockwise over `sweep` (0 < sweep < 2 pi) radians.
  void add_arc(const Eigen::Vector2d& centre, double radius, double start_angle, double sweep,
               double half_thickness);
  /// adds a thick polyline through `points` (consecutive points distinct); corners get their inner bisector.
  void add_polyline(const std::vector<Eigen::Vector2d>& points, double half_thickness,
                    bool is_closed = false);
  /// adds one letter with its lower-left corner at `origin`, `height` tall (outer extent); returns its outer
  /// width. Letters: C I L O T U V. \pre `height > 2 half_thickness`
  double add_letter(char letter, const Eigen::Vector2d& origin, double height, double half_thickness);
  /// adds `text` letter by letter, `gap` apart (outer extents); returns the total width.
  double add_text(const std::string& text, const Eigen::Vector2d& origin, double height,
                  double half_thickness, double gap);
  /// adds a rosette: a central disc plus `petals` capsules from radius `inner` to `outer` around `centre`.
  void add_rosette(const Eigen::Vector2d& centre, int petals, double inner, double outer,
                   double petal_half_width, double core_radius, double phase = 0.0);
  /// adds a square-wave meander (a fret) starting at `start`, running along +u for `periods` periods of
  /// length `period`, `amplitude` high (skeleton), as one polyline.
  void add_meander(const Eigen::Vector2d& start, int periods, double period, double amplitude,
                   double half_thickness);

  /// returns the pieces.
  const std::vector<Piece>& pieces() const { return pieces_; }
  /// returns the signed distance at `p`, its gradient and the minimising piece. \pre the motif is not empty
  Motif_distance signed_distance(const Eigen::Vector2d& p) const;
  /// returns the signed distance of piece `piece` alone at `p`, with its gradient in `gradient` if given.
  double piece_signed_distance(int piece, const Eigen::Vector2d& p,
                               Eigen::Vector2d* gradient = nullptr) const;
  /// returns min(cap, a lower bound on the domain distance from `p` to the set where the motif's signed
  /// distance is not differentiable): exact for single pieces, conservative near seams.
  double singular_distance(const Eigen::Vector2d& p,
                           double cap = std::numeric_limits<double>::infinity()) const;
  /// returns the signed distance and `singular_distance(p, cap)` in one pass; `hint` (a piece likely to be
  /// the nearest, e.g. the previous point's) only speeds the search up.
  std::pair<Motif_distance, double> evaluate(const Eigen::Vector2d& p, double cap, int hint = -1) const;
  /// returns the lower-left and upper-right corners of the motif's bounding box (thickness included).
  std::array<Eigen::Vector2d, 2> bounding_box() const;

 private:
  struct Piece_evaluation {
    double distance;
    Eigen::Vector2d gradient;
    double own_singular_distance;
  };
  // Where a piece meets its successor: near the joint the two distances coincide or touch without a kink,
  // except along the inner bisector of a corner, so the seam there is known exactly (see evaluate).
  struct Joint {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector2d bisector = Eigen::Vector2d::Zero();  // unit, towards the inner side; zero when tangent
    double radius = 0.0;  // within this distance of `point` the bisector is the only seam of the two pieces
  };
  // A lower bound of the distance from p to a seam of neighbours `first` and `second`, given their gaps.
  double neighbour_seam_bound(int first, int second, const Eigen::Vector2d& p, double largest_gap) const;
  Piece_evaluation evaluate_piece(const Piece& piece, const Eigen::Vector2d& p) const;
  // A lower bound of piece `i`'s signed distance at `p`, from its bounding circle.
  double distance_lower_bound(int i, const Eigen::Vector2d& p) const;
  bool are_neighbours(int first, int second) const;
  void join(int first, int second, const Eigen::Vector2d& incoming, const Eigen::Vector2d& outgoing);
  void add_piece(const Piece& piece);

  std::vector<Piece> pieces_;
  std::vector<Eigen::Vector3d> bounding_circles_;  // (centre u, centre v, radius + half-thickness) per piece
  std::vector<Joint> next_joints_;                 // per piece, with its `next`
};

/// The geometry of a relief surface at one domain point (all exact formulas, except `normal_curvature`:
/// Richardson-extrapolated central differences of the exact surface along the direction).
struct Surface_sample {
  Eigen::Vector3d position;   ///< P(u, v)
  Eigen::Vector3d normal;     ///< outward unit normal of the relief surface
  Eigen::Vector3d direction;  ///< unit tangent perpendicular to the level curves of d (surface gradient)
  Eigen::Vector2d domain_direction;  ///< unit domain vector whose image under dP is parallel to `direction`
  double height = 0.0;               ///< H s(d / w)
  double signed_distance = 0.0;      ///< d
  double normal_curvature = 0.0;     ///< normal curvature along `direction` (convex positive)
  bool has_direction = true;  ///< false on a skeleton, where d has no gradient (direction then along dP/du)
};

/// A relief surface: a base, a motif and a step of height `height` (negative: incised), half-width
/// `half_width` and cross-section `profile`.
class Relief_surface {
 public:
  Relief_surface(const Base_surface& base, const Motif& motif, double height, double half_width,
                 Step_profile profile = Step_profile::tanh);
  /// returns H s(d(uv) / w).
  double height(const Eigen::Vector2d& uv) const;
  /// returns P(uv).
  Eigen::Vector3d position(const Eigen::Vector2d& uv) const;
  /// returns the full sample at `uv`.
  Surface_sample sample(const Eigen::Vector2d& uv) const { return sample(uv, motif_.signed_distance(uv)); }
  /// returns the full sample at `uv`, given the motif's signed distance there.
  Surface_sample sample(const Eigen::Vector2d& uv, const Motif_distance& distance) const;
  /// returns P(uv) and the outward unit normal there, given the motif's signed distance (no curvature).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> position_and_normal(const Eigen::Vector2d& uv,
                                                                  const Motif_distance& distance) const;
  const Base_surface& base() const { return base_; }
  const Motif& motif() const { return motif_; }
  double step_height() const { return height_; }
  double half_width() const { return half_width_; }
  Step_profile profile() const { return profile_; }

 private:
  Eigen::Vector3d position_on_piece(int piece, const Eigen::Vector2d& uv) const;
  Eigen::Matrix<double, 3, 2> jacobian(const Base_frame& frame, const Motif_distance& distance) const;

  Base_surface base_;
  Motif motif_;
  double height_, half_width_;
  Step_profile profile_;
};

/// Everything that defines a relief. Lengths marked "in edges" are multiples of the nominal edge length `h`
/// (the grid spacing, resolved from the domain and `target_vertices`); the noise is in units of the measured
/// mean edge length of the noise-free input mesh.
struct Relief_parameters {
  std::string name = "custom";
  Base_surface base;
  Motif motif;
  Eigen::Vector2d domain_min = Eigen::Vector2d(-1.0, -1.0), domain_max = Eigen::Vector2d(1.0, 1.0);
  std::size_t target_vertices = 100000;
  double height_in_edges = 3.0;      ///< H / h
  double half_width_in_edges = 1.5;  ///< w / h
  Step_profile profile = Step_profile::tanh;
  bool is_incised = false;              ///< the motif is cut into the base (height -H) instead of raised
  double noise = 0.0;                   ///< sigma of the normal noise / mean edge length
  double tangential_noise_ratio = 0.3;  ///< sigma of each tangential component / sigma of the normal one
  /// 0: white noise; > 0: the normal noise of each grid row (a scan line, along u) is an AR(1) series with
  /// this correlation length in edges (same sigma), rows independent: stripes, as scanners leave them
  double scan_line_correlation_in_edges = 0.0;
  double outlier_fraction = 0.0;          ///< fraction of vertices moved along the normal by an outlier
  double outlier_size_in_edges = 3.0;     ///< largest outlier offset / mean edge length (uniform in [1/2, 1]
                                          ///< of it, random sign)
  bool is_eroded = false;                 ///< the input uses the eroded step, the truth the sharp one
  double eroded_width_factor = 2.0;       ///< w_eroded / w (> 1)
  double eroded_height_factor = 0.8;      ///< H_eroded / H (in (0, 1])
  double jitter = 0.2;                    ///< grid jitter / grid spacing, in [0, 0.3)
  double feature_band = 1.5;              ///< feature vertices have |d| < feature_band w
  double resolution_in_edges = 0.5;       ///< sigma of `Relief::resolved_curvatures`, in edges
  double singular_margin_in_edges = 2.0;  ///< ... and are this far from where d is not smooth
  double boundary_margin_in_edges = 4.0;  ///< ... and from the domain boundary
  std::uint64_t seed = 1;
};

/// A generated relief: an irregular triangulation of the domain with noisy input positions and per-vertex
/// ground truth. Triangles are counter-clockwise in the domain, hence oriented with outward normals.
struct Relief {
  Relief_parameters parameters;
  std::size_t grid_columns = 0, grid_rows = 0;  ///< vertex (i, j) has index j * grid_columns + i
  double grid_spacing = 0.0;              ///< nominal edge length h (geometric mean of the two spacings)
  double height = 0.0, half_width = 0.0;  ///< H and w of the sharp (true) step
  double input_height = 0.0, input_half_width = 0.0;        ///< the step of the input (eroded or sharp)
  double mean_edge_length = 0.0, median_edge_length = 0.0;  ///< of the noise-free input mesh
  double noise_sigma = 0.0;                                 ///< noise x mean edge length

  std::vector<std::array<std::int32_t, 3>> triangles;
  std::vector<Eigen::Vector2d> domain_points;           ///< (u, v) of every vertex
  std::vector<Eigen::Vector3d> input_positions;         ///< noisy input
  std::vector<Eigen::Vector3d> smooth_input_positions;  ///< input before noise (eroded when `is_eroded`)
  std::vector<Eigen::Vector3d> smooth_input_normals;    ///< its outward normals (the normal noise direction)
  // Ground truth, of the sharp relief:
  std::vector<Eigen::Vector3d> clean_positions;
  std::vector<Eigen::Vector3d> clean_normals;
  std::vector<Eigen::Vector3d>
      directions;                  ///< unit, tangent, perpendicular to the feature curves (line field)
  std::vector<double> curvatures;  ///< normal curvature of the clean surface along `directions`
  /// on feature vertices: `curvatures` averaged across the feature curve with a Gaussian of sigma
  /// `Relief_parameters::resolution_in_edges` h, the curvature a mesh of spacing h can show (a crease's
  /// curvature is a spike no sampling resolves); elsewhere `curvatures`
  std::vector<double> resolved_curvatures;
  std::vector<double> signed_distances;    ///< d in the domain
  std::vector<double> singular_distances;  ///< lower bound of the domain distance to where d is not smooth,
                                           ///< capped at max(8 h, 2 x singular margin)
  std::vector<double> boundary_distances;  ///< domain distance to the domain boundary
  std::vector<std::uint8_t> is_feature;    ///< 1 on feature vertices (see `Relief_parameters`)
  std::vector<std::uint8_t> is_outlier;    ///< 1 where an outlier offset was added to the input

  std::size_t number_of_vertices() const { return clean_positions.size(); }
  /// returns the sharp relief surface of the truth.
  Relief_surface clean_surface() const;
  /// returns the surface the input was sampled from (eroded when `is_eroded`).
  Relief_surface input_surface() const;
};

/// returns the names of the presets.
std::vector<std::string> relief_preset_names();

/// returns the parameters of preset `name` (defaults for size, noise, erosion and seed).
/// Throws `std::invalid_argument` for an unknown name.
Relief_parameters relief_preset(const std::string& name);

/// generates the relief described by `parameters`. Deterministic for a seed: the triangulation and the
/// noise use independent streams, so the same seed gives the same mesh and clean positions at every noise
/// level, and the noise differs between levels only by its scale. Throws `std::invalid_argument` for
/// invalid parameters.
Relief generate_relief(const Relief_parameters& parameters);

/// returns the names of the validation families (BENCHMARKS.md: reliefs the presets do not make): raised and
/// incised motifs, tanh, ramp and rounded profiles, step half-widths 1 to 8 edges, plane, cylinder and
/// sphere, the noise kinds: Gaussian with a large tangential part, sparse outliers, scan-line correlated
/// noise; and ridges and valleys (the `ridge` profile) sharper than one over the edge length at the crest.
std::vector<std::string> validation_family_names();

/// returns the parameters of validation family `name`: its motif is drawn from `seed` (random strokes,
/// arcs, rings, polylines and discs, sized in edges for `target_vertices`), so that defaults chosen on one
/// set of seeds can be reported on another with other motifs. Throws `std::invalid_argument` for an unknown
/// name.
Relief_parameters validation_family(const std::string& name, std::size_t target_vertices, double noise,
                                    std::uint64_t seed);

/// generates preset `name` with the given size, noise, erosion and seed.
Relief generate_preset_relief(const std::string& name, std::size_t target_vertices, double noise,
                              bool is_eroded, std::uint64_t seed);

}  // namespace prominent::synthetic

#endif  // PROMINENT_SYNTHETIC_SYNTHETIC_RELIEF_H
