#include "io/parameter_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace wtsim::io {
namespace {

ParameterSpec real(std::string key, std::string unit, double def, std::optional<Bound> lo, std::optional<Bound> hi,
                   std::string doc) {
  return {std::move(key), ParameterType::real, std::move(unit), def, lo, hi, {}, std::move(doc)};
}
ParameterSpec integer(std::string key, long long def, std::optional<Bound> lo, std::optional<Bound> hi,
                      std::string doc) {
  return {std::move(key), ParameterType::integer, "1", def, lo, hi, {}, std::move(doc)};
}
ParameterSpec choice(std::string key, std::string def, std::vector<std::string> choices, std::string doc) {
  return {std::move(key), ParameterType::string, "", std::move(def), {}, {}, std::move(choices), std::move(doc)};
}
ParameterSpec text(std::string key, std::string def, std::string doc) {
  return {std::move(key), ParameterType::string, "", std::move(def), {}, {}, {}, std::move(doc)};
}
constexpr Bound above(double v) { return {v, false}; }
constexpr Bound at_least(double v) { return {v, true}; }
constexpr Bound below(double v) { return {v, false}; }
constexpr Bound at_most(double v) { return {v, true}; }

std::vector<ParameterSpec> build_schema() {
  return {
      // [case]
      text("case.name", "quickstart", "Short case name: default output file name and NetCDF title"),
      text("case.description", "", "Free text stored in the output (what the case reproduces or studies)"),

      // [wheelset] — paper Table 1
      choice("wheelset.model", "rigid", {"rigid", "flexible"},
             "Wheelset model: rigid (lumped track: unsprung mass per wheel; flexible track: rigid spinning "
             "wheelset, 5 DOF) or flexible (rotating Eulerian modal model up to wheelset.f_max)"),
      real("wheelset.speed", "m s-1", 300.0 / 3.6, above(0.0), at_most(150.0),
           "Forward speed V of the wheelset (paper: 300 km/h = 83.33 m/s)"),
      real("wheelset.mass", "kg", 1375.0, above(0.0), at_most(10000.0), "Wheelset mass (paper Table 1)"),
      real("wheelset.axle_load", "N", 120e3, above(0.0), at_most(500e3),
           "Static axle load including the wheelset weight (paper Table 1); half of it acts on each wheel"),
      real("wheelset.drive_torque", "N m", 0.0, at_least(-1e5), at_most(1e5),
           "Flexible track: driving torque on the axle about +Y (> 0 traction, < 0 braking) on the wheelset's "
           "spin coordinate (rigid wheelset: the spin angle; flexible: the rigid rotation mode), balanced in the "
           "steady rolling state by the longitudinal creep forces (sum F_x r = T); the net tractive force T/r is "
           "taken by the imposed constant speed; |T| < mu N r0. Exclusive with contact.longitudinal_creepage"),
      real("wheelset.nominal_rolling_radius", "m", 0.46, above(0.2), at_most(0.7),
           "Nominal rolling radius r0 of the wheels"),
      choice("wheelset.tread", "s1002", {"s1002", "conical"},
             "Flexible wheelset: tread of the half-section (S1002, or a 1:40 cone with an S1002-sized flange)"),
      real("wheelset.f_max", "Hz", 7000.0, above(0.0), at_most(20000.0),
           "Flexible wheelset: keep the modes up to this frequency (paper: 200 modes to 7 kHz)"),
      real("wheelset.loss_factor", "1", 0.001, at_least(0.0), below(1.0),
           "Flexible wheelset: modal loss factor (damping eta omega per mode; railway wheels are lightly damped)"),
      {"wheelset.stress_stiffening", ParameterType::boolean, "", true, {}, {}, {},
       "Flexible wheelset: include the centrifugal prestress stiffness (keeps rigid motions neutral at speed)"},
      real("wheelset.mesh_size", "m", 0.02, at_least(0.002), at_most(0.1), "Flexible wheelset: element size"),
      real("wheelset.tread_mesh_size", "m", 0.008, at_least(0.001), at_most(0.05),
           "Flexible wheelset: lateral element size across the rim"),
      real("wheelset.section.axle_body_radius", "m", 0.085, above(0.0), at_most(0.2), "Axle body radius"),
      real("wheelset.section.wheel_seat_radius", "m", 0.100, above(0.0), at_most(0.2), "Wheel seat radius"),
      real("wheelset.section.journal_radius", "m", 0.065, above(0.0), at_most(0.2), "Journal radius"),
      real("wheelset.section.axle_bore_radius", "m", 0.0, at_least(0.0), at_most(0.1),
           "Bore of a hollow axle (0: solid axle)"),
      real("wheelset.section.hub_length", "m", 0.180, above(0.0), at_most(0.4), "Wheel hub length"),
      real("wheelset.section.hub_outer_radius", "m", 0.135, above(0.0), at_most(0.3), "Wheel hub outer radius"),
      real("wheelset.section.web_thickness", "m", 0.028, above(0.0), at_most(0.1), "Wheel web thickness"),
      real("wheelset.section.rim_inner_radius", "m", 0.395, above(0.0), at_most(0.6),
           "Rim inner radius (top of the web)"),
      real("wheelset.section.rim_width", "m", 0.135, above(0.0), at_most(0.2), "Rim width"),
      real("wheelset.section.brake_disc_outer_radius", "m", 0.32, above(0.0), at_most(0.5),
           "Axle-mounted brake disc outer radius (two discs)"),
      real("wheelset.section.brake_disc_thickness", "m", 0.0, at_least(0.0), at_most(0.3),
           "Solid-equivalent brake disc thickness; 0 = fitted so that the wheelset mass is wheelset.mass"),
      real("wheelset.suspension.vertical_stiffness", "N m-1", 0.0, at_least(0.0), at_most(1e9),
           "Primary suspension per journal to a fixed bogie frame, vertical (0: none)"),
      real("wheelset.suspension.lateral_stiffness", "N m-1", 0.0, at_least(0.0), at_most(1e9),
           "Primary suspension per journal, lateral (keeps long runs centred)"),
      real("wheelset.suspension.longitudinal_stiffness", "N m-1", 0.0, at_least(0.0), at_most(1e9),
           "Primary suspension per journal, longitudinal"),
      real("wheelset.suspension.vertical_damping", "N s m-1", 0.0, at_least(0.0), at_most(1e7),
           "Primary suspension damping per journal, vertical"),
      real("wheelset.suspension.lateral_damping", "N s m-1", 0.0, at_least(0.0), at_most(1e7),
           "Primary suspension damping per journal, lateral"),
      real("wheelset.suspension.longitudinal_damping", "N s m-1", 0.0, at_least(0.0), at_most(1e7),
           "Primary suspension damping per journal, longitudinal"),

      // [track]
      choice("track.model", "lumped", {"lumped", "flexible"},
             "Track model: lumped (rail mass on pad, sleeper mass on ballast; vertical only) or flexible (two "
             "cyclic 3D rails of track.rail.section on track.support, both wheel-rail contacts)"),
      real("track.gauge", "m", 1.435, at_least(1.0), at_most(1.7),
           "Flexible track: track gauge between the rail gauge faces, 14 mm below the top of rail"),
      text("track.rail_inclination", "1/40", "Flexible track: inward rail cant for the contact geometry, as "
           "\"1/40\", \"0.025\" or \"0\" (tan of the cant angle)"),
      real("track.sleeper_spacing", "m", 0.6, above(0.1), at_most(2.0), "Sleeper bay length d (paper Table 1)"),
      real("track.pad.vertical_stiffness", "N m-1", 3e8, above(0.0), at_most(1e11),
           "Rail support (pad) vertical stiffness per rail seat (paper Table 1)"),
      real("track.pad.vertical_damping", "N s m-1", 3e4, at_least(0.0), at_most(1e8),
           "Rail support (pad) vertical damping per rail seat (paper Table 1)"),
      real("track.pad.lateral_stiffness", "N m-1", 2e7, above(0.0), at_most(1e11),
           "Flexible track: pad lateral stiffness per rail seat (paper Table 1)"),
      real("track.pad.lateral_damping", "N s m-1", 8e3, at_least(0.0), at_most(1e8),
           "Flexible track: pad lateral damping per rail seat (paper Table 1)"),
      real("track.pad.longitudinal_stiffness", "N m-1", 2e7, above(0.0), at_most(1e11),
           "Flexible track: pad longitudinal stiffness per rail seat (paper Table 1)"),
      real("track.pad.longitudinal_damping", "N s m-1", 8e3, at_least(0.0), at_most(1e8),
           "Flexible track: pad longitudinal damping per rail seat (paper Table 1)"),
      real("track.pad.footprint_length", "m", 0.15, above(0.0), at_most(2.0),
           "Flexible track: pad length along the rail (width = rail foot); must not exceed the bay"),
      real("track.sleeper.mass", "kg", 150.0, above(0.0), at_most(2000.0),
           "Sleeper mass per rail seat (half a monoblock sleeper; not given in the paper)"),
      real("track.ballast.vertical_stiffness", "N m-1", 8e7, above(0.0), at_most(1e11),
           "Ballast vertical stiffness per rail seat (paper Table 1)"),
      real("track.ballast.vertical_damping", "N s m-1", 1e5, at_least(0.0), at_most(1e8),
           "Ballast vertical damping per rail seat (paper Table 1)"),
      real("track.ballast.lateral_stiffness", "N m-1", 8e6, above(0.0), at_most(1e11),
           "Flexible track: ballast lateral stiffness per rail seat (paper Table 1)"),
      real("track.ballast.lateral_damping", "N s m-1", 8e3, at_least(0.0), at_most(1e8),
           "Flexible track: ballast lateral damping per rail seat (paper Table 1)"),
      real("track.ballast.longitudinal_stiffness", "N m-1", 8e6, above(0.0), at_most(1e11),
           "Flexible track: ballast longitudinal stiffness per rail seat (paper Table 1)"),
      real("track.ballast.longitudinal_damping", "N s m-1", 8e3, at_least(0.0), at_most(1e8),
           "Flexible track: ballast longitudinal damping per rail seat (paper Table 1)"),
      choice("track.support", "discrete", {"discrete", "continuous"},
             "Flexible track: discrete pads on sleepers (time-varying in the moving frame) or the same support "
             "smeared along the rail"),
      integer("track.hanging_sleeper", -1, at_least(-1), {},
              "Flexible track: index of a voided (hanging) sleeper in the window, -1 = none"),
      text("track.sleeper_variations_file", "",
           "Flexible track: file of per-sleeper variations, columns: sleeper index, pad stiffness factor, "
           "pad damping factor, position offset (m)"),
      real("track.lumped.rail_mass", "kg", 0.6 * 60.21, above(0.0), at_most(1000.0),
           "Lumped model: participating rail mass (default: UIC60, 60.21 kg/m over one 0.6 m bay)"),
      real("track.window_length", "m", 48.0, above(0.0), at_most(1000.0),
           "Flexible rails: length L of the cyclic moving window, a whole number of sleeper bays (paper: 48 m)"),
      choice("track.rail.section", "solid", {"solid", "timoshenko"},
             "Flexible rails: cross-section model, 3D solid (SAFE modes of the meshed section) or Timoshenko beam "
             "(vertical, lateral bending, torsion, axial; properties from the meshed section)"),
      text("track.rail.profile", "uic60",
           "Rail cross-section: uic60 (60E1) or a file with the closed outline, two columns y z in mm (z up)"),
      text("track.rail.cant", "profile",
           "Flexible rails: inward cant of the rail section (modes, probes, foot on inclined pads), as \"profile\" "
           "(= track.rail_inclination, so section and contact profile agree), \"1/40\", \"0.025\" or \"0\" "
           "(upright); tan of the cant angle, in [0, 0.2]"),
      real("track.rail.f_max", "Hz", 10000.0, above(0.0), at_most(40000.0),
           "Flexible rails: keep the modes up to this frequency (1.3-1.5 x the band of interest)"),
      real("track.rail.loss_factor", "1", 0.012, at_least(0.0), below(1.0),
           "Flexible rails: modal damping C = 2 zeta sqrt(K) (paper eq. 25: zeta = 0.012)"),
      real("track.rail.youngs_modulus", "Pa", 2.1e11, above(0.0), at_most(1e12), "Rail steel Young's modulus"),
      real("track.rail.poisson_ratio", "1", 0.3, at_least(0.0), below(0.5), "Rail steel Poisson's ratio"),
      real("track.rail.density", "kg m-3", 7850.0, above(0.0), at_most(30000.0), "Rail steel density"),
      real("track.rail.mesh_size_head", "m", 0.008, at_least(0.0005), at_most(0.05),
           "Solid rail: element size in the rail head (top 30 % of the section height)"),
      real("track.rail.mesh_size", "m", 0.012, at_least(0.0005), at_most(0.05),
           "Solid rail: element size in web and foot"),
      real("track.rail.shear_coefficient_vertical", "1", 0.4, above(0.0), at_most(1.0),
           "Timoshenko rail: shear coefficient for vertical bending (UIC60: 0.4)"),
      real("track.rail.shear_coefficient_lateral", "1", 0.54, above(0.0), at_most(1.0),
           "Timoshenko rail: shear coefficient for lateral bending (UIC60: 0.54)"),

      // [contact]
      choice("contact.normal", "hertz", {"hertz", "ekp"},
             "Normal contact model: Hertz on the curvatures at the contact point, or Extended Kik-Piotrowski "
             "(non-elliptic, paper section 2.3.1; flexible track only)"),
      choice("contact.tangential", "fastsim", {"fastsim", "none"},
             "Flexible track: tangential contact by FASTSIM on the strips, or none (frictionless, for "
             "verification)"),
      {"contact.lateral_potential_force", ParameterType::boolean, "", false, {}, {}, {},
       "Flexible track: add the lateral force -dU/d(dy) of the normal contact's potential, so that the point "
       "coupling conserves energy (not in the paper; with contact.reference = \"patch\" it double-counts the "
       "lateral resultant: docs/verification.md, static check against the 3D reference)"},
      choice("contact.normal_energy", "strip_law", {"model", "strip_law"},
             "Flexible track: where the normal force comes from. strip_law (default): one stored energy U(approach, "
             "lateral shift) on the tabulated gaps (Kik-Piotrowski strip pressure law; bed constant calibrated to the "
             "normal model at half the axle load at zero shift; U carried along the shift so that the lateral "
             "resultant is the pressure-weighted slope at every load), whose derivatives are the normal force (along "
             "the geometric normal, at the geometric point) and the lateral potential force (always applied): "
             "exactly conservative and within the static check's target against the 3D half-space reference "
             "(docs/verification.md); the normal model supplies the patch shape (scaled) for contact.reference and "
             "FASTSIM (docs/contact.md). model: the normal model's N (EKP or Hertz), the lateral potential force per "
             "contact.lateral_potential_force (the paper's coupling with reference = \"point\" and no potential force; "
             "not conservative). Known limits of strip_law: tests/system/test_static_start_combinations.cpp lists "
             "the start combinations that do not converge yet"),
      choice("contact.reference", "patch", {"point", "patch"},
             "Flexible track: contact normal, spin creepage and point where the contact forces act: at the geometric "
             "(rigid) contact point (the paper's), or from the pressure resultant over the patch (centre of pressure, "
             "pressure-weighted normal of the wheel-rail mid-surface; docs/contact.md)"),
      real("contact.probe_grid_step", "m", 1e-3, at_least(0.1e-3), at_most(5e-3),
           "Flexible track: spacing of the precomputed wheel and rail surface points across tread and head, between "
           "which the contact point's displacement is interpolated"),
      real("contact.friction_coefficient", "1", 0.3, above(0.0), at_most(1.0),
           "Flexible track: Coulomb friction coefficient of the traction bound"),
      integer("contact.strips", 19, at_least(3), at_most(200),
              "Flexible track: strips per contact patch (paper section 2.3.2: 19)"),
      integer("contact.cells_per_strip", 20, at_least(4), at_most(200),
              "Flexible track: FASTSIM cells along each strip"),
      real("contact.virtual_penetration_factor", "1", 0.5, above(0.0), at_most(1.0),
           "EKP virtual penetration factor epsilon (paper: 0.5)"),
      text("contact.wheel_profile", "s1002",
           "Flexible track: wheel profile for the contact geometry: s1002 or a .prw / two-column file (mm)"),
      text("contact.rail_profile", "uic60",
           "Flexible track: rail head profile for the contact geometry: uic60 or a .prr / two-column file (mm)"),
      real("contact.longitudinal_creepage", "1", 0.0, at_least(-0.05), at_most(0.05),
           "Flexible track: prescribed steady longitudinal creepage (mean of the two wheels; traction < 0, "
           "braking > 0): the rolling start (solver.start = rolling) solves the driving torque that holds it on "
           "the undisturbed rail and the run keeps that torque (reported in the static_start attribute). "
           "Exclusive with wheelset.drive_torque"),
      real("contact.youngs_modulus", "Pa", 2.1e11, above(0.0), at_most(1e12), "Young's modulus of wheel and rail steel"),
      real("contact.poisson_ratio", "1", 0.28, at_least(0.0), below(0.5), "Poisson's ratio of wheel and rail steel"),
      real("contact.lumped.wheel_transverse_curvature", "m-1", 0.0, at_least(0.0), at_most(1000.0),
           "Lumped model: curvature of the wheel profile across the tread at the contact (0: conical tread)"),
      real("contact.lumped.rail_transverse_curvature", "m-1", 1.0 / 0.3, above(0.0), at_most(1000.0),
           "Lumped model: curvature of the rail head across the track at the contact (UIC60 crown R300: 3.33)"),

      // [excitation]
      choice("excitation.type", "none", {"none", "sinusoid", "random", "measured"},
             "Rail roughness: none; sinusoid r(X) = a sin(2 pi X / lambda + phi); random (ISO 3095 limit "
             "spectrum realisation); measured (file of X, r)"),
      real("excitation.sinusoid.wavelength", "m", 0.06, above(0.0), at_most(10.0), "Corrugation wavelength lambda"),
      real("excitation.sinusoid.amplitude", "m", 10e-6, at_least(0.0), at_most(0.01),
           "Corrugation amplitude a (half the peak-to-peak height); or give sinusoid.peak_to_peak"),
      real("excitation.sinusoid.peak_to_peak", "m", 20e-6, at_least(0.0), at_most(0.02),
           "Corrugation depth 2a, trough to crest: the same quantity as sinusoid.amplitude given the other way "
           "(the one not set follows the other; both set must agree)"),
      real("excitation.sinusoid.phase", "rad", 0.0, at_least(-6.2831853071795862), at_most(6.2831853071795862),
           "Corrugation phase phi at X = 0"),
      real("excitation.random.wavelength_min", "m", 0.01, at_least(0.001), at_most(2.0),
           "Shortest one-third-octave band (centre wavelength) realised (paper: 0.01 m)"),
      real("excitation.random.wavelength_max", "m", 0.63, at_least(0.001), at_most(2.0),
           "Longest band realised (paper: 0.63 m; ISO 3095 tabulates up to 0.4 m, see random.iso3095_extrapolation)"),
      choice("excitation.random.iso3095_extrapolation", "flat", {"flat", "none", "slope"},
             "Bands beyond ISO 3095:2013 Fig. 2's longest (0.4 m, 17.1 dB) up to 2 m: flat = 17.1 dB (the CNOSSOS-EU "
             "rail roughness table, EU 2021/1226 Annex Table G-1b column E); none = not realised (ISO's own range); "
             "slope = the curve's last slope continued, +2.1 dB per band (19.2 dB at 0.5 m, 21.3 dB at 0.63 m; "
             "no standard behind it, an upper estimate)"),
      integer("excitation.random.components_per_band", 20, at_least(1), at_most(1000),
              "Sinusoidal components per band (random wavenumbers inside the band: no line spectrum)"),
      integer("excitation.random.seed", 1, at_least(0), {}, "Random seed: the same seed gives the same rail"),
      real("excitation.random.level_offset", "dB", 0.0, at_least(-60.0), at_most(60.0),
           "Added to every band level of the ISO 3095 limit spectrum"),
      text("excitation.measured.file", "", "Measured roughness file: two columns X (m) and r (see height_scale)"),
      text("excitation.measured.file_right", "",
           "Measured roughness of the right rail when excitation.rails = independent (same format)"),
      choice("excitation.rails", "equal", {"equal", "independent"},
             "Flexible track: the same roughness on both rails, or independent ones (random: a second seed; "
             "measured: excitation.measured.file_right)"),
      real("excitation.lateral_width", "m", 0.0, at_least(0.0), at_most(0.08),
           "Flexible track: roughness only over this band of the rail head (0: whole head), cosine taper 2 mm"),
      real("excitation.lateral_centre", "m", 0.0, at_least(-0.04), at_most(0.04),
           "Flexible track: centre of that band on the rail profile (from the crown, + toward the field side)"),
      real("excitation.measured.height_scale", "1", 1.0, above(0.0), at_most(1.0),
           "Factor from the file's second column to m (1 for m, 1e-6 for um)"),

      // [wear] — rail wear laws (model/wear/wear_law.hpp, docs/growth.md), used by `wtsim grow`
      choice("wear.model", "usfd", {"usfd", "archard", "frictional_work"},
             "Rail wear law per contact cell: USFD/Braghin function of the frictional power density T gamma/A, "
             "Archard with a Jendel-type wear map, or wear proportional to the frictional work"),
      real("wear.density", "kg m-3", 7800.0, above(0.0), at_most(30000.0),
           "Rail steel density converting worn mass to depth (USFD, frictional work; Braghin et al. 2006)"),
      real("wear.calibration", "1", 1.0, at_least(0.0), at_most(1e6),
           "Factor on every wear law, for matching a measured mean wear rate"),
      real("wear.usfd.k1", "ug m-1 mm-2 N-1 mm2", 5.3, at_least(0.0), at_most(1e6),
           "USFD mild regime: rate = k1 T gamma/A below bound_mild (Lewis & Olofsson 2004; Braghin et al. 2006)"),
      real("wear.usfd.k2", "ug m-1 mm-2", 55.0, at_least(0.0), at_most(1e6),
           "USFD severe regime: constant rate between bound_mild and bound_severe (same sources)"),
      real("wear.usfd.k3", "ug m-1 mm-2 N-1 mm2", 61.9, at_least(0.0), at_most(1e6),
           "USFD catastrophic regime: rate = k3 T gamma/A - k3_offset above bound_severe (same sources)"),
      real("wear.usfd.k3_offset", "ug m-1 mm-2", 4778.7, at_least(0.0), at_most(1e8),
           "USFD catastrophic regime offset (same sources)"),
      real("wear.usfd.bound_mild", "N mm-2", 10.4, at_least(0.0), at_most(1e4),
           "USFD mild/severe boundary of the frictional power density T gamma/A"),
      real("wear.usfd.bound_severe", "N mm-2", 77.2, above(0.0), at_most(1e4),
           "USFD severe/catastrophic boundary of T gamma/A (must exceed bound_mild)"),
      real("wear.archard.hardness", "Pa", 2.6e9, above(0.0), at_most(2e10),
           "Archard: rail hardness H (about 265 HB for R260 rail steel)"),
      real("wear.archard.k_low_speed", "1", 5e-4, at_least(0.0), at_most(1.0),
           "Archard wear coefficient for sliding below velocity_low (Jendel 2002 map: 1-10e-4)"),
      real("wear.archard.k_mid_speed", "1", 35e-4, at_least(0.0), at_most(1.0),
           "Archard wear coefficient between velocity_low and velocity_high (Jendel 2002: 30-40e-4)"),
      real("wear.archard.k_high_speed", "1", 5e-4, at_least(0.0), at_most(1.0),
           "Archard wear coefficient above velocity_high (Jendel 2002: 1-10e-4)"),
      real("wear.archard.k_seizure", "1", 350e-4, at_least(0.0), at_most(1.0),
           "Archard wear coefficient where the pressure exceeds pressure_fraction x H (Jendel 2002: 300-400e-4)"),
      real("wear.archard.velocity_low", "m s-1", 0.2, at_least(0.0), at_most(100.0),
           "Archard map: lower sliding-velocity bound (Jendel 2002: 0.2 m/s)"),
      real("wear.archard.velocity_high", "m s-1", 0.7, above(0.0), at_most(100.0),
           "Archard map: upper sliding-velocity bound (Jendel 2002: 0.7 m/s; must exceed velocity_low)"),
      real("wear.archard.pressure_fraction", "1", 0.8, above(0.0), at_most(10.0),
           "Archard map: seizure region where p > pressure_fraction x H (Jendel 2002: 0.8)"),
      real("wear.frictional_work.energy_coefficient", "kg J-1", 5.3e-9, at_least(0.0), at_most(1e-3),
           "Frictional-work law: worn mass per frictional work k_E (5.3e-9 = the USFD mild-regime slope)"),

      // [growth] — long-run corrugation growth (`wtsim grow`, docs/growth.md)
      real("growth.section_start", "m", 1.0, at_least(0.0), at_most(1e5),
           "Start X of the growth section on which wear is recorded (material track coordinate)"),
      real("growth.section_end", "m", 7.0, above(0.0), at_most(1e5),
           "End X of the growth section (the passage runs to section_end + growth.run_out_distance)"),
      real("growth.run_out_distance", "m", 0.05, at_least(0.0), at_most(100.0),
           "Distance run past section_end so that the patch leaves the section"),
      real("growth.dx", "m", 5e-4, at_least(1e-5), at_most(1e-3), "Wear grid step along X (<= 1 mm)"),
      real("growth.ds", "m", 1e-3, at_least(1e-5), at_most(1e-3), "Wear grid step across the rail head (<= 1 mm)"),
      real("growth.lateral_min", "m", -0.03, at_least(-0.05), at_most(0.05),
           "Wear grid: lateral band from this rail-profile coordinate (crown = 0, + toward the field side)"),
      real("growth.lateral_max", "m", 0.03, at_least(-0.05), at_most(0.05), "Wear grid: lateral band to this coordinate"),
      choice("growth.rail", "left", {"left", "right"},
             "Rail of the main output variables (each rail carries its own roughness fed by its own wear; the other "
             "rail's variables carry the suffix _opposite)"),
      integer("growth.generations", 10, at_least(1), at_most(100000),
              "Stop after this many generations (the --generations option overrides it)"),
      choice("growth.update", "adaptive", {"adaptive", "fixed"},
             "Axles per generation: fixed (the traffic entries' axles) or adaptive (the traffic mix scaled so that "
             "the largest roughness change is growth.max_update)"),
      real("growth.max_update", "m", 1e-7, at_least(0.0), at_most(1e-3),
           "Adaptive update: largest change of r(X, s) in one generation (0: use max_update_rms_fraction only)"),
      real("growth.max_update_rms_fraction", "1", 0.0, at_least(0.0), at_most(1.0),
           "Adaptive update: largest change as a fraction of the current rms roughness (0: off; with max_update "
           "the smaller limit applies)"),
      real("growth.max_axles", "1", 0.0, at_least(0.0), at_most(1e12),
           "Stop when the cumulative number of axles reaches this (0: no limit)"),
      real("growth.max_tonnage", "t", 0.0, at_least(0.0), at_most(1e12),
           "Stop when the cumulative tonnage (axle loads / g) reaches this (0: no limit)"),
      real("growth.roughness_limit", "dB", 0.0, at_least(-100.0), at_most(100.0),
           "Stop when any one-third-octave band of r(X) exceeds this level re 1 um (0: no limit)"),
      {"growth.keep_passage_outputs", ParameterType::boolean, "", false, {}, {}, {},
       "Keep every passage's full NetCDF output in the work directory (<output>.work/)"},
      real("growth.traffic.speed", "m s-1", 0.0, at_least(0.0), at_most(150.0),
           "Per [[growth.traffic]] entry: speed (0: wheelset.speed)"),
      real("growth.traffic.axle_load", "N", 0.0, at_least(0.0), at_most(500e3),
           "Per [[growth.traffic]] entry: static axle load (0: wheelset.axle_load)"),
      real("growth.traffic.friction_coefficient", "1", 0.0, at_least(0.0), at_most(1.0),
           "Per [[growth.traffic]] entry: friction coefficient (0: contact.friction_coefficient)"),
      real("growth.traffic.longitudinal_creepage", "1", 0.0, at_least(-0.05), at_most(0.05),
           "Per [[growth.traffic]] entry: prescribed steady traction (< 0) or braking (> 0) creepage "
           "(contact.longitudinal_creepage of the passages: the torque that holds it is solved at the start)"),
      real("growth.traffic.torque", "N m", 0.0, at_least(-1e5), at_most(1e5),
           "Per [[growth.traffic]] entry: driving torque on the axle (> 0 traction, < 0 braking; "
           "wheelset.drive_torque of the passages)"),
      real("growth.traffic.phase", "1", -1.0, at_least(-1.0), below(1.0),
           "Per [[growth.traffic]] entry: start position in the sleeper bay as a fraction of track.sleeper_spacing "
           "(-1: the entries' passages are spread uniformly over the bay)"),
      real("growth.traffic.axles", "1", 1.0, above(0.0), at_most(1e9),
           "Per [[growth.traffic]] entry: axles of this kind one generation stands for (fixed update) or their "
           "share of the mix (adaptive update); > 0"),
      integer("growth.traffic.passages", 1, at_least(1), at_most(64),
              "Per [[growth.traffic]] entry: passages simulated per generation (each stands for axles / passages)"),

      // [solver]
      choice("solver.method", "imex-ark", {"imex-ark", "erk", "cvode-bdf", "cvode-adams"},
             "Integrator: ARKODE IMEX (linear part implicit, KLU), ARKODE explicit, CVODE BDF (KLU) or Adams"),
      choice("solver.imex_table", "ARK436L2SA", {"ARK324L2SA", "ARK436L2SA", "ARK437L2SA", "ARK548L2SA"},
             "IMEX ARK pair (order 3, 4, 4, 5)"),
      choice("solver.erk_table", "DORMAND_PRINCE_7_4_5",
             {"HEUN_EULER_2_1_2", "BOGACKI_SHAMPINE_4_2_3", "ZONNEVELD_5_3_4", "ARK436L2SA_ERK_6_3_4", "CASH_KARP_6_4_5",
              "DORMAND_PRINCE_7_4_5", "VERNER_8_5_6", "FEHLBERG_13_7_8", "FEHLBERG_6_4_5", "TSITOURAS_7_4_5",
              "BOGACKI_SHAMPINE_8_4_5"},
             "Explicit Runge-Kutta table for solver.method = erk: ARKODE's tables, and two 5(4) pairs entered as user "
             "tables (TSITOURAS_7_4_5: Tsitouras 2011, 7 stages, FSAL; BOGACKI_SHAMPINE_8_4_5: Bogacki-Shampine 1996, "
             "8 stages, FSAL, with its first error estimate only; docs/performance.md, \"Other 5(4) pairs and step "
             "controllers\")"),
      choice("solver.step_control", "adaptive", {"adaptive", "fixed"},
             "Adaptive steps (error control by the tolerances) or fixed steps of solver.fixed_step"),
      real("solver.fixed_step", "s", 1e-5, above(0.0), at_most(1e-2), "Step size when solver.step_control = fixed"),
      real("solver.initial_step", "s", 0.0, at_least(0.0), at_most(1e-2), "First step (0: estimated by the integrator)"),
      real("solver.max_step", "s", 0.0, at_least(0.0), at_most(1.0), "Largest step (0: unlimited)"),
      choice("solver.step_controller", "pid",
             {"pid", "pi", "i", "explicit-gustafsson", "implicit-gustafsson", "imex-gustafsson"},
             "Adaptive ARKODE steps: step-size controller (ARKODE's, with its default parameters): PID, PI, I "
             "(error of the last step only), or Gustafsson's explicit, implicit or ImEx controller"),
      real("solver.safety_factor", "1", 0.96, above(0.0), below(1.0),
           "Adaptive ARKODE steps: the proposed step is multiplied by this factor"),
      real("solver.error_bias", "1", 0.0, at_least(0.0), at_most(100.0),
           "Adaptive ARKODE steps: the error estimate is multiplied by this factor (>= 1) before the test and "
           "the controller (the same as dividing both tolerances by it); 0: the method's SUNDIALS 6.4 default, "
           "1.2 for erk, 1.5 for imex-ark"),
      real("solver.max_step_growth", "1", 20.0, above(1.0), at_most(1e4),
           "Adaptive ARKODE steps: largest ratio of a step to the one before it"),
      real("solver.step_hold_lower", "1", 1.0, above(0.0), at_most(1.0),
           "Adaptive ARKODE steps: the step is kept unchanged while the controller's proposed ratio new/old is in "
           "[solver.step_hold_lower, solver.step_hold_upper]"),
      real("solver.step_hold_upper", "1", 1.5, at_least(1.0), at_most(100.0),
           "Adaptive ARKODE steps: upper end of the band of proposed step ratios that keep the step unchanged"),
      real("solver.relative_tolerance", "1", 1e-6, above(0.0), below(1.0), "Relative tolerance of adaptive steps"),
      real("solver.absolute_tolerance", "1", 1e-10, above(0.0), at_most(1.0),
           "Absolute tolerance of adaptive steps on the displacement-type states (m, rad, modal coordinates "
           "m kg^0.5) and, unless solver.absolute_tolerance_rate > 0, also on their rates"),
      real("solver.absolute_tolerance_rate", "1", 0.0, at_least(0.0), at_most(1.0),
           "Absolute tolerance of adaptive steps on the rate-type states (m s-1, rad s-1, modal m kg^0.5 s-1: "
           "modal rates, sleeper velocities, wheelset rates); 0: solver.absolute_tolerance. Measured on the full "
           "model: the rates' tolerance sets the steps and the error (the creepages are velocities), the "
           "displacements' barely matters (docs/performance.md, \"Dense output and tolerances\")"),
      choice("solver.dense_output", "hermite", {"hermite", "lagrange"},
             "Adaptive ARKODE steps: interpolant that gives the state at the output times. hermite = from y and "
             "f at both ends of the step (degree 4 evaluates the right-hand side once or twice more for every "
             "output time, twice on the coupled model; the degree is capped at the method's order - 1); lagrange = polynomial through the last "
             "degree + 1 step ends (no right-hand side evaluations, less accurate over unequal steps). Fixed "
             "steps land on the output times; CVODE uses its own history"),
      integer("solver.dense_output_degree", 3, at_least(0), at_most(5),
              "Polynomial degree of solver.dense_output (Hermite 3: no extra right-hand side evaluations; its "
              "interpolation error stays far below the integration error of the cases, docs/performance.md)"),
      integer("solver.max_steps_per_output", 100000, at_least(1), {}, "Most internal steps between two outputs"),
      real("solver.end_time", "s", 0.05, above(0.0), at_most(1e4), "Simulated time written to the output"),
      choice("solver.start", "rolling", {"rolling", "static"},
             "Flexible track: initial state. rolling = the steady rolling state in the moving frame (steady spin "
             "rate of the wheelset and the smeared-support coordinates of negative moving-frame stiffness solved "
             "for; falls back to static if it does not converge, noted in the static_start attribute); static = "
             "the static start that holds both at zero (before issue #15: a ~5 ms longitudinal creep transient)"),
      real("solver.run_in_distance", "m", 0.0, at_least(0.0), at_most(1e5),
           "Distance run before t = 0 that is not written (lets transients decay)"),
      {"solver.implicit_contact", ParameterType::boolean, "", false, {}, {}, {},
       "imex-ark: integrate the linearised contact (normal contact stiffness and creep damping, rank 3 per "
       "wheel) implicitly, as a low-rank update of the factorisation of I - gamma J refreshed at every output time; "
       "the right-hand side is unchanged, the stability limit of the explicit contact forces is removed"},
      integer("solver.threads", 0, at_least(0), at_most(2),
              "Flexible track: threads of the run (0: as many as the machine offers, at most 2). The left and the "
              "right rail with their contacts, the block solves and the vector operations run in two halves; "
              "results are bitwise the same for 1 and 2"),

      // [output]
      text("output.file", "", "Output NetCDF file (empty: <case.name>.nc in the working directory)"),
      text("output.patch_snapshot_times", "",
           "Flexible track: comma-separated times in s at which the contact patches of both wheels (pressure, "
           "traction, slip maps) are written to <output stem>_patch_<wheel>_<time>.nc, at the nearest record"),
      real("output.rate", "Hz", 50e3, above(0.0), at_most(10e6), "Output sampling rate (fixed grid, dense output)"),
      {"output.rail_velocities", ParameterType::boolean, "", true, {}, {}, {},
       "Flexible track: write the rail normal velocity at the railhead, web and foot points (paper Fig. 15) under "
       "each wheel"},
      {"output.modal_amplitudes", ParameterType::boolean, "", false, {}, {}, {},
       "Flexible track: write every wheelset and rail modal coordinate at each record (large files)"},
      real("output.sync_interval", "s", 10.0, above(0.0), at_most(3600.0),
           "Wall-clock interval between flushes of the output file to disk"),
      integer("output.chunk_records", 4096, at_least(16), at_most(1 << 20),
              "Records per NetCDF chunk along time (also the write-buffer length)"),
      integer("output.deflate_level", 1, at_least(0), at_most(9), "NetCDF deflate level (0: no compression)"),
  };
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Shortest text that reads back to the same double (std::to_chars), e.g. 150, 3e+08, 0.012.
std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, r.ptr);
}

}  // namespace

