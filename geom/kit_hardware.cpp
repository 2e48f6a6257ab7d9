// ISO 4762 / 273 / 7089 / 10511 sizes of the kit's hardware (kit_hardware.h).
#include "screwmesh/geom/kit_hardware.h"

#include <array>

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"

namespace screwmesh::geom {

KitHardware kit_hardware(std::string_view size) {
  // size, d, hole (medium), head d_k, head k, washer d2, washer h, nut e, nut h, pitch
  static const std::array<KitHardware, 4> table{{
      {"M2.5", 2.5, 2.9, 4.5, 2.5, 6.0, 0.5, 5.45, 3.8, 0.45},
      {"M3", 3.0, 3.4, 5.5, 3.0, 7.0, 0.5, 6.01, 4.0, 0.5},
      {"M4", 4.0, 4.5, 7.0, 4.0, 9.0, 0.8, 7.66, 5.0, 0.7},
      {"M5", 5.0, 5.5, 8.5, 5.0, 10.0, 1.0, 8.79, 5.0, 0.8},
  }};
  for (const KitHardware& h : table)
    if (h.size == size) return h;
  throw core::InputError("kit_screw", "\"" + std::string(size) + "\" is not one of M2.5, M3, M4, M5");
}

double screw_length(const KitHardware& h, double grip) {
  static const std::array<double, 16> lengths{6, 8, 10, 12, 16, 20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70};
  const double need = grip + 3 * h.washer_thickness + h.nut_height + 2 * h.pitch;
  for (const double l : lengths)
    if (l >= need) return l;
  throw core::InputError("kit_screw", "the joints need a " + core::short_number(need) + " mm " + h.size +
                                          " screw, longer than ISO 4762's 70 mm");
}

}  // namespace screwmesh::geom
