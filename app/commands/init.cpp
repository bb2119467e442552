// `chute init KIND [-o FILE]`: a commented starting case for one command that runs as written.
// The ores and liners come from the shared example library (examples/library, installed as
// share/chute/library) through includes, so the case stays short and the data stay in one place.

#include "app/commands/commands.h"
#include "core/errors.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <system_error>

namespace chute::app {
namespace {

namespace fs = std::filesystem;

bool is_library(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "ores" / "lcid.yaml", ec) &&
         fs::is_regular_file(dir / "liners.yaml", ec);
}

/// The example library: --library, else $CHUTE_LIBRARY, else share/chute/library beside the
/// installed executable, else the source tree this binary was built from.
fs::path find_library(const std::string& given) {
  if (!given.empty()) {
    if (!is_library(given))
      throw InputError("--library", fmt::format("--library {} holds no example library (expected "
                                                "ores/lcid.yaml and liners.yaml in it)",
                                                given));
    return given;
  }
  if (const char* env = std::getenv("CHUTE_LIBRARY"); env != nullptr && *env != '\0') {
    if (!is_library(env))
      throw InputError("--library", fmt::format("CHUTE_LIBRARY={} holds no example library "
                                                "(expected ores/lcid.yaml and liners.yaml)",
                                                env));
    return env;
  }
  std::vector<fs::path> tried;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    tried.push_back(self.parent_path().parent_path() / "share" / "chute" / "library");
  tried.push_back(fs::path(CHUTE_SOURCE_DIR) / "examples" / "library");
  std::string list;
  for (const auto& dir : tried) {
    if (is_library(dir))
      return dir;
    list += (list.empty() ? "" : ", ") + dir.string();
  }
  throw InputError("--library", fmt::format("the example library of ores and liners is not where "
                                            "chute looks ({}); give it with --library DIR or "
                                            "CHUTE_LIBRARY=DIR",
                                            list));
}

/// The library as the written case must name it: relative to the case's folder when they share
/// a root, else absolute.
std::string library_reference(const fs::path& library, const fs::path& case_folder) {
  std::error_code ec;
  const fs::path lib = fs::weakly_canonical(library, ec);
  const fs::path folder = fs::weakly_canonical(case_folder.empty() ? "." : case_folder, ec);
  // Sharing only the root (/tmp/case.yaml and /usr/local/share/...), a relative path would climb
  // to / and back down: absolute then, which survives moving the case.
  const bool share_a_folder = std::distance(lib.begin(), lib.end()) > 1 &&
                              std::distance(folder.begin(), folder.end()) > 1 &&
                              *std::next(lib.begin()) == *std::next(folder.begin());
  const fs::path relative = lib.lexically_relative(folder);
  return relative.empty() || !share_a_folder ? lib.generic_string() : relative.generic_string();
}

const char* const illustrative =
    R"(# ILLUSTRATIVE DATA - NOT MEASUREMENTS: the ores and liners come from chute's example library
# (examples/library). Replace them with your own laboratory data before you rely on a result.
# Every dimensional value carries its unit (docs/units.md); the keys are in docs/case-file.md.
)";

std::string header(const std::string& kind, const std::string& what, const std::string& run) {
  return fmt::format(R"(# A starting case for `chute {0}`, written by `chute init {0}`:
# {1}.
#
# Run:  {2}
{3})",
                     kind, what, run, illustrative);
}

