#include "host/shape/image.hpp"

namespace host {
namespace shape {

GreyImage luma_of(const RgbImage& image) {
  GreyImage grey;
  grey.width = image.width;
  grey.height = image.height;
  grey.value.resize(static_cast<size_t>(image.width) * image.height);
  const uint8_t* p = image.rgb.data();
  for (size_t i = 0; i < grey.value.size(); ++i, p += 3)
    grey.value[i] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8);
  return grey;
}

}  // namespace shape
}  // namespace host