const std::vector<ParameterSpec>& case_schema() {
  static const std::vector<ParameterSpec> schema = build_schema();
  return schema;
}

const ParameterSpec* find_parameter(const std::string& key) {
  const auto& s = case_schema();
  const auto it = std::find_if(s.begin(), s.end(), [&](const ParameterSpec& p) { return p.key == key; });
  return it == s.end() ? nullptr : &*it;
}

std::vector<std::string> similar_keys(const std::string& key, std::size_t max_count) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::string leaf = key.substr(key.rfind('.') + 1);
  std::vector<std::string> candidates;
  for (const auto& p : case_schema()) {
    candidates.push_back(p.key);
    for (auto dot = p.key.find('.'); dot != std::string::npos; dot = p.key.find('.', dot + 1))
      candidates.push_back(p.key.substr(0, dot));  // sections too: "trak" → "track"
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (const auto& cand : candidates) {
    const std::string cleaf = cand.substr(cand.rfind('.') + 1);
    const std::size_t d = std::min(edit_distance(key, cand), edit_distance(leaf, cleaf) + 1);
    if (d <= std::max<std::size_t>(2, key.size() / 4)) scored.emplace_back(d, cand);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < max_count; ++i) out.push_back(scored[i].second);
  return out;
}

const std::vector<std::string>& table_array_sections() {
  static const std::vector<std::string> sections = {"growth.traffic"};
  return sections;
}

