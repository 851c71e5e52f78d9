// The module's grid line on the host: grid_count_line (vision_fw/avr has
// the same counts and rows in assembly).
#include "grid.hpp"

namespace vision_fw {

void grid_module_line(GridHalfState& s, const uint8_t* classes) { grid_count_line(s, classes); }

}  // namespace vision_fw