const char* const my_ore = R"(ores:                               # one item per ore
# Your ore, written out in full (illustrative values: LCID at 8 % and 10 % moisture, shortened).
- name: my_ore                      # the name reports and the design section use
  description: channel iron deposit fines, clay-bearing  # free text
  data_source: illustrative         # where the data came from (laboratory, report number)
  particle_density: 4.00 t/m^3      # solid density; gives the voidage 1 - rho_bulk/rho_particle
  d50: 2.5 mm                       # median particle size (the granular floor of a layer)
  samples:                          # one item per moisture content
  - moisture_content: 8 %           # wet basis
    bulk_density: 2.13 t/m^3        # of this sample as tested (or once for the whole ore)
    shear_tests:                    # Jenike direct shear: one item per consolidation level
    - pre_shear: [1.99 kPa, 1.84 kPa]   # [normal, shear] stress at pre-shear
      shear_points:                     # [normal, shear] at failure, each normal below pre-shear
      - [0.403 kPa, 0.840 kPa]
      - [0.793 kPa, 1.11 kPa]
      - [1.18 kPa, 1.42 kPa]
      - [1.58 kPa, 1.65 kPa]
    - pre_shear: [4.93 kPa, 3.99 kPa]
      shear_points: [[0.979 kPa, 1.67 kPa], [1.96 kPa, 2.36 kPa], [2.98 kPa, 3.00 kPa],
                     [3.96 kPa, 3.61 kPa]]
    - pre_shear: [10.1 kPa, 7.22 kPa]
      shear_points: [[2.01 kPa, 2.87 kPa], [4.03 kPa, 4.10 kPa], [6.06 kPa, 5.41 kPa],
                     [8.10 kPa, 6.38 kPa]]
    inter_particle_adhesion:        # pull-off (tensile) test between ore and ore
      stress: 0.668 kPa             # tensile stress at rupture, sigma_IPA
      consolidation: 5.0 kPa        # sigma_1c the sample was consolidated at
      separation: 1.29 mm           # separation at rupture (with the height: an energy density)
      sample_height: 25 mm          # height of the sample
    wall_tests:                     # the ore on each liner, keyed by the liner's name (liners:)
      ceramic:                      # a liner's name from liners
        tests:                      # Jenike wall tests: one item per consolidation level
        - consolidation: 5.0 kPa    # sigma_1c of the sample before shearing on the wall
          shear_points: [[0.997 kPa, 0.804 kPa], [2.00 kPa, 1.29 kPa], [3.53 kPa, 1.96 kPa],
                         [5.00 kPa, 2.69 kPa]]  # [normal, shear] wall stresses
        - consolidation: 10.0 kPa
          shear_points: [[2.01 kPa, 1.30 kPa], [3.99 kPa, 2.22 kPa], [6.97 kPa, 3.73 kPa],
                         [10.0 kPa, 5.02 kPa]]
        tensile_adhesion:           # pull-off test of the ore from the liner (sigma_WA)
          stress: 0.431 kPa
          consolidation: 5.0 kPa
          separation: 0.617 mm
          sample_height: 20 mm
      belt_rubber:                  # a wall locus given directly instead of tests
        wall_friction_angle: 33.8 deg   # phi_w
        wall_adhesion: 0.27 kPa         # tau_wa, the wall locus's intercept
  - moisture_content: 10 %
    bulk_density: 2.16 t/m^3
    shear_tests:
    - pre_shear: [2.01 kPa, 2.06 kPa]
      shear_points: [[0.405 kPa, 0.984 kPa], [0.807 kPa, 1.29 kPa], [1.21 kPa, 1.55 kPa],
                     [1.63 kPa, 1.84 kPa]]
    - pre_shear: [5.01 kPa, 4.42 kPa]
      shear_points: [[1.00 kPa, 1.88 kPa], [1.99 kPa, 2.65 kPa], [3.01 kPa, 3.32 kPa],
                     [3.96 kPa, 3.97 kPa]]
    - pre_shear: [10.1 kPa, 7.67 kPa]
      shear_points: [[2.00 kPa, 3.27 kPa], [4.04 kPa, 4.55 kPa], [6.03 kPa, 5.84 kPa],
                     [8.02 kPa, 6.80 kPa]]
    inter_particle_adhesion: {stress: 0.846 kPa, consolidation: 5.0 kPa, separation: 1.21 mm, sample_height: 25 mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points: [[1.00 kPa, 0.938 kPa], [2.01 kPa, 1.43 kPa], [3.49 kPa, 2.05 kPa],
                         [5.00 kPa, 2.83 kPa]]
        - consolidation: 10.0 kPa
          shear_points: [[2.00 kPa, 1.42 kPa], [4.00 kPa, 2.37 kPa], [6.98 kPa, 3.75 kPa],
                         [10.0 kPa, 5.25 kPa]]
        tensile_adhesion: {stress: 0.561 kPa, consolidation: 5.0 kPa, separation: 0.604 mm, sample_height: 20 mm}
      belt_rubber: {wall_friction_angle: 34.6 deg, wall_adhesion: 0.39 kPa}
# A library ore to compare yours with: {include: FILE} stands for the ore mapping in FILE, the path
# relative to this file (docs/case-file.md, "Including other files"). Delete the line if unwanted.
- {include: @LIB@/ores/ucid.yaml}
)";

