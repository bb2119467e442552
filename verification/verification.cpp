#include "verification/verification.h"

#include "core/errors.h"
#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "geometry/mesh.h"
#include "geometry/mesh_query.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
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
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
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

dem::SimulationSetup verification_setup(const dem::SimulationSetup& dem, const VerifySettings& v,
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
  const auto particle = find_species(v.species);
  if (!particle || species[*particle].is_wall)
    throw InputError("verify.species",
                     fmt::format("= '{}' is not a particle species of dem.species", v.species));
  s.meshes.clear();
  for (const auto& part : chute.parts) {
    const auto sp = find_species(part.liner);
    if (!sp || !species[*sp].is_wall)
      throw InputError("dem.species",
                       fmt::format("has no wall material named '{}' (the liner of the chute part "
                                   "'{}'); add it with wall: true",
                                   part.liner, part.part));
    s.meshes.emplace_back(part, *sp);
  }
  s.packs.clear();
  s.planes.clear();

  // The inflow: ore loaded onto the feed belt a little behind the pulley, moving with the belt,
  // through a vertical rectangle across the burden width. Its height keeps the inserted volume
  // fraction at 0.2 (the burden settles onto the belt in the first few tenths of a metre).
  const double R_max = largest_radius(v.sizes);
  const double R_s = in.pulley.R_h + in.pulley.t_belt;
  const double rho_p = species[*particle].density;
  const double width = std::min(d.discharge.burden.b_w, in.chute_width - 4.0 * R_max);
  if (!(width > 4.0 * R_max))
    throw InputError("verify.sizes",
                     fmt::format("particles of {:.0f} mm are too large for a {:.0f} mm wide "
                                 "burden",
                                 2e3 * R_max, 1e3 * d.discharge.burden.b_w));
  const double height =
      std::max(4.0 * R_max,
               in.load.mdot / (0.2 * rho_p * in.load.V_b * (width - 2.0 * R_max)) + 2.0 * R_max);
  dem::StreamInsertion st;
  st.species = *particle;
  st.sizes = v.sizes;
  st.key = "verify"; // its sizes are verify.sizes
  const double x_in = -v.feed_belt_length + std::max(0.3, 4.0 * R_max);
  st.centre = {x_in, R_s + 1.1 * R_max + 0.5 * height, 0.0};
  st.half_u = {0.0, 0.5 * height, 0.0};
  st.half_v = {0.0, 0.0, 0.5 * width};
  st.mass_flow_rate = in.load.mdot;
  st.velocity = {in.load.V_b, 0.0, 0.0};
  s.streams = {st};

  dem::Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (const auto& part : chute.parts)
    for (const auto& p : part.vertices) {
      lo = {std::min(lo.x, p[0]), std::min(lo.y, p[1]), std::min(lo.z, p[2])};
      hi = {std::max(hi.x, p[0]), std::max(hi.y, p[1]), std::max(hi.z, p[2])};
    }
  const double margin = 0.5;
  s.domain = {{lo.x - margin, lo.y - margin, lo.z - margin},
              {hi.x + margin, std::max(hi.y, st.centre.y + height) + margin, hi.z + margin}};
  s.end_time = end_time;
  if (!(s.gravity.y < 0.0))
    s.gravity = {0.0, -in.g, 0.0};
  return s;
}

