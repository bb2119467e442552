#pragma once
// Case file -> the head-chute design input: picks the ore, sample and liner named by `design`,
// characterises the ore, takes the liner's critical angle from the liner-angle study, and builds
// the belt load and pulley from `conveyor`. Shared by `chute design` and `chute trajectory`.

#include "app/case_file.h"
#include "design/rock_box/rock_box_design.h"

#include <string>
#include <vector>

namespace chute::app {

struct DesignContext {
  design::HeadChuteInput input;
  std::string ore, liner;
  std::optional<double> liner_thickness; ///< liners[j].thickness of the design's liner [m]
  double moisture_content = 0.0;
  std::optional<design::LinerAngleRow> liner_row; ///< the critical-angle row used
  std::optional<design::BeltRow> carry_back;      ///< with conveyor.belt_liner
  design::RockBoxDesignInput rock_box;            ///< the rock-box alternative
  std::vector<std::string> notes;
  /// The liner-angle study the critical angle came from (its input points into the case file's
  /// material, which must outlive the context): the design under uncertainty samples its rows.
  design::LinerAngleInput liner_angle_input;
  design::LinerAngleStudy study;
};

/// Throws InputError naming the missing or contradictory key.
DesignContext design_context(const CaseFile& c);

/// The case's liner-angle study input at `settings` (`chute liner-angle`: the liner_angle
/// section): the liners' installed angles, the residual-mass tests, every ore characterised (the
/// input points into the case file's material, which must outlive it). InputError naming the key
/// for a bad value.
design::LinerAngleInput liner_angle_input(const CaseFile& c,
                                          const design::LinerAngleSettings& settings);

/// The ore's sample at `moisture_content`, else its wettest (the stickiest case); InputError
/// naming `key` when no sample has that moisture content.
std::size_t select_sample(const design::Ore& ore, std::optional<double> moisture_content,
                          const std::string& key);

/// Throws NoSolution when the design has no chute to `verb` ("mesh", "verify"): the burden is
/// carried back, or a failed search's least-bad candidate never reached a deflector or a spoon
/// (the message names the first constraint not met).
void require_built_chute(const design::HeadChuteDesign& d, const char* verb);

} // namespace chute::app
