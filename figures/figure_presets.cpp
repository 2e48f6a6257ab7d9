#include "screwmesh/figures/figure_presets.h"

#include <algorithm>
#include <iterator>

namespace screwmesh::figures {

namespace {

constexpr unsigned kFsc = unsigned(PresetSource::finite_screw_cylindroid);
constexpr unsigned kTwoScrew = unsigned(PresetSource::two_screw_cylindroid);
constexpr unsigned kBennett = unsigned(PresetSource::bennett_linkage);

// The table of docs/spec.md "Figure presets". The moving ones are the linkage through its cycle;
// a Fig. 6.2 / 6.4 still is its assembly pose.
constexpr FigurePreset kPresets[] = {
    // name, sources, still, moves, shows_links
    {presets::perez_gracia_fig2_6, kBennett, true, false, false},
    {presets::perez_gracia_fig3_1, kBennett | kTwoScrew, true, false, false},
    {presets::perez_gracia_fig3_2, kBennett | kTwoScrew, true, false, false},
    {presets::perez_gracia_fig4_5, kBennett, true, false, false},
    {presets::tetrahedron, kBennett, true, false, false},
    {presets::perez_gracia_fig6_1, kBennett, true, false, false},
    {presets::perez_gracia_fig6_2, kBennett, true, true, true},
    {presets::perez_gracia_fig6_4, kBennett, true, true, true},
    {presets::bennett_linkage, kBennett, true, true, true},
    {presets::perez_gracia_fig6_3, kBennett, true, false, false},
    {presets::cylindroid, kBennett | kTwoScrew | kFsc, true, false, false},
    {presets::perez_gracia_fig6_5, kBennett, true, false, true},
    {presets::bennett_motion, kBennett, false, true, true},
    {presets::ramahi_tokad_fig2, kFsc, true, false, false},
    {presets::parts, kBennett | kTwoScrew | kFsc, true, false, false, /*job_parts=*/true},
};

}  // namespace

std::span<const FigurePreset> figure_presets() { return kPresets; }

const FigurePreset* find_figure_preset(std::string_view name) {
  const auto it = std::find_if(std::begin(kPresets), std::end(kPresets),
                               [&](const FigurePreset& p) { return name == p.name; });
  return it == std::end(kPresets) ? nullptr : &*it;
}

}  // namespace screwmesh::figures