std::string table_array_of(const std::string& key) {
  for (const auto& sec : table_array_sections())
    if (key.rfind(sec + ".", 0) == 0) return sec;
  return "";
}

std::string type_name(ParameterType t) {
  switch (t) {
    case ParameterType::real: return "number";
    case ParameterType::integer: return "integer";  // callers say "an integer"
    case ParameterType::boolean: return "boolean";
    case ParameterType::string: return "string";
  }
  return "?";
}

std::string admissible_range(const ParameterSpec& spec) {
  if (!spec.choices.empty()) {
    std::string s = "one of ";
    for (std::size_t i = 0; i < spec.choices.size(); ++i) s += (i ? ", " : "") + ("\"" + spec.choices[i] + "\"");
    return s;
  }
  const std::string unit = spec.unit.empty() || spec.unit == "1" ? "" : " " + spec.unit;
  const auto number = [&](double v) {
    return spec.type == ParameterType::integer ? std::to_string(static_cast<long long>(v)) : wtsim::io::number(v);
  };
  if (spec.min && spec.max)
    return std::string("in ") + (spec.min->inclusive ? "[" : "(") + number(spec.min->value) + ", " +
           number(spec.max->value) + (spec.max->inclusive ? "]" : ")") + unit;
  if (spec.min) return (spec.min->inclusive ? ">= " : "> ") + number(spec.min->value) + unit;
  if (spec.max) return (spec.max->inclusive ? "<= " : "< ") + number(spec.max->value) + unit;
  return "any " + type_name(spec.type);
}

std::string range_problem(const ParameterSpec& spec, const ParameterValue& v) {
  if (spec.type == ParameterType::string) {
    const auto& s = std::get<std::string>(v);
    if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
      return "is not allowed: expected " + admissible_range(spec);
    return "";
  }
  if (spec.type == ParameterType::boolean) return "";
  const double x = spec.type == ParameterType::real ? std::get<double>(v) : double(std::get<long long>(v));
  const bool low_ok = !spec.min || (spec.min->inclusive ? x >= spec.min->value : x > spec.min->value);
  const bool high_ok = !spec.max || (spec.max->inclusive ? x <= spec.max->value : x < spec.max->value);
  if (!(low_ok && high_ok) || x != x) return "is out of range: expected " + admissible_range(spec);
  return "";
}

std::string format_value(const ParameterValue& v) {
  if (const auto* d = std::get_if<double>(&v)) {
    std::string s = number(*d);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep TOML float type
    return s;
  }
  if (const auto* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  std::string out = "\"";
  for (char c : std::get<std::string>(v)) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace wtsim::io