struct VerificationProbes::State {
  const design::HeadChuteDesign& d;
  const design::HeadChuteInput& in;
  geometry::MeshDistance tree;
  std::vector<std::string> part_names;
  std::size_t hood, spoon, left, right, receiving, pulley;
  std::vector<std::size_t> liners; ///< hood, spoon, side walls
  double rest_speed, steady_from, end_time;
  double R_s;
  // Accumulated over the steady period.
  std::vector<double> station_x;
  std::vector<std::pair<double, double>> station_band; ///< y range counted at each station
  std::vector<std::vector<double>> station_y;
  std::vector<double> lip_speed, lip_angle, lip_thickness, belt_speed, hood_contact_x;
  std::unordered_set<dem::ParticleId> carried_back;
  std::unordered_set<dem::ParticleId> reached_hood; ///< no longer in the first free flight
  double carried_back_mass = 0.0;
  std::vector<TimeSample> history;
  std::vector<double> thickness; ///< per liner part at the last sample
  std::vector<std::pair<double, double>> snapshot;
  double particle_diameter = 0.0;
  std::vector<design::Point2> section; ///< the chute's vertical section, for the fill level
  double section_volume = 0.0;         ///< its area x the chute width [m^3]
  double blockage_fill = 0.5;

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
    R_s = in.pulley.R_h + in.pulley.t_belt;
  }
};

VerificationProbes::VerificationProbes(const design::HeadChuteDesign& d,
                                       const design::HeadChuteInput& in,
                                       const geometry::MeshAssembly& chute, double rest_speed,
                                       double steady_from, double end_time,
                                       std::vector<design::Point2> section, double blockage_fill)
    : state_(std::make_unique<State>(d, in, chute)) {
  State& s = *state_;
  s.section_volume = std::abs(geometry::polygon_area(section)) * in.chute_width;
  s.section = std::move(section);
  s.blockage_fill = blockage_fill;
  s.rest_speed = rest_speed;
  s.steady_from = steady_from;
  s.end_time = end_time;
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
  s.station_y.resize(s.station_x.size());
  s.thickness.assign(s.liners.size(), 0.0);
}

VerificationProbes::~VerificationProbes() = default;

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
    nearest[i] = cp ? Nearest{own.id[i], cp->distance, cp->part}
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
  const double t = sim.time();
  const bool steady = t >= s.steady_from;
  TimeSample ts;
  ts.t = t;
  ts.mass_inserted = diag.mass_inserted;
  ts.mass_out = diag.mass_out;
  ts.mass_in_domain = diag.mass_in_domain;
  ts.retained.assign(s.liners.size(), 0.0);
  std::vector<double> thickness(s.liners.size(), 0.0);
  const double station_half = 0.05;
  s.snapshot.clear();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const dem::Vec3& x = p.position[i];
    const dem::Vec3& v = p.velocity[i];
    const double R = p.radius[i];
    s.particle_diameter = std::max(s.particle_diameter, 2.0 * R);
    const Nearest& cp = nearest[i];
    CHUTE_REQUIRE(cp.id == p.id[i], "nearest surfaces in particle order");
    const double gap = cp.distance - R;
    const bool touching = gap < 0.1 * R;
    const double speed = dem::norm(v);
    if (i % 3 == 0)
      s.snapshot.emplace_back(x.x, x.y);
    // Carry-back: ore taken round under the pulley by the belt or its own adhesion.
    if (x.y < -0.5 * s.R_s && std::abs(x.x) < s.R_s + 4.0 * R && x.x < 0.5 * s.R_s &&
        s.carried_back.insert(p.id[i]).second)
      s.carried_back_mass += p.mass[i];
    // Ore at rest inside the chute, as a bulk volume at a random packing of 0.6.
    if (speed < s.rest_speed && std::abs(x.z) < 0.5 * s.in.chute_width &&
        geometry::inside_polygon(s.section, {x.x, x.y}))
      ts.fill += (4.0 / 3.0) * std::numbers::pi * R * R * R / random_packing;
    for (std::size_t k = 0; k < s.liners.size(); ++k)
      if (touching && cp.part == s.liners[k] && speed < s.rest_speed) {
        ts.retained[k] += p.mass[i];
        thickness[k] = std::max(thickness[k], cp.distance + R);
      }
    if (touching && cp.part == s.hood)
      s.reached_hood.insert(p.id[i]);
    if (!steady)
      continue;
    // The envelope stations see the first flight only: not the fall from the hood lip to the
    // spoon, which passes the same x further down.
    if (gap > 0.5 * R && !s.reached_hood.contains(p.id[i]))
      for (std::size_t k = 0; k < s.station_x.size(); ++k)
        if (std::abs(x.x - s.station_x[k]) < station_half && x.y > s.station_band[k].first &&
            x.y < s.station_band[k].second)
          s.station_y[k].push_back(x.y);
    // Lip particles on the stream side of the spoon (the mesh is two-sided for the DEM: ore piled
    // on the belt under the lip touches its back).
    if (touching && cp.part == s.spoon &&
        std::hypot(x.x - s.d.spoon.x_end, x.y - s.d.spoon.y_end) < 0.3 && speed >= s.rest_speed &&
        s.tree.signed_distance({x.x, x.y, x.z}) > 0.0) {
      s.lip_speed.push_back(speed);
      s.lip_angle.push_back(std::atan2(-v.y, v.x));
      s.lip_thickness.push_back(cp.distance + R);
    }
    if (touching && cp.part == s.receiving && x.x > s.d.spoon.x_end - 0.3 &&
        x.x < s.d.spoon.x_end + 1.0)
      s.belt_speed.push_back(v.x);
    if (touching && cp.part == s.hood && speed >= s.rest_speed)
      s.hood_contact_x.push_back(x.x);
  }
  s.thickness = thickness;
  ts.fill = s.section_volume > 0.0 ? ts.fill / s.section_volume : 0.0;
  s.history.push_back(std::move(ts));
}

