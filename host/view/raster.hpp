// A small software renderer for the viewer: a pinhole camera, triangles
// with a z-buffer, flat shading by one directional light. No GPU, no
// window: it runs headless and in tests, and its pixels can be checked.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace host {
namespace view {

struct Colour {
  uint8_t r = 0, g = 0, b = 0;
};
inline bool operator==(Colour a, Colour b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

struct Image {
  int width = 0, height = 0;
  std::vector<Colour> pixels;  // row-major, top row first
  Image() = default;
  Image(int w, int h, Colour fill) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  Colour& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  Colour at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// A camera at `eye` looking at `target`, z up, `fov_deg` the vertical field of view.
struct ViewCamera {
  double eye[3] = {2, -2, 1.5};
  double target[3] = {0, 0, 0.3};
  double fov_deg = 45;
};

class Raster {
 public:
  Raster(int width, int height, const ViewCamera& camera, Colour background);

  // The pixel a world point lands on; false behind the camera.
  bool project(const double p[3], double& u, double& v) const;
  // A triangle, shaded by its normal against the light (either side lit).
  void triangle(const double a[3], const double b[3], const double c[3], Colour colour);
  // A box: centre, row-major rotation (world from box), edge lengths.
  void box(const double centre[3], const double rotation[9], const double size[3], Colour colour);
  // A sphere as a latitude-longitude mesh.
  void sphere(const double centre[3], double radius, Colour colour);
  // A flat quad on z = height given its four corners' x, y in order.
  void ground_quad(const double xy[8], double height, Colour colour);

  const Image& image() const { return image_; }
  Image& image() { return image_; }

 private:
  void fill(const double* screen /* 3 x (u, v, 1/z) */, Colour colour);

  Image image_;
  std::vector<float> inv_depth_;  // 1/z of the nearest surface so far, 0 = none
  double eye_[3], right_[3], up_[3], forward_[3];
  double focal_px_;
};

// 2-D drawing on an image, for insets and overlays.
void draw_rectangle(Image& image, int x0, int y0, int x1, int y1, Colour colour);  // outline, clipped
void blit_scaled(Image& target, const Image& source, int x, int y, int scale);

}  // namespace view
}  // namespace host
