#pragma once
// FigurePreset: the registry of the figure presets, declared once — every name a figure may ask
// for, the geometry that has it, and whether it is a still, moves and draws the links. The
// pipeline makes each preset's scene or motion under these names; docs/spec.md tabulates them.
#include <span>
#include <string_view>

namespace screwmesh::figures {

// The presets' names, for the code that makes them and the code that asks for them.
namespace presets {
inline constexpr const char* perez_gracia_fig2_6 = "perez-gracia-fig2.6";
inline constexpr const char* perez_gracia_fig3_1 = "perez-gracia-fig3.1";
inline constexpr const char* perez_gracia_fig3_2 = "perez-gracia-fig3.2";
inline constexpr const char* perez_gracia_fig4_5 = "perez-gracia-fig4.5";
inline constexpr const char* tetrahedron = "tetrahedron";  // Fig. 4.5's older name
inline constexpr const char* perez_gracia_fig6_1 = "perez-gracia-fig6.1";
inline constexpr const char* perez_gracia_fig6_2 = "perez-gracia-fig6.2";
inline constexpr const char* perez_gracia_fig6_4 = "perez-gracia-fig6.4";
inline constexpr const char* bennett_linkage = "bennett-linkage";  // Figs. 6.2 / 6.4's older name
inline constexpr const char* perez_gracia_fig6_3 = "perez-gracia-fig6.3";
inline constexpr const char* cylindroid = "cylindroid";  // each geometry's own cylindroid figure
inline constexpr const char* perez_gracia_fig6_5 = "perez-gracia-fig6.5";
inline constexpr const char* bennett_motion = "bennett-motion";
inline constexpr const char* ramahi_tokad_fig2 = "ramahi-tokad-fig2";
inline constexpr const char* parts = "parts";  // every solid of the job as exported
}  // namespace presets

// The geometry a preset is drawn from, one bit each: what a task computes, in figures' words
// (figures sits below the pipeline and knows no tasks).
enum class PresetSource : unsigned {
  finite_screw_cylindroid = 1u << 0,  // a line's displacement (Ramahi-Tokad)
  two_screw_cylindroid = 1u << 1,     // two screws (Perez Gracia ch. 3)
  bennett_linkage = 1u << 2,          // a three-position synthesis: the linkage and its cylindroid
};

// One preset of the registry.
struct FigurePreset {
  const char* name;
  unsigned sources;          // PresetSource bits: the geometries whose models have this preset
  bool still;                // renders as one image
  bool moves;                // has a motion: `frames` render an image sequence of it
  bool shows_links;          // draws the linkage's links, which are then made even when no solid asks
  bool job_parts = false;    // draws the job's solids as exported, not a scene of its own
  // Whether a model of geometry `s` has this preset.
  constexpr bool of(PresetSource s) const { return (sources & unsigned(s)) != 0; }
};

// Every preset, in docs/spec.md's order.
std::span<const FigurePreset> figure_presets();
// The preset named `name`, or nullptr when no preset is.
const FigurePreset* find_figure_preset(std::string_view name);

}  // namespace screwmesh::figures