VerificationResult VerificationProbes::evaluate(std::optional<double> predicted_carry_back) const {
  const State& s = *state_;
  const design::HeadChuteDesign& d = s.d;
  VerificationResult r;
  r.inflow_rate = s.in.load.mdot;
  const double deg = 180.0 / pi;

  // Outflow over the second half of the run.
  std::vector<double> t, out, held;
  for (const auto& h : s.history)
    if (h.t >= 0.5 * s.end_time) {
      t.push_back(h.t);
      out.push_back(h.mass_out);
      held.push_back(h.mass_in_domain);
    }
  r.outflow_rate = slope(t, out);
  // Blockage: the outflow stays below half the inflow while the hold-up grows, from some time to
  // the end, once the first ore has left (or after 3 s without any).
  const double window = 0.5;
  bool any_out = false;
  for (std::size_t k = 0; k < s.history.size(); ++k) {
    const auto& h = s.history[k];
    any_out = any_out || h.mass_out > 0.0;
    if (!(any_out || h.t > 3.0) || h.t + window > s.end_time + 1e-9)
      continue;
    bool holds = true;
    for (std::size_t m = k; m < s.history.size() && holds; ++m) {
      std::size_t e = m;
      while (e + 1 < s.history.size() && s.history[e].t < s.history[m].t + window)
        ++e;
      if (s.history[e].t < s.history[m].t + window - 1e-9)
        break;
      const double dt = s.history[e].t - s.history[m].t;
      const double q_out = (s.history[e].mass_out - s.history[m].mass_out) / dt;
      const double grow = s.history[e].mass_in_domain - s.history[m].mass_in_domain;
      holds = q_out < 0.5 * r.inflow_rate && grow > 0.25 * r.inflow_rate * dt;
    }
    if (holds) {
      r.blocked = true;
      r.blockage_time = h.t;
      r.blockage_cause = "outflow";
      break;
    }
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

  // Per liner part: retained mass, thickness and growth over the second half.
  const std::vector<std::string> names = {d.deflector_part(), "spoon", "side_wall_left",
                                          "side_wall_right"};
  std::size_t most = 0;
  for (std::size_t k = 0; k < s.liners.size(); ++k) {
    PartVerdict pv;
    pv.part = names[k];
    std::vector<double> tk, mk;
    for (const auto& h : s.history)
      if (h.t >= 0.5 * s.end_time) {
        tk.push_back(h.t);
        mk.push_back(h.retained[k]);
      }
    pv.retained_mass = s.history.empty() ? 0.0 : s.history.back().retained[k];
    pv.thickness = s.thickness[k];
    pv.growth_rate = slope(tk, mk);
    if (!s.history.empty() && s.history.back().retained[k] > s.history.back().retained[most])
      most = k;
    // The design's vocabulary (docs/models.md §4.8b): a layer that stays but does not grow coats
    // (its thickness is reported beside it), one that grows builds up.
    if (pv.retained_mass <= 0.0)
      pv.verdict = "self-cleaning";
    else if (pv.growth_rate > 0.01 * r.inflow_rate)
      pv.verdict = "builds up";
    else
      pv.verdict = "coats";
    r.parts.push_back(pv);
  }
  if (r.blocked) {
    r.blockage_place = names[most];
    r.parts[most].verdict = "blocks";
  }

  // Predictions against the simulation.
  const auto add = [&](std::string q, std::string unit, std::optional<double> pred,
                       std::optional<double> sim, std::string note) {
    r.comparisons.push_back({std::move(q), std::move(unit), pred, sim, std::move(note)});
  };
  add("mass flow through the chute", "kg/s", r.inflow_rate,
      t.size() >= 2 ? std::optional<double>(r.outflow_rate) : std::nullopt,
      "design throughput against the outflow over the second half");
  const std::string deflector = d.deflector_name();
  add(fmt::format("first impact on the {} (x)", deflector), "m",
      first_crossing(d.envelopes.upper, d.hood_outline(0.02)), quantile(s.hood_contact_x, 0.05),
      fmt::format("upper envelope meets the {0}; simulated: 5 % of {0} contacts lie upstream",
                  deflector));
  const auto lip_speed = mean(s.lip_speed);
  add("exit speed at the spoon lip", "m/s", d.exit_speed, lip_speed,
      "moving particles on the spoon within 0.3 m of the lip");
  const auto lip_angle = mean(s.lip_angle);
  add("exit direction below horizontal", "deg", d.exit_angle * deg,
      lip_angle ? std::optional<double>(*lip_angle * deg) : std::nullopt, "same particles");
  const auto lip_t = quantile(s.lip_thickness, 0.95);
  add("stream thickness at the spoon lip", "mm", 1e3 * d.exit_thickness,
      lip_t ? std::optional<double>(1e3 * *lip_t) : std::nullopt,
      "95 % of the lip particles lie within it (one particle layer at least)");
  add("speed along the receiving belt at landing", "m/s", d.exit_speed_along_belt,
      mean(s.belt_speed), "particles on the belt from 0.3 m before to 1 m after the lip");
  add("build-up height on the spoon", "mm",
      d.spoon_build_up ? std::optional<double>(1e3 * d.spoon_build_up->H_b) : std::nullopt,
      1e3 * s.thickness[1], "design: the §4.6 build-up loop; DEM: deposit at rest on the spoon");
  add("carry-back past the head pulley", "kg/s", predicted_carry_back,
      s.carried_back_mass / std::max(s.end_time, 1e-9),
      "design: belt carry-back of the liner-angle study (with conveyor.belt_liner)");

  for (std::size_t k = 0; k < s.station_x.size(); ++k) {
    VerificationResult::Station st;
    st.x = s.station_x[k];
    st.sim_low = quantile(s.station_y[k], 0.05);
    st.sim_mean = mean(s.station_y[k]);
    st.sim_high = quantile(s.station_y[k], 0.95);
    st.lower = height_at(d.envelopes.lower, st.x);
    st.centroid = height_at(d.envelopes.centroid, st.x);
    st.upper = height_at(d.envelopes.upper, st.x);
    r.stations.push_back(st);
  }
  r.history = s.history;
  r.snapshot = s.snapshot;
  return r;
}

} // namespace chute::verification