const char* const library_ore = R"(ores:                         # one item per ore
# The ore: {include: FILE} stands for the ore mapping in FILE, the path relative to this file
# (docs/case-file.md, "Including other files"). LCID: clay-bearing channel iron deposit fines with
# shear, wall, pull-off and residual-mass tests at 8 %, 10 % and 12 % moisture. Add your own ore
# as another item (`chute init material` writes one out in full with every key explained).
- {include: @LIB@/ores/lcid.yaml}
)";

const char* const liners =
    R"(# The liners the ore was tested on (ceramic at its installed 70 deg, uhmwpe, steel_400, and
# belt_rubber, the belt's top cover). Each item: name (what wall_tests refer to), description,
# roughness_ra (length, R_a), optionally installed_angle (angle the liner is laid at, 0-90 deg)
# and thickness (the liner plate, 0-300 mm; the drawing shows it behind the wear face).
liners: {include: @LIB@/liners.yaml}
)";

const char* const liner_angle =
    R"(# The liner study (chute liner-angle; docs/models.md §2): a stream striking the liners.
liner_angle:
  impact_velocity: 6.0 m/s    # speed of the (vertical) stream striking the liners
  installed_angle: 60 deg     # angle every liner is laid at (a liner's own installed_angle wins)
  agglomerate_size: 6 mm      # raises the granular floor: t_min = max(d50, agglomerate size)
  # stream_density: 2.1 t/m^3      # rho_s; default each sample's bulk density
  # stream_thickness: 80 mm        # h; default from the conveyor's throughput and belt width
  # reference_thickness: 6 mm      # t_ref of the static shedding angle; default t_min
)";

const char* const conveyor =
    R"(# The feed conveyor at its head pulley: discharge, carry-back and the adhesion-delayed discharge.
conveyor:
  belt_liner: belt_rubber     # the liner standing for the belt cover (its wall_tests: ore on belt)
  belt_speed: 4.5 m/s         # V_b
  pulley_diameter: 1250 mm    # head pulley, 2 R_h
  belt_thickness: 22 mm       # R_s = R_h + thickness
  belt_width: 1600 mm         # B; burden width b_w = 0.9 B - 0.05 m (CEMA)
  inclination: 0 deg          # of the belt at the head pulley (+ inclined up)
  wrap_end: 180 deg           # end of the wrap from top dead centre
  throughput: 4000 t/h        # mass flow; burden height and the stream's thickness
  # CEMA three-roll trough: centre roll length, idler trough angle, burden surcharge angle.
  trough: {centre_roll: 600 mm, trough_angle: 35 deg, surcharge_angle: 20 deg}
  cleaning: {system: primary} # none, primary or primary_secondary (primary removes 60 %)
)";

const char* const receiving_and_design =
    R"(# The receiving belt the chute delivers onto (positions from the head-pulley centre, x forward).
receiving_belt:
  speed: 4.5 m/s              # V_b2, running forward (+x)
  elevation: -5.0 m           # its carrying surface relative to the pulley centre (below: -)
  loading_zone: [0.5 m, 4.5 m]  # where the spoon lip may be, forward of the pulley centre
  lip_clearance: 100 mm       # spoon lip above the burden it lays on this belt
# The head chute (chute design; docs/models.md §4): a hood catches the stream, a spoon turns it onto
# the receiving belt; the search finds radii and angles that keep both self-cleaning.
design:
  ore: LCID                   # which ore (needed when the case has several)
  # moisture_content: 12 %    # which sample; default the wettest (the stickiest case)
  liner: ceramic              # the chute liner, one of liners
  chute_width: 1.6 m          # between the side walls
  limits:                     # the search's landing and free-fall limits
    belt_speed_ratio: [0.9, 1.2]  # along-belt exit speed over the receiving belt speed [-]
  # impact_plate: {}          # a flat impact plate instead of the curved hood
  # hood_radius: [0.8 m, 8 m]       # search ranges; see docs/case-file.md for the rest
  # spoon_radius: [0.8 m, 5 m]
)";

const char* const verify_dem =
    R"(# DEM verification (chute verify; docs/verification.md): illustrative, uncalibrated DEM
