// The simulated field (host/world/camera, field_raycast) rendered at the
// resolution of the 2010 robots' cameras for the shape-based vision: the
// classes' nominal RGB, optics' blur and seeded sensor noise, and the
// ground truth the tests and the bench compare with (the field lines'
// projections, the ball's centre and radius in the image).
#pragma once
#include <cstdint>
#include <vector>
#include "host/shape/gvg.hpp"
#include "host/shape/image.hpp"
#include "host/world/camera.hpp"

namespace host {
namespace shape {

struct ViewNoise {
  uint32_t seed = 1;
  double sigma = 4.0;  // Gaussian on each RGB byte
  bool blur = true;    // a 3x3 binomial kernel: the lens's spot, so edges are not single pixel steps
};

// VGA: a 64-degree pinhole (f = 512 px), or the equidistant fish-eye with
// its 180-degree image circle inscribed in the frame's height (fig. 11.8).
world::CameraIntrinsics vga_pinhole();
world::CameraIntrinsics vga_fisheye();

RgbImage render_view(const world::CameraIntrinsics& k, const world::CameraPose& pose, const world::CameraScene& scene,
                     const ViewNoise& noise = {});

// Each field line's centre line (FieldGeometry::lines() and the centre
// circle) projected, as polylines of points a centimetre apart on the
// field, only the parts in front of the camera and in the image.
std::vector<std::vector<Point2>> projected_lines(const world::CameraIntrinsics& k, const world::CameraPose& pose,
                                                 const world::FieldGeometry& geometry);
// The distance of p to the nearest of those polylines, pixels.
double distance_to_lines(const std::vector<std::vector<Point2>>& lines, Point2 p);

// The ball's silhouette: its centre's projection and the mean distance of
// its limb's projection from it; false if it is not in front of the camera.
bool ball_in_image(const world::CameraIntrinsics& k, const world::CameraPose& pose, const world::CameraScene& scene,
                   Point2& centre, double& radius_px);

// The horizon's top-most row (the over-horizon skip's input), the row of a
// point far away on the carpet straight ahead, minus a margin.
int horizon_row(const world::CameraIntrinsics& k, const world::CameraPose& pose);

}  // namespace shape
}  // namespace host
