// PNG files of the viewer's images (libpng's simplified API).
#pragma once
#include <string>
#include "host/view/raster.hpp"

namespace host {
namespace view {

// False, with the reason in `error`, when the file cannot be written.
bool write_png(const std::string& path, const Image& image, std::string& error);
// False, with the reason, when the file is no PNG libpng can read.
bool read_png(const std::string& path, Image& image, std::string& error);

}  // namespace view
}  // namespace host