# properties. The particles are coarse-grained (80 mm for an ore of 2.5 mm d50) so that 4000 t/h is
# a few thousand spheres. The verification sets the domain, walls, insertion and end time itself.
dem:
  contact: {normal: hertz, cohesion: sjkr, rolling: epsd2}  # Hertz-Mindlin, SJKR cohesion, EPSD2
  species:                    # materials: the ore's particles, and the chute liner and belt cover
  - {name: LCID, youngs_modulus: 100 MPa, poisson_ratio: 0.3 -, density: 3500 kg/m^3}
  - {name: ceramic, wall: true, youngs_modulus: 1000 MPa, poisson_ratio: 0.25 -}
  - {name: belt_rubber, wall: true, youngs_modulus: 100 MPa, poisson_ratio: 0.45 -}
  interactions:               # each pair that touches: restitution, friction, rolling friction
  # (fractions) and the cohesion energy density (stress; Omega_CED, Omega_AED on walls)
  - {between: [LCID, LCID], restitution: 0.3 -, friction: 0.6 -, rolling_friction: 0.3 -,
     cohesion_energy_density: 20 kJ/m^3}  # Omega_CED, between particles
  - {between: [LCID, ceramic], restitution: 0.3 -, friction: 0.45 -, rolling_friction: 0.3 -,
     cohesion_energy_density: 20 kJ/m^3}
  - {between: [LCID, belt_rubber], restitution: 0.3 -, friction: 0.8 -, rolling_friction: 0.3 -,
     cohesion_energy_density: 20 kJ/m^3}
  output: {vtk_interval: 50 ms}  # time between particle snapshots (VTK)
verify:                       # the verification's DEM stream
  species: LCID               # the particle species of dem.species the stream is made of
  sizes: [{diameter: 80 mm, mass_fraction: 100 %}]  # DEM particle sizes
  end_time: 4 s               # simulated time
  quick_end_time: 1.5 s       # with --quick: a first look
)";

const char* const simulate_case =
    R"(# A pure DEM case (no ore, no liners): a cohesive stream of spheres falls onto a liner plate
# inclined at 60 deg; what stays on the plate at the end is the material it retains. Illustrative,
# uncalibrated parameters. x forward, y up, z across; vectors carry a unit on each value.
case:
  name: DEM stream on a sticky liner   # free text, echoed in the reports
  description: cohesive spheres on a 60 deg plate (SJKR adhesion, illustrative)  # free text
dem:                          # the DEM run (docs/dem/)
  end_time: 0.3 s             # simulated time
  seed: 6                     # random seed of the insertion
  skin: 3 mm                  # Verlet skin: a particle at 5 m/s crosses it in 5 steps or more
  gravity: [0 m/s^2, -9.81 m/s^2, 0 m/s^2]  # acceleration vector
  domain:                     # particles leaving it are removed (counted as mass out)
    min: [-0.1 m, -0.55 m, -0.06 m]   # lowest corner
    max: [0.3 m, 0.35 m, 0.06 m]      # highest corner
  contact:                    # the contact law
    normal: hertz             # hertz or eepa
    cohesion: sjkr            # none, sjkr, sjkr2, easo, sjkr+easo, dmt or sjkr+dmt
    rolling: epsd2            # none, cdt or epsd2
  species:                    # particle materials, and walls (wall: true)
  - name: ore
    youngs_modulus: 5 MPa     # reduced stiffness (a larger time step); stress
    poisson_ratio: 0.3 -      # fraction
    density: 4000 kg/m^3      # of the particles
  - name: liner
    wall: true                # a wall material (liner or belt), no particles
    youngs_modulus: 200 MPa
    poisson_ratio: 0.3 -
  interactions:               # every pair that can touch
  - between: [ore, ore]       # the two species of the pair
    restitution: 0.3 -        # coefficient of restitution
    friction: 0.6 -           # sliding friction coefficient
    rolling_friction: 0.3 -   # EPSD2 rolling friction coefficient
    cohesion_energy_density: 50 kJ/m^3   # Omega_CED between particles
  - between: [ore, liner]
    restitution: 0.3 -
    friction: 0.5 -
    rolling_friction: 0.3 -
    cohesion_energy_density: 250 kJ/m^3  # Omega_AED, particle to wall
  streams:                    # particles entering through a rectangle
  - species: ore
    sizes:                    # radius or diameter, with the mass fraction of each
    - {radius: 5 mm, mass_fraction: 50 %}
    - {radius: 6 mm, mass_fraction: 50 %}
    centre: [-0.05 m, 0.2 m, 0 m]      # centre of the rectangle
    half_u: [0.02 m, 0 m, 0 m]         # half its span along u
    half_v: [0 m, 0 m, 0.04 m]         # half its span along v
    mass_flow_rate: 1 kg/s             # mass flow through the rectangle
    velocity: [0 m/s, -1 m/s, 0 m/s]   # of the particles as they enter
    end_time: 0.2 s                    # the stream stops then
  walls:                      # box, planes and meshes (STL/OFF files)
    planes:                   # infinite planes: a point on each and its normal (into the domain)
    # The plate through the origin, 60 deg to the horizontal, falling away forward (+x).
    - {name: liner_plate, species: liner, point: [0 m, 0 m, 0 m], normal: [0.866, 0.5, 0]}
  output:                     # what is written with -o DIR
    series_interval: 0.01 s   # CSV time series rows
    vtk_interval: 0.05 s      # particle snapshots (VTK); 0 for none
)";

