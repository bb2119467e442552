#include "verification/verification.h"

#include "verification/blockage.h"
#include "verification/chute_envelope.h"
#include "verification/falling_stream.h"
#include "verification/steady_state.h"
#include "verification/stream_section.h"

#include "core/errors.h"
#include "dem/insertion/stream.h"
#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "geometry/head_chute_mesh.h"
#include "geometry/mesh.h"
#include "geometry/mesh_query.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace chute::verification {
namespace {

/// Solid fraction of ore at rest in a chute (a random loose packing) for the fill level [DER].
constexpr double random_packing = 0.6;

constexpr double pi = std::numbers::pi;

std::size_t part_index(const geometry::MeshAssembly& a, const std::string& name) {
  for (std::size_t k = 0; k < a.parts.size(); ++k)
    if (a.parts[k].part == name)
      return k;
  throw InternalError("verify: the chute mesh has no part '" + name + "'");
}

// The lip slab's length, in particle diameters, from which its end is read by a fitted line
// (docs/verification.md "Stream probes"): at 4 the fit has four particle places along it.
constexpr double min_lip_fit_diameters = 4.0;

/// Mass-weighted mean diameter of the size classes [m].
double mean_diameter(const std::vector<dem::SizeClass>& sizes) {
  double mass = 0.0, weighted = 0.0;
  for (const auto& c : sizes) {
    mass += c.mass_fraction;
    weighted += c.mass_fraction * 2.0 * c.radius;
  }
  return mass > 0.0 ? weighted / mass : 0.0;
}

double largest_radius(const std::vector<dem::SizeClass>& sizes) {
  double r = 0.0;
  for (const auto& c : sizes)
    r = std::max(r, c.radius);
  return r;
}

/// A particle's nearest liner surface: its distance and the mesh part.
/// The part of a particle with no surface near it.
constexpr std::size_t no_part = std::numeric_limits<std::size_t>::max();

struct Nearest {
  dem::ParticleId id = 0;
  double distance = 0.0; ///< [m]
  std::size_t part = 0;
  std::size_t triangle = 0;            ///< in the part
  double px = 0.0, py = 0.0, pz = 0.0; ///< the nearest surface point [m]
};

/// Every rank's nearest surfaces on rank 0, sorted by particle id as gather_particles() sorts the
/// particles (collective; the other ranks get nothing).
std::vector<Nearest> gather_nearest(const dem::parallel::Communicator& c,
                                    const std::vector<Nearest>& mine) {
  std::vector<dem::parallel::Bytes> send(static_cast<std::size_t>(c.size()));
  dem::parallel::Packer out(send[0]);
  for (const Nearest& n : mine)
    out.put(n);
  std::vector<Nearest> all;
  for (const dem::parallel::Bytes& bytes : c.alltoall(send)) {
    dem::parallel::Unpacker in(bytes);
    while (!in.done())
      all.push_back(in.get<Nearest>());
  }
  std::sort(all.begin(), all.end(), [](const Nearest& a, const Nearest& b) { return a.id < b.id; });
  return all;
}

/// The q-quantile (0..1) of v, or nothing for an empty sample.
std::optional<double> quantile(std::vector<double> v, double q) {
  if (v.empty())
    return std::nullopt;
  const auto k = static_cast<std::size_t>(std::round(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

std::optional<double> mean(const std::vector<double>& v) {
  if (v.empty())
    return std::nullopt;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// y of a trajectory at x (linear between stations), while x is still increasing.
std::optional<double> height_at(const std::optional<design::Trajectory>& t, double x) {
  if (!t)
    return std::nullopt;
  const auto& s = t->stations;
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (s[k].x < s[k - 1].x)
      return std::nullopt;
    if (s[k - 1].x <= x && x <= s[k].x) {
      const double f = (x - s[k - 1].x) / std::max(s[k].x - s[k - 1].x, 1e-12);
      return s[k - 1].y + f * (s[k].y - s[k - 1].y);
    }
  }
  return std::nullopt;
}

/// x where a trajectory first crosses a polyline, if it does.
std::optional<double> first_crossing(const std::optional<design::Trajectory>& t,
                                     const std::vector<design::Point2>& line) {
  if (!t)
    return std::nullopt;
  if (const auto hit = design::first_crossing(*t, line))
    return hit->at.x;
  return std::nullopt;
}

double slope(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  if (n < 2)
    return 0.0;
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(n);
  const double ym = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxy += (t[k] - tm) * (y[k] - ym);
    sxx += (t[k] - tm) * (t[k] - tm);
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

} // namespace

bool is_side_part(const std::string& part) {
  return part == "side_wall_left" || part == "side_wall_right" || part == "skirt_left" ||
         part == "skirt_right";
}

double slice_flow_scale(const VerifySettings& settings, const design::HeadChuteDesign& d) {
  return settings.slice_width ? d.stream.b_s / *settings.slice_width : 1.0;
}

void check_slice_width(double w, const VerifySettings& settings, double chute_width) {
  const double d_max = settings.sizes.empty() ? 0.0 : 2.0 * largest_radius(settings.sizes);
  const double lo = min_slice_diameters * d_max;
  if (!(w >= lo && w <= chute_width))
    throw InputError("verify.slice_width",
                     fmt::format("= {:.4g} m is out of range (expected {:.4g} m, {:g} of the "
                                 "largest DEM particle's {:.0f} mm, to the chute width {:.4g} m)",
                                 w, lo, min_slice_diameters, 1e3 * d_max, chute_width));
}

double packed_inflow_height(double mdot, double phi, double rho_p, double V_b, double width,
                            const std::vector<dem::SizeClass>& sizes) {
  const dem::SizeSampler sampler(sizes, "verify.sizes");
  // Whole rows of coarse spheres may not hold the burden at φ in its own height: the block is
  // then made taller, 2 % at a time, until its layers carry ṁ (the solid fraction falls as 1/h).
  double h = std::max(mdot / (phi * rho_p * V_b * width), 2.2 * sampler.largest_radius());
  for (int k = 0; k < 200; ++k, h *= 1.02)
    if (mdot / (rho_p * V_b * h * width) <=
        dem::densest_lattice_fraction(0.5 * h, 0.5 * width, sampler))
      return h;
  return h;
}

double inflow_solid_fraction(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                             double rho_p) {
  const double rho_b = in.load.mdot / (d.discharge.burden.A_b * in.load.V_b);
  return std::min(rho_b / rho_p, max_inflow_solid_fraction);
}

dem::SimulationSetup verification_setup(const dem::SimulationSetup& dem,
                                        const VerifySettings& settings,
                                        const design::HeadChuteDesign& d,
                                        const design::HeadChuteInput& in,
                                        const geometry::MeshAssembly& chute, double end_time) {
  dem::SimulationSetup s = dem;
  const auto& species = s.properties.species;
  const auto find_species = [&](const std::string& name) -> std::optional<std::uint32_t> {
    for (std::size_t k = 0; k < species.size(); ++k)
      if (species[k].name == name)
        return static_cast<std::uint32_t>(k);
    return std::nullopt;
  };
  const auto particle = find_species(settings.species);
  if (!particle || species[*particle].is_wall)
    throw InputError(
        "verify.species",
        fmt::format("= '{}' is not a particle species of dem.species", settings.species));
  // A periodic slice (docs/verification.md "Periodic slice") has no side walls or skirts: the
  // slice stands for the middle of the stream, far from them.
  const std::optional<double> slice = settings.slice_width;
  s.meshes.clear();
  for (const auto& part : chute.parts) {
    if (slice && is_side_part(part.part))
      continue;
    const auto sp = find_species(part.liner);
    if (!sp || !species[*sp].is_wall) {
      // The belts and the pulley take conveyor.belt_liner ('belt' when it is not given).
      const bool belt = part.part == "receiving_belt" || part.part == "feed_belt" ||
                        part.part == "head_pulley" || part.part == "return_belt";
      throw InputError(
          "dem.species",
          fmt::format("has no wall material named '{}' (the liner of the chute part "
                      "'{}'{}); add it with wall: true",
                      part.liner, part.part,
                      belt ? ", from conveyor.belt_liner, 'belt' when not given" : ""));
    }
    s.meshes.emplace_back(part, *sp);
  }
  s.packs.clear();
  s.planes.clear();

  // The inflow (docs/verification.md "The inflow"): ore loaded onto the feed belt a little behind
  // the pulley, moving with the belt, through a vertical rectangle across the burden width.
  // Packed: a block at the design's bulk density (at most a random pack's 0.6), its rectangle
  // the burden's cross-section, its lowest spheres on the belt. Loose: a cloud at a solid
  // fraction of 0.2 that settles onto the belt.
  const double R_max = largest_radius(settings.sizes);
  const double R_s = in.pulley.R_h + in.pulley.t_belt;
  const double rho_p = species[*particle].density;
  if (slice)
    check_slice_width(*slice, settings, in.chute_width);
  // The slice takes the design's mass flow per unit width of its stream, b_s on hood and spoon,
  // over its whole width.
  const double width =
      slice ? *slice : std::min(d.discharge.burden.b_w, in.chute_width - 4.0 * R_max);
  const double mdot = slice ? in.load.mdot * *slice / d.stream.b_s : in.load.mdot;
  if (!(width > 4.0 * R_max))
    throw InputError("verify.sizes",
                     fmt::format("particles of {:.0f} mm are too large for a {:.0f} mm wide "
                                 "burden",
                                 2e3 * R_max, 1e3 * d.discharge.burden.b_w));
  const double height =
      settings.packed_inflow
          ? packed_inflow_height(mdot, inflow_solid_fraction(d, in, rho_p), rho_p, in.load.V_b,
                                 width, settings.sizes)
          : std::max(4.0 * R_max,
                     mdot / (0.2 * rho_p * in.load.V_b * (width - 2.0 * R_max)) + 2.0 * R_max);
  dem::StreamInsertion st;
  st.species = *particle;
  st.sizes = settings.sizes;
  st.key = "verify"; // its sizes are verify.sizes
  st.packing = settings.packed_inflow ? dem::StreamPacking::lattice : dem::StreamPacking::random;
  const double x_in = -settings.feed_belt_length + std::max(0.3, 4.0 * R_max);
  const double clearance = settings.packed_inflow ? 0.02 * R_max : 1.1 * R_max;
  st.centre = {x_in, R_s + clearance + 0.5 * height, 0.0};
  st.half_u = {0.0, 0.5 * height, 0.0};
  st.half_v = {0.0, 0.0, 0.5 * width};
  st.mass_flow_rate = mdot;
  st.velocity = {in.load.V_b, 0.0, 0.0};
  s.streams = {st};

  constexpr double inf = std::numeric_limits<double>::infinity();
  dem::Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const auto& part : chute.parts)
    for (const auto& p : part.vertices) {
      lo = {std::min(lo.x, p[0]), std::min(lo.y, p[1]), std::min(lo.z, p[2])};
      hi = {std::max(hi.x, p[0]), std::max(hi.y, p[1]), std::max(hi.z, p[2])};
    }
  const double margin = 0.5;
  s.domain = {{lo.x - margin, lo.y - margin, lo.z - margin},
              {hi.x + margin, std::max(hi.y, st.centre.y + height) + margin, hi.z + margin}};
  if (slice) {
    s.domain.lo.z = -0.5 * *slice;
    s.domain.hi.z = 0.5 * *slice;
    s.periodic = {false, false, true};
  }
  s.end_time = end_time;
  if (!(s.gravity.y < 0.0))
    s.gravity = {0.0, -in.g, 0.0};
  return s;
}

double TimeSample::balance_residual() const {
  double accounted = delivered + in_stream + spilled + carried_back;
  for (const double m : retained)
    accounted += m;
  return mass_inserted - accounted;
}

namespace {

/// A particle whose class sticks once given: escaped (place index) or carried back.
struct Flagged {
  double mass = 0.0;
  int place = 0;        ///< an Escape, or carried_back_class
  std::size_t seen = 0; ///< the last sample it was in the domain
};
constexpr int carried_back_class = -1;

/// What one sample's stream probes saw.
struct SampleProbes {
  StreamSample lip, belt;
  FallSums fall;              ///< the falling stream tracked since the previous sample
  std::vector<double> hood_x; ///< x of moving particles touching the deflector
  std::vector<std::vector<double>> station_y; ///< per envelope station: heights in free flight
  std::vector<double> spoon_deposit;          ///< (distance + R) of particles at rest on the spoon
};

/// Least-squares slope of y(t) and its standard error.
std::pair<double, double> slope_with_error(const std::vector<double>& t,
                                           const std::vector<double>& y) {
  const std::size_t n = t.size();
  if (n < 3)
    return {slope(t, y), 0.0};
  const double b = slope(t, y);
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(n);
  const double ym = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(n);
  double sxx = 0.0, rss = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (t[k] - tm) * (t[k] - tm);
    const double r = y[k] - ym - b * (t[k] - tm);
    rss += r * r;
  }
  const double se = sxx > 0.0 ? std::sqrt(rss / static_cast<double>(n - 2) / sxx) : 0.0;
  return {b, se};
}

} // namespace

struct VerificationProbes::State {
  const design::HeadChuteDesign& d;
  const design::HeadChuteInput& in;
  geometry::MeshDistance tree;
  std::vector<std::string> part_names;
  std::size_t hood, spoon, left, right, receiving, pulley;
  std::vector<std::size_t> liners;      ///< hood, spoon, side walls, skirts
  std::vector<std::string> liner_names; ///< their part names
  double rest_speed, end_time;
  double R_s;
  ChuteEnvelope envelope;
  StreamStation lip_station, belt_station;
  double landing_distance = 0.0; ///< the design's landing point past the lip [m]
  /// The band the falling stream is tracked in, when the fall leaves one (deflector lip to the
  /// spoon's lead-in, less a margin at each end).
  std::optional<FallZone> fall_zone;
  FallTracker fall_tracker;
  std::vector<double> station_x;
  std::vector<std::pair<double, double>> station_band; ///< y range counted at each station
  std::unordered_set<dem::ParticleId> reached_hood;    ///< no longer in the first free flight
  std::unordered_map<dem::ParticleId, Flagged> flagged;
  std::array<double, escape_places> spilled_left{}; ///< mass that escaped here and left [kg]
  double carried_left = 0.0;
  std::array<Spill, escape_places> spills{};
  std::vector<TimeSample> history;
  std::vector<SampleProbes> probes; ///< one per sample, aligned with history
  std::vector<double> thickness;    ///< per liner part at the last sample
  std::vector<VerificationResult::Particle> snapshot;
  double particle_diameter = 0.0;
  double largest_particle_mass = 0.0; ///< seen so far [kg]
  // Slip of the particles touching each wall triangle (the whole assembly's numbering) over the
  // liner-loads window, for the wear indicator.
  std::vector<std::size_t> triangle_offset; ///< of each part
  std::vector<std::optional<geometry::SurfaceVelocity>> part_velocity;
  std::vector<double> slip_sum;
  std::vector<std::size_t> slip_count;
  double loads_from = 0.0;
  double section_volume = 0.0;  ///< section area x the chute width [m^3]
  double blockage_fill = 0.5;   ///< verify.blockage_fill: ore at rest over this fraction blocks
  double tolerance = 0.10;      ///< of the agreement [-]
  double particles_across = 10; ///< the resolution rule's N [-]
  double mean_diameter = 0.0;   ///< mass-weighted, of verify.sizes [m]
  /// A periodic slice: its width, and b_s / w from its mass flows to the full stream's.
  std::optional<double> slice_width;
  double flow_scale = 1.0;

  State(const design::HeadChuteDesign& d_, const design::HeadChuteInput& in_,
        const geometry::MeshAssembly& chute)
      : d(d_), in(in_), tree(chute) {
    for (const auto& p : chute.parts)
      part_names.push_back(p.part);
    hood = part_index(chute, d.deflector_part());
    spoon = part_index(chute, "spoon");
    left = part_index(chute, "side_wall_left");
    right = part_index(chute, "side_wall_right");
    receiving = part_index(chute, "receiving_belt");
    pulley = part_index(chute, "head_pulley");
    liners = {hood, spoon, left, right};
    for (const char* optional_part : {"skirt_left", "skirt_right", "back_plate"})
      for (std::size_t k = 0; k < chute.parts.size(); ++k)
        if (chute.parts[k].part == optional_part)
          liners.push_back(k);
    for (const std::size_t k : liners)
      liner_names.push_back(part_names[k]);
    std::size_t triangles = 0;
    for (const auto& p : chute.parts) {
      triangle_offset.push_back(triangles);
      triangles += p.triangles.size();
      part_velocity.push_back(p.surface_velocity);
    }
    slip_sum.assign(triangles, 0.0);
    slip_count.assign(triangles, 0);
    R_s = in.pulley.R_h + in.pulley.t_belt;
  }
};

VerificationProbes::VerificationProbes(const design::HeadChuteDesign& d,
                                       const design::HeadChuteInput& in,
                                       const geometry::MeshAssembly& chute,
                                       const geometry::HeadChuteMeshOptions& mesh,
                                       const VerifySettings& settings, double end_time)
    : state_(std::make_unique<State>(d, in, chute)) {
  State& s = *state_;
  std::vector<design::Point2> section = geometry::side_wall_outline(d, in, mesh, 0.02);
  s.slice_width = settings.slice_width;
  s.flow_scale = slice_flow_scale(settings, d);
  s.section_volume =
      std::abs(geometry::polygon_area(section)) * settings.slice_width.value_or(in.chute_width);
  s.envelope = chute_envelope(d, in, std::move(section), geometry::skirt_outline(d, in, mesh)[0].x);
  double belt_end = -std::numeric_limits<double>::infinity();
  for (const auto& p : chute.parts[s.receiving].vertices)
    belt_end = std::max(belt_end, p[0]);
  s.envelope.belt_end_x = belt_end;
  s.blockage_fill = settings.blockage_fill_fraction;
  s.tolerance = settings.agreement_tolerance;
  s.particles_across = settings.particles_across;
  s.mean_diameter = mean_diameter(settings.sizes);
  s.rest_speed = settings.rest_speed;
  s.end_time = end_time;
  s.loads_from = liner_loads_from(end_time);
  const double R_max = settings.sizes.empty() ? 0.0 : largest_radius(settings.sizes);
  // The lip station: a slab across the stream ending at the lip, along the lip's slope.
  StreamStation& lip = s.lip_station;
  lip.tx = std::cos(d.exit_angle);
  lip.ty = -std::sin(d.exit_angle);
  lip.half_length = std::max(0.075, 2.0 * R_max);
  lip.x = d.spoon.x_end - lip.half_length * lip.tx;
  lip.y = d.spoon.y_end - lip.half_length * lip.ty;
  lip.max_depth = std::max(4.0 * d.exit_thickness, 10.0 * R_max);
  lip.half_width = 0.5 * in.chute_width;
  lip.rest_speed = settings.rest_speed;
  lip.bin_width = std::max(2.0 * R_max, 0.01);
  // The slab runs 2 L up the spoon's arc, which turns the stream by 2 L / R_2 over it (11 deg on
  // example 05): read in the arc's frame, a stream following the spoon gives the lip's direction.
  lip.curvature = d.spoon.radius > 0.0 ? 1.0 / d.spoon.radius : 0.0;
  const double arc_turn = std::abs(d.spoon.psi_start - d.spoon.psi_end);
  lip.curved_length = d.spoon.radius * (arc_turn < 0.5 * pi ? std::sin(arc_turn) : 1.0);
  // The landing footprint on the receiving belt: from the lip (upstream of it the ore is still on
  // the spoon) to a diameter past where the design's stream lands on the burden's top h_rb (the
  // lip's exit state falling the lip's height c above it): t = (sqrt(v_y^2 + 2 g c) - v_y) / g,
  // x_land = x_lip + v_x t.
  StreamStation& belt = s.belt_station;
  const double v_x = d.exit_speed * std::cos(d.exit_angle),
               v_y = d.exit_speed * std::sin(d.exit_angle);
  const double clearance = std::max(0.0, d.lip_over_burden(in.receiving.surface_y));
  const double x_land =
      d.spoon.x_end + v_x * (std::sqrt(v_y * v_y + 2.0 * in.g * clearance) - v_y) / in.g;
  const double d_max = 2.0 * R_max;
  s.landing_distance = x_land - d.spoon.x_end;
  belt.half_length = 0.5 * (x_land + d_max - d.spoon.x_end);
  belt.x = d.spoon.x_end + belt.half_length;
  belt.y = in.receiving.surface_y;
  belt.max_depth = std::max(0.5, d.spoon.y_end - in.receiving.surface_y + 0.2);
  belt.half_width = 0.5 * in.chute_width;
  belt.rest_speed = settings.rest_speed;
  belt.bin_width = std::max(2.0 * R_max, 0.01);
  // The design's along-belt speed is the stream's as it lands (the fall from the lip keeps it);
  // ore already on the belt takes the belt's speed within a few tenths of a metre, and ore
  // scattered off the hood lands all along the zone, so only the footprint's falling ore counts.
  belt.arriving_only = true;
  belt.clear_height = d.receiving_burden_depth;
  // The falling stream: below the deflector's lip and above the spoon's lead-in, each by a
  // margin of two diameters (at least 0.1 m), where nothing but the stream's own ore touches it.
  const double deflector_lip_y = d.impact_plate ? d.impact_plate->lip.y : d.hood.y_end;
  const double fall_margin = std::max(0.1, 2.0 * d_max);
  const double fall_top = deflector_lip_y - fall_margin,
               fall_bottom = d.spoon_lead_in_start.y + fall_margin;
  if (fall_top - fall_bottom > 2.0 * d_max)
    s.fall_zone = FallZone{fall_top, fall_bottom, settings.rest_speed};
  // Stations in the free flight between the discharge and the hood.
  const double x0 = std::max(d.discharge.upper.launch.x, d.discharge.lower.launch.x) + 0.05;
  double x1 = d.deflector_entry().x - 0.1;
  if (const auto hit = first_crossing(d.envelopes.upper, d.hood_outline(0.02)))
    x1 = std::min(x1, *hit - 0.1);
  const int n = 6;
  if (x1 > x0)
    for (int k = 0; k < n; ++k) {
      const double x = x0 + (x1 - x0) * (k + 0.5) / n;
      const auto lo = height_at(d.envelopes.lower, x);
      const auto hi = height_at(d.envelopes.upper, x);
      if (!lo || !hi)
        continue;
      // A generous band about the predicted envelope: the DEM stream is measured, not the ore
      // that bounced off the hood or falls from its lip through the same x.
      s.station_x.push_back(x);
      s.station_band.emplace_back(*lo - 0.5, *hi + 0.5);
    }
  s.thickness.assign(s.liners.size(), 0.0);
}

VerificationProbes::~VerificationProbes() = default;

const Comparison* find_comparison(const VerificationResult& r, std::string_view prefix) {
  for (const Comparison& c : r.comparisons)
    if (std::string_view(c.quantity).substr(0, prefix.size()) == prefix)
      return &c;
  return nullptr;
}

std::optional<LandingSlowdown> landing_slowdown(const VerificationResult& r, double threshold) {
  const Comparison* landing = find_comparison(r, landing_speed_quantity);
  if (r.landing_profile.size() < 2 || landing == nullptr || !landing->predicted ||
      !landing->simulated || !(*landing->predicted > 0.0))
    return std::nullopt;
  const LandingSlowdown s{r.landing_profile.front().to, r.landing_profile.front().along,
                          *landing->simulated, *landing->predicted, r.design_landing_distance};
  if (s.near_along - s.footprint_along < threshold * s.design_along)
    return std::nullopt;
  return s;
}

double liner_loads_from(double end_time) {
  return 0.5 * end_time;
}

std::vector<double> VerificationProbes::slip_speeds() const {
  const State& s = *state_;
  std::vector<double> out;
  out.reserve(s.slip_sum.size());
  for (std::size_t part = 0; part < s.triangle_offset.size(); ++part) {
    if (s.slice_width && is_side_part(s.part_names[part]))
      continue; // not a wall of the slice's run
    const std::size_t end =
        part + 1 < s.triangle_offset.size() ? s.triangle_offset[part + 1] : s.slip_sum.size();
    for (std::size_t k = s.triangle_offset[part]; k < end; ++k)
      out.push_back(s.slip_count[k] > 0 ? s.slip_sum[k] / static_cast<double>(s.slip_count[k])
                                        : 0.0);
  }
  return out;
}

void VerificationProbes::sample(const dem::Simulation& sim) {
  State& s = *state_;
  // Parallel runs: the probes look at every rank's particles, gathered on rank 0 (collective).
  // The costly part, a tree query for each particle's nearest surface, runs on the rank that
  // owns the particle; the answers travel to rank 0 with the particles.
  const dem::Diagnostics diag = sim.diagnostics();
  const dem::ParticleStore& own = sim.particles();
  std::vector<Nearest> nearest(own.n_local);
  for (std::size_t i = 0; i < own.n_local; ++i) {
    const dem::Vec3& x = own.position[i];
    // The probes below read the surface only within 1.5 R (touching: gap < 0.1 R; the envelope
    // stations: gap > 0.5 R), so farther particles skip the exact query.
    const auto cp = s.tree.closest_within({x.x, x.y, x.z}, 1.5 * own.radius[i]);
    nearest[i] = cp ? Nearest{own.id[i],    cp->distance, cp->part,    cp->triangle,
                              cp->point[0], cp->point[1], cp->point[2]}
                    : Nearest{own.id[i], std::numeric_limits<double>::infinity(), no_part};
  }
  dem::ParticleStore gathered;
  if (const dem::parallel::Communicator* c = sim.communicator()) {
    gathered = sim.gather_particles();
    nearest = gather_nearest(*c, nearest);
    if (!sim.is_root())
      return;
  }
  const dem::ParticleStore& p = sim.communicator() != nullptr ? gathered : own;
  CHUTE_REQUIRE(nearest.size() == p.n_local, "a nearest surface for every particle");
  const std::size_t sample_index = s.history.size() + 1; // 0: never seen
  TimeSample ts;
  ts.t = sim.time();
  ts.mass_inserted = diag.mass_inserted;
  ts.mass_out = diag.mass_out;
  ts.mass_in_domain = diag.mass_in_domain;
  ts.retained.assign(s.liners.size(), 0.0);
  SampleProbes probes;
  probes.station_y.resize(s.station_x.size());
  probes.lip = measure_stream(s.lip_station, p);
  probes.belt = measure_stream(s.belt_station, p);
  if (s.fall_zone) {
    // Clear of every surface: no wall within the 1.5 R the nearest-surface query looks.
    std::vector<bool> clear(p.n_local);
    for (std::size_t i = 0; i < p.n_local; ++i)
      clear[i] = !std::isfinite(nearest[i].distance);
    probes.fall = s.fall_tracker.sample(sim.time(), *s.fall_zone, p, clear);
  }
  std::vector<double> thickness(s.liners.size(), 0.0);
  const double station_half = 0.05;
  double spilled_in = 0.0, carried_in = 0.0;
  s.snapshot.clear();
  const std::size_t snapshot_stride = p.n_local / snapshot_limit + 1;
  ts.lip_mass_flow = probes.lip.mass_flow;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const dem::Vec3& x = p.position[i];
    const dem::Vec3& v = p.velocity[i];
    const double R = p.radius[i];
    const double m = p.mass[i];
    const dem::ParticleId id = p.id[i];
    s.particle_diameter = std::max(s.particle_diameter, 2.0 * R);
    s.largest_particle_mass = std::max(s.largest_particle_mass, m);
    const Nearest& cp = nearest[i];
    CHUTE_REQUIRE(cp.id == id, "nearest surfaces in particle order");
    const double gap = cp.distance - R;
    const bool touching = gap < 0.1 * R;
    const double speed = dem::norm(v);
    if (i % snapshot_stride == 0)
      s.snapshot.push_back({x.x, x.y, R, speed});
    // Ore at rest inside the chute, as a bulk volume at a random packing of 0.6.
    if (speed < s.rest_speed && std::abs(x.z) < 0.5 * s.in.chute_width &&
        geometry::inside_polygon(s.envelope.section, {x.x, x.y}))
      ts.fill += (4.0 / 3.0) * std::numbers::pi * R * R * R / random_packing;
    if (touching && cp.part == s.hood)
      s.reached_hood.insert(id);
    // Slip at the contact point: v + w x (-R n) less the wall's surface velocity, its part along
    // the wall (n from the wall to the centre).
    if (touching && ts.t >= s.loads_from && cp.distance > 0.0 &&
        cp.part < s.triangle_offset.size()) {
      const dem::Vec3 n{(x.x - cp.px) / cp.distance, (x.y - cp.py) / cp.distance,
                        (x.z - cp.pz) / cp.distance};
      const dem::Vec3 arm{-R * n.x, -R * n.y, -R * n.z};
      dem::Vec3 slip = v + dem::cross(p.angular_velocity[i], arm);
      if (const auto& sv = s.part_velocity[cp.part]) {
        const auto w = sv->at({cp.px, cp.py, cp.pz});
        slip = {slip.x - w[0], slip.y - w[1], slip.z - w[2]};
      }
      const double vn = dem::dot(slip, n);
      const dem::Vec3 tangential{slip.x - vn * n.x, slip.y - vn * n.y, slip.z - vn * n.z};
      const std::size_t tri = s.triangle_offset[cp.part] + cp.triangle;
      s.slip_sum[tri] += dem::norm(tangential);
      ++s.slip_count[tri];
    }

    // The particle's class (docs/verification.md "Mass balance"): carried back and escaped stick
    // once given; otherwise retained on a liner part, or in the stream.
    auto flag = s.flagged.find(id);
    if (flag == s.flagged.end()) {
      // Carry-back: ore taken round under the pulley by the belt or its own adhesion.
      if (x.y < -0.5 * s.R_s && std::abs(x.x) < s.R_s + 4.0 * R && x.x < 0.5 * s.R_s)
        flag = s.flagged.emplace(id, Flagged{m, carried_back_class, 0}).first;
      else if (const Escape e = s.envelope.classify(x.x, x.y, x.z, R); e != Escape::none) {
        flag = s.flagged.emplace(id, Flagged{m, static_cast<int>(e), 0}).first;
        Spill& spill = s.spills[static_cast<std::size_t>(e)];
        if (spill.particles++ == 0)
          spill.first_time = ts.t;
        spill.mass += m;
      }
    }
    if (flag != s.flagged.end()) {
      flag->second.seen = sample_index;
      (flag->second.place == carried_back_class ? carried_in : spilled_in) += m;
      continue;
    }
    bool retained = false;
    for (std::size_t k = 0; k < s.liners.size(); ++k)
      if (touching && cp.part == s.liners[k] && speed < s.rest_speed) {
        ts.retained[k] += m;
        thickness[k] = std::max(thickness[k], cp.distance + R);
        if (s.liners[k] == s.spoon)
          probes.spoon_deposit.push_back(cp.distance + R);
        retained = true;
        break;
      }
    if (!retained)
      ts.in_stream += m;

    // The envelope stations see the first flight only: not the fall from the hood lip to the
    // spoon, which passes the same x further down.
    if (gap > 0.5 * R && !s.reached_hood.contains(id))
      for (std::size_t k = 0; k < s.station_x.size(); ++k)
        if (std::abs(x.x - s.station_x[k]) < station_half && x.y > s.station_band[k].first &&
            x.y < s.station_band[k].second)
          probes.station_y[k].push_back(x.y);
    if (touching && cp.part == s.hood && speed >= s.rest_speed)
      probes.hood_x.push_back(x.x);
  }
  // Flagged particles not in the domain any more have left it since the last sample: their mass
  // is in mass_out, and stays in their class.
  for (auto it = s.flagged.begin(); it != s.flagged.end();) {
    if (it->second.seen == sample_index) {
      ++it;
      continue;
    }
    if (it->second.place == carried_back_class)
      s.carried_left += it->second.mass;
    else
      s.spilled_left[static_cast<std::size_t>(it->second.place)] += it->second.mass;
    it = s.flagged.erase(it);
  }
  const double spilled_left = std::accumulate(s.spilled_left.begin(), s.spilled_left.end(), 0.0);
  ts.spilled = spilled_in + spilled_left;
  ts.carried_back = carried_in + s.carried_left;
  ts.delivered = ts.mass_out - spilled_left - s.carried_left;
  s.thickness = thickness;
  ts.fill = s.section_volume > 0.0 ? ts.fill / s.section_volume : 0.0;
  s.history.push_back(std::move(ts));
  s.probes.push_back(std::move(probes));
}

VerificationResult VerificationProbes::evaluate(std::optional<double> predicted_carry_back) const {
  const State& s = *state_;
  const design::HeadChuteDesign& d = s.d;
  VerificationResult r;
  // What the DEM was fed: the design throughput, or a slice's share of it.
  r.inflow_rate = s.in.load.mdot / s.flow_scale;
  r.slice_width = s.slice_width;
  r.slice_flow_scale = s.flow_scale;
  const double deg = 180.0 / pi;
  const std::size_t n_samples = s.history.size();

  // Steady state: MSER-5 and the drift check on the outflow rate and the stream probes' series
  // (steady_state.h); the window is the latest onset of them all.
  {
    std::vector<double> t_out, q_out, t_lip, lip_flow, t_lip_speed, lip_speed, belt_speed;
    for (std::size_t k = 1; k < n_samples; ++k) {
      const auto& a = s.history[k - 1];
      const auto& b = s.history[k];
      if (b.t > a.t) {
        t_out.push_back(b.t);
        q_out.push_back((b.mass_out - a.mass_out) / (b.t - a.t));
      }
    }
    for (std::size_t k = 0; k < n_samples; ++k) {
      const StreamSample& lip = s.probes[k].lip;
      t_lip.push_back(s.history[k].t);
      lip_flow.push_back(lip.mass_flow);
      if (lip.count > 0) {
        lip_speed.push_back(std::hypot(lip.momentum_x, lip.momentum_y) / lip.mass);
        t_lip_speed.push_back(s.history[k].t);
      }
    }
    std::vector<double> t_belt_speed;
    for (std::size_t k = 0; k < n_samples; ++k)
      if (const StreamSample& b = s.probes[k].belt; b.count > 0) {
        t_belt_speed.push_back(s.history[k].t);
        belt_speed.push_back(b.momentum_x / b.mass);
      }
    SteadyCriteria flow;
    flow.scale = r.inflow_rate;
    const std::vector<std::pair<std::string, SteadyWindow>> series = {
        {"outflow", detect_steady(t_out, q_out, flow)},
        {"mass flow at the lip", detect_steady(t_lip, lip_flow, flow)},
        {"speed at the lip", detect_steady(t_lip_speed, lip_speed)},
        {"speed on the receiving belt", detect_steady(t_belt_speed, belt_speed)}};
    r.steady = true;
    std::vector<std::string> not_steady;
    for (const auto& [name, w] : series) {
      if (!w.reached) {
        r.steady = false;
        not_steady.push_back(name + ": " + w.reason);
      } else
        r.steady_from = std::max(r.steady_from, w.onset);
    }
    // A steady outflow of nothing is no steady flow through the chute.
    if (r.steady && series[0].second.mean < 0.5 * r.inflow_rate) {
      r.steady = false;
      not_steady.push_back(fmt::format("outflow: {:.0f} % of the inflow over the window",
                                       100.0 * series[0].second.mean / r.inflow_rate));
    }
    const double t_end = n_samples > 0 ? s.history.back().t : s.end_time;
    if (r.steady) {
      r.window_start = r.steady_from;
      r.steady_note = fmt::format("steady from t = {:.2f} s (MSER-5 onset of the latest of the "
                                  "outflow and the stream probes); averages over {:.2f} to "
                                  "{:.2f} s",
                                  r.steady_from, r.window_start, t_end);
    } else {
      r.window_start = 0.5 * t_end;
      std::string why;
      for (const auto& w : not_steady)
        why += (why.empty() ? "" : "; ") + w;
      r.steady_note = fmt::format("steady flow NOT reached ({}); averages over the second half, "
                                  "{:.2f} to {:.2f} s, describe a flow still changing",
                                  why, r.window_start, t_end);
    }
  }
  const auto in_window = [&](std::size_t k) { return s.history[k].t >= r.window_start - 1e-12; };

  std::vector<double> t, out, carried;
  for (std::size_t k = 0; k < n_samples; ++k)
    if (in_window(k)) {
      t.push_back(s.history[k].t);
      out.push_back(s.history[k].mass_out);
      carried.push_back(s.history[k].carried_back);
    }
  r.outflow_rate = slope(t, out);
  // Blockage (docs/verification.md "Blockage"): the outflow criterion (blockage.h).
  if (const auto onset = outflow_blockage_onset(s.history, r.inflow_rate)) {
    r.blocked = true;
    r.blockage_time = *onset;
    r.blockage_cause = "outflow";
  }
  // Or the chute fills: ore at rest up to the set fraction of its volume, whatever still flows.
  for (const auto& h : s.history) {
    r.peak_fill = std::max(r.peak_fill, h.fill);
    if (h.fill >= s.blockage_fill && (!r.blockage_time || h.t < *r.blockage_time)) {
      r.blocked = true;
      r.blockage_time = h.t;
      r.blockage_cause = "fill level";
      break;
    }
  }

  // Per liner part: retained mass, thickness and growth over the window. A part is self-cleaning
  // only with nothing at rest on it at the end and no growth; growth beyond twice its standard
  // error and one particle's mass over the window is build-up.
  const double particle_mass = s.largest_particle_mass;
  std::optional<std::size_t> most;
  for (std::size_t k = 0; k < s.liners.size(); ++k) {
    PartVerdict pv;
    pv.part = s.liner_names[k];
    std::vector<double> tk, mk;
    for (std::size_t j = 0; j < n_samples; ++j)
      if (in_window(j)) {
        tk.push_back(s.history[j].t);
        mk.push_back(s.history[j].retained[k]);
      }
    pv.retained_mass = s.history.empty() ? 0.0 : s.history.back().retained[k];
    pv.thickness = s.thickness[k];
    std::tie(pv.growth_rate, pv.growth_error) = slope_with_error(tk, mk);
    if (pv.retained_mass > 0.0 && (!most || pv.retained_mass > r.parts[*most].retained_mass))
      most = k;
    const double span = tk.size() >= 2 ? tk.back() - tk.front() : 0.0;
    const bool grows = pv.growth_rate > 2.0 * pv.growth_error &&
                       pv.growth_rate * span > particle_mass && pv.growth_rate > 0.0;
    // The design's vocabulary (docs/models.md §4.8b): a layer that stays but does not grow coats
    // (its thickness is reported beside it), one that grows builds up.
    if (s.slice_width && is_side_part(pv.part))
      pv.verdict = "not in the slice"; // a periodic slice has no side walls or skirts
    else if (grows)
      pv.verdict = "builds up";
    else if (pv.retained_mass > 0.0)
      pv.verdict = "coats";
    else
      pv.verdict = "self-cleaning";
    r.parts.push_back(pv);
  }
  if (r.blocked && most) {
    r.blockage_place = r.parts[*most].part;
    r.blockage_place_mass = r.parts[*most].retained_mass;
    r.parts[*most].verdict = "blocks";
  }
  for (std::size_t e = 1; e < s.spills.size(); ++e)
    if (s.spills[e].particles > 0) {
      Spill sp = s.spills[e];
      sp.place = name_of(static_cast<Escape>(e));
      r.spills.push_back(sp);
    }
  std::sort(r.spills.begin(), r.spills.end(),
            [](const Spill& a, const Spill& b) { return a.mass > b.mass; });

  // Predictions against the simulation, averaged over the window.
  std::vector<StreamSample> lip_samples, belt_samples;
  std::vector<FallSums> fall_samples;
  std::vector<double> hood_x, spoon_deposit;
  std::vector<std::vector<double>> station_y(s.station_x.size());
  for (std::size_t k = 0; k < n_samples; ++k)
    if (in_window(k)) {
      const SampleProbes& pr = s.probes[k];
      lip_samples.push_back(pr.lip);
      fall_samples.push_back(pr.fall);
      belt_samples.push_back(pr.belt);
      hood_x.insert(hood_x.end(), pr.hood_x.begin(), pr.hood_x.end());
      for (std::size_t j = 0; j < station_y.size(); ++j)
        station_y[j].insert(station_y[j].end(), pr.station_y[j].begin(), pr.station_y[j].end());
    }
  if (n_samples > 0)
    spoon_deposit = s.probes.back().spoon_deposit;
  const std::string window_note =
      r.steady ? fmt::format("steady window from {:.2f} s", r.window_start)
               : fmt::format("NOT steady; second half from {:.2f} s", r.window_start);
  const auto add = [&](std::string q, std::string unit, std::optional<double> pred,
                       std::optional<double> sim, std::string note) {
    r.comparisons.push_back(
        {std::move(q), std::move(unit), pred, sim, std::move(note) + " (" + window_note + ")"});
  };
  // A slice's mass flows are scaled to the full stream, x b_s / w, to stand beside the design's.
  const double scale = s.flow_scale;
  const std::string per_slice =
      s.slice_width
          ? fmt::format("; the {:.3g} m slice's flow x {:.4g} (b_s / w)", *s.slice_width, scale)
          : "";
  add("mass flow through the chute", "kg/s", s.in.load.mdot,
      t.size() >= 2 ? std::optional<double>(scale * r.outflow_rate) : std::nullopt,
      "design throughput against the slope of the mass out" + per_slice);
  const std::string deflector = d.deflector_name();
  add(fmt::format("first impact on the {} (x)", deflector), "m",
      first_crossing(d.envelopes.upper, d.hood_outline(0.02)), quantile(hood_x, 0.05),
      fmt::format("upper envelope meets the {0}; simulated: 5 % of {0} contacts lie upstream",
                  deflector));
  // The slice's stream fills its width (no free flanks): the flux thickness over w, not over the
  // measured extent (which adds a particle diameter at the periodic faces).
  const auto lip = average_stream(s.lip_station, lip_samples, s.in.rho_s, s.slice_width);
  const auto belt = average_stream(s.belt_station, belt_samples, s.in.rho_s);
  const auto lip_value = [&](auto f) {
    return lip ? std::optional<double>(f(*lip)) : std::nullopt;
  };
  // The line along the slab needs particles at several places along it: read the lip's end
  // from it when the slab is at least min_lip_fit_diameters long, else the slab's mean.
  const bool lip_fit = s.mean_diameter > 0.0 &&
                       2.0 * s.lip_station.half_length >= min_lip_fit_diameters * s.mean_diameter;
  const std::string lip_read =
      lip_fit
          ? "at the lip: a line fitted along the slab"
          : fmt::format("the slab's mean (it is {:.1f} diameters long; the line fitted to the "
                        "lip's end needs {:g})",
                        2.0 * s.lip_station.half_length / s.mean_diameter, min_lip_fit_diameters);
  add("exit speed at the spoon lip", "m/s", d.exit_speed,
      lip_value([&](const StreamAverage& a) { return lip_fit ? a.end_speed : a.speed; }),
      fmt::format("mass-weighted velocity of every moving particle in the stream layer of the slab "
                  "across the stream ending at the lip, {} (slab mean {:.3g} m/s, at its end "
                  "{:.3g} m/s)",
                  lip_read, lip ? lip->speed : 0.0, lip ? lip->end_speed : 0.0));
  add("exit direction below horizontal", "deg", d.exit_angle * deg,
      lip_value(
          [&](const StreamAverage& a) { return (lip_fit ? a.end_direction : a.direction) * deg; }),
      fmt::format("direction of that velocity (slab mean {:.3g} deg, at its end {:.3g} deg)",
                  lip ? lip->direction * deg : 0.0, lip ? lip->end_direction * deg : 0.0));
  add("stream thickness at the spoon lip (from the flux)", "mm", 1e3 * d.exit_thickness,
      lip_value([](const StreamAverage& a) { return 1e3 * a.flux_thickness; }),
      s.slice_width ? "mass flux / (design stream density x mean speed x slice width)"
                    : "mass flux / (design stream density x mean speed x measured width)");
  add("stream thickness at the spoon lip (outer envelope)", "mm", 1e3 * d.exit_thickness,
      lip_value([](const StreamAverage& a) { return 1e3 * a.envelope; }),
      "depth where the slab's density profile falls below half its peak (bins of one diameter)");
  add("mass flow past the spoon lip", "kg/s", s.in.load.mdot,
      lip_value([&](const StreamAverage& a) { return scale * a.mass_flow; }),
      "sum m (v . t) / slab length over the stream layer at the lip" + per_slice);
  add(landing_speed_quantity, "m/s", d.exit_speed_along_belt,
      belt && belt->arrival_speed > 0.0 ? std::optional<double>(belt->arrival_along) : std::nullopt,
      "v_x of the ore falling onto the belt, weighted by its downward flux m (-v_y), from the lip "
      "to a diameter past the design's landing point, of the particles a radius clear of the "
      "design's burden top and moving down");
  add("build-up height on the spoon", "mm",
      d.spoon_build_up ? std::optional<double>(1e3 * d.spoon_build_up->H_b) : std::nullopt,
      1e3 * (spoon_deposit.empty() ? 0.0
                                   : *std::max_element(spoon_deposit.begin(), spoon_deposit.end())),
      "design: the §4.6 build-up loop; DEM: deposit at rest on the spoon at the end");
  add("carry-back past the head pulley", "kg/s", predicted_carry_back,
      t.size() >= 2 ? std::optional<double>(slope(t, carried)) : std::nullopt,
      "design: belt carry-back of the liner-angle study (with conveyor.belt_liner)");

  for (std::size_t k = 0; k < s.station_x.size(); ++k) {
    VerificationResult::Station st;
    st.x = s.station_x[k];
    st.sim_low = quantile(station_y[k], 0.05);
    st.sim_mean = mean(station_y[k]);
    st.sim_high = quantile(station_y[k], 0.95);
    st.lower = height_at(d.envelopes.lower, st.x);
    st.centroid = height_at(d.envelopes.centroid, st.x);
    st.upper = height_at(d.envelopes.upper, st.x);
    r.stations.push_back(st);
  }
  if (belt)
    r.landing_profile = belt->arrival_profile;
  if (s.fall_zone)
    if (const auto a = fall_acceleration(fall_samples)) {
      const auto& bu = s.in.build_up;
      r.falling_stream =
          judge_fall(*a, *s.fall_zone, s.in.g, bu ? std::optional<double>(bu->C_h) : std::nullopt,
                     bu ? std::optional<double>(bu->phi_t) : std::nullopt, s.in.rho_s);
      add("acceleration of the falling stream", "m/s^2", s.in.g, -a->a_y,
          fmt::format("sum m dv_y / sum m dt of the ore tracked from sample to sample between "
                      "y = {:.2f} and {:.2f} m (below the {}'s lip, above the spoon's lead-in), "
                      "clear of every surface, {} pairs; the design's fall is ballistic{}",
                      s.fall_zone->y_top, s.fall_zone->y_bottom, deflector, a->pairs,
                      s.in.drag.model == design::DragModel::none
                          ? ""
                          : " with air drag, which the DEM has none of"));
    }
  r.design_landing_distance = s.landing_distance;
  // The agreement (docs/verification.md "Agreement"): the five predictions a designer signs
  // off, each as a percentage of its own scale, judged only over the steady window.
  r.particles_across_lip = s.mean_diameter > 0.0 ? d.exit_thickness / s.mean_diameter : 0.0;
  {
    std::vector<AgreementInput> judged;
    const auto simulated = [&](std::size_t k) { return r.comparisons[k].simulated; };
    const auto find = [&](const std::string& prefix) {
      for (std::size_t k = 0; k < r.comparisons.size(); ++k)
        if (r.comparisons[k].quantity.rfind(prefix, 0) == 0)
          return k;
      throw InternalError("verify: no comparison '" + prefix + "'");
    };
    judged.push_back({"exit speed", "m/s", d.exit_speed, simulated(find("exit speed")),
                      std::nullopt, "of the design's exit speed", ""});
    // A direction error dtheta turns the velocity by v sin(dtheta) ~ v dtheta sideways: as a
    // share of the speed it is 100 dtheta [rad] %, so one radian is the scale.
    judged.push_back({"exit direction", "deg", d.exit_angle * deg,
                      simulated(find("exit direction")), deg,
                      "100 x the angle error in radians (the velocity's sideways error over its "
                      "magnitude)",
                      ""});
    std::string thickness_unresolved;
    if (r.particles_across_lip < s.particles_across)
      thickness_unresolved = fmt::format(
          "{:.2g} particles across the design's {:.1f} mm at the lip, fewer than the {:g} the "
          "resolution rule asks for",
          r.particles_across_lip, 1e3 * d.exit_thickness, s.particles_across);
    const auto dem_thickness = simulated(find("stream thickness at the spoon lip (from the flux)"));
    if (dem_thickness && s.mean_diameter > 0.0)
      r.dem_particles_across_lip = 1e-3 * *dem_thickness / s.mean_diameter;
    judged.push_back({"thickness at the lip", "mm", 1e3 * d.exit_thickness, dem_thickness,
                      std::nullopt, "of the design's thickness (the DEM's from its mass flux)",
                      thickness_unresolved});
    judged.push_back({"landing speed", "m/s", d.exit_speed_along_belt,
                      simulated(find(landing_speed_quantity)), std::nullopt,
                      "of the design's speed along the receiving belt", ""});
    // The impact point as a share of the free flight's horizontal reach from the discharge.
    const std::size_t impact = find("first impact");
    const std::optional<double> impact_x = r.comparisons[impact].predicted;
    const double reach = impact_x ? *impact_x - d.discharge.upper.launch.x : 0.0;
    judged.push_back({"impact point", "m", impact_x, simulated(impact),
                      reach > 0.0 ? std::optional<double>(reach) : std::nullopt,
                      fmt::format("of the free flight's horizontal reach from the discharge, "
                                  "{:.2f} m",
                                  reach),
                      ""});
    r.agreement = judge_agreement(judged, r.steady, "", s.tolerance);
  }
  r.history = s.history;
  r.snapshot = s.snapshot;
  return r;
}

} // namespace chute::verification
