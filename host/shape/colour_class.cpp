#include "host/shape/colour_class.hpp"

namespace host {
namespace shape {

const char* colour_name(Colour c) {
  switch (c) {
    case Colour::kGreen: return "green";
    case Colour::kWhite: return "white";
    case Colour::kOrange: return "orange";
    case Colour::kYellow: return "yellow";
    case Colour::kBlue: return "blue";
    case Colour::kBlack: return "black";
    default: return "unknown";
  }
}

}  // namespace shape
}  // namespace host