std::string case_meta(const std::string& name, const std::string& description) {
  return fmt::format(
      "case:\n  name: {}  # free text, echoed in the reports\n  description: {}  # free text\n",
      name, description);
}

std::string template_for(const std::string& kind) {
  if (kind == "material")
    return header(kind,
                  "your ore's shear, wall and pull-off tests -> yield loci, flow functions, wall "
                  "yield loci,\n# adhesion and handleability, beside a library ore",
                  "chute material THIS_FILE -o out/material") +
           case_meta("My ore characterisation", "Jenike shear and wall tests of my ore") + my_ore +
           liners;
  if (kind == "liner-angle")
    return header(kind,
                  "critical liner angles, self-cleaning verdicts and belt carry-back of an ore on "
                  "each\n# liner",
                  "chute liner-angle THIS_FILE -o out/liner-angle") +
           case_meta("Liner angles for LCID", "which liner angle keeps LCID from building up") +
           library_ore + liners + liner_angle + conveyor;
  if (kind == "design")
    return header(kind, "a hood-and-spoon head chute from the conveyor onto a receiving belt",
                  "chute design THIS_FILE -o out/design") +
           case_meta("Head chute for LCID", "hood and spoon onto a receiving belt 5 m below") +
           library_ore + liners + liner_angle + conveyor + receiving_and_design;
  if (kind == "verify")
    return header(kind,
                  "the head chute of `chute init design`, then meshed and checked by a DEM "
                  "stream\n# (a verdict per liner part)",
                  "chute verify THIS_FILE --quick -o out/verify   (a short first look)") +
           case_meta("Head chute for LCID, verified by DEM",
                     "hood and spoon onto a receiving belt 5 m below, checked by DEM") +
           library_ore + liners + liner_angle + conveyor + receiving_and_design + verify_dem;
  // simulate
  return header(kind, "a DEM run of the case's dem section (VTK and CSV output)",
                "chute simulate THIS_FILE -o out/simulate") +
         simulate_case;
}

} // namespace

int run_init(const InitOptions& options) {
  const fs::path output(options.output);
  std::error_code ec;
  if (!options.output.empty()) {
    if (fs::is_directory(output, ec))
      throw InputError("-o", fmt::format("-o {} is a folder; give the case file to write, e.g. "
                                         "-o {}/case.yaml",
                                         options.output, options.output));
    if (fs::exists(output, ec) && !options.force)
      throw InputError("-o", fmt::format("{} exists; chute init does not overwrite it (--force "
                                         "does)",
                                         options.output));
  }
  const fs::path library = find_library(options.library);
  std::string text = template_for(options.kind);
  const std::string reference =
      library_reference(library, options.output.empty() ? fs::path(".") : output.parent_path());
  const auto substitute = [&text](const std::string& marker, const std::string& value) {
    for (auto at = text.find(marker); at != std::string::npos;
         at = text.find(marker, at + value.size()))
      text.replace(at, marker.size(), value);
  };
  substitute("@LIB@", reference);
  substitute("THIS_FILE", options.output.empty() ? std::string("CASE.yaml") : options.output);
  if (options.output.empty()) {
    std::cout << text;
    return 0;
  }
  if (!output.parent_path().empty())
    fs::create_directories(output.parent_path(), ec);
  // Written whole or not at all: a temporary file beside it, renamed over it.
  const fs::path temporary = output.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush())
      throw InputError("-o", fmt::format("{} cannot be written", options.output));
  }
  fs::rename(temporary, output, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw InputError("-o", fmt::format("{} cannot be written", options.output));
  }
  if (options.kind == "simulate")
    std::cerr << fmt::format("wrote {} (a starting case for chute simulate)\n", options.output);
  else
    std::cerr << fmt::format("wrote {} (a starting case for chute {}; its ores and liners are "
                             "included from {})\n",
                             options.output, options.kind, reference);
  return 0;
}

} // namespace chute::app
