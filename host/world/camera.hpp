// The simulated camera of the vision module (thesis 10.1, 10.2): the
// robot's view of the field (field.hpp's geometry as data) rendered by one
// ray a pixel at the camera's QQVGA 160x120, then the 4:2:2 YCrCb stream as
// the ATmega8's port sees it: the 4 MSBs of each byte, Y per pixel, Cr and
// Cb shared by each pixel pair, with seeded noise on every sample.
//
// Camera frame: x forward (the head's +x, the optical axis), y left, z up.
// Image: u right, v down, pixel (u, v) covers [u, u+1) x [v, v+1), so its
// centre is (u + 0.5, v + 0.5) and the principal point is (80, 60).
// docs/camera.md gives the model, the intrinsics and the colours.
#pragma once
#include <cstdint>
#include <vector>
#include "host/world/field.hpp"

namespace host {
namespace world {

enum class Lens {
  kPinhole,   // r = f tan(theta): an OV-series sensor with its standard lens
  kFisheye,   // r = f theta (equidistant): the wide-angle lens of the 2008-2009 robots
};

struct CameraIntrinsics {
  int width = 160, height = 120;
  Lens lens = Lens::kPinhole;
  // Horizontal field of view, edge to edge of the image. Pinhole: 64 deg
  // (f = 128 px); fish-eye: 160 deg (f = 57.3 px), its image circle of
  // radius f pi/2 fills the width, the corners outside it are black.
  double horizontal_fov_deg = 64.0;
  double focal_px() const;  // from the field of view and the lens
  double cx() const { return width / 2.0; }
  double cy() const { return height / 2.0; }
};

CameraIntrinsics pinhole_camera();
CameraIntrinsics fisheye_camera();

struct CameraPose {
  double position[3];  // world, m
  double rotation[9];  // row-major, world from camera (columns: camera x, y, z in world)
};

// A camera at `position` looking along the azimuth `yaw` (about z, 0 = +x)
// tilted down by `pitch_down` (rad).
CameraPose camera_looking(double x, double y, double z, double yaw_rad, double pitch_down_rad);

// A box in the scene that is not the field's: another robot's body (a
// match: robot_sim --match), in one of vision_fw's classes (black, or a
// team's cyan or magenta marker, thesis table 10.2).
struct SceneBox {
  double centre[3];    // world, m
  double rotation[9];  // row-major, world from box
  double half[3];      // half its size along its own axes, m
  uint8_t object;
  int group;           // whose: boxes of one robot come one after the other
};

// What is in the scene: the field, where the ball is (its centre), and
// other robots' bodies (none: the field alone).
struct CameraScene {
  FieldGeometry geometry;
  double ball[3] = {0.5, 0.0, 0.0325};
  std::vector<SceneBox> boxes;
};

// Pixel classes are vision_fw's object codes (vision_fw/colour_lut.hpp):
// background and the floor beyond the carpet are 0 (unknown); the
// fish-eye's corners outside its image circle are 6 (black).
struct CameraNoise {
  uint32_t seed = 1;
  double y_sigma = 2.0;       // 8-bit units, Gaussian, each sample
  double chroma_sigma = 2.0;  // on each shared Cr and Cb sample
};

struct CameraFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> truth;  // the true class of each pixel, row-major
  // The nominal BT.601 YCrCb of each pixel's class, no noise (a blurred
  // frame, camera_blur.hpp: the mean over the exposure, and truth the class
  // most of its sub-renders saw).
  std::vector<uint8_t> y, cr, cb;
  // The port's stream: per line 2 x width nibbles in the sensor's order
  // Cb0 Y0 Cr0 Y1 Cb2 Y2 Cr2 Y3 ... (the 4 MSBs of the noisy 8-bit samples).
  std::vector<uint8_t> stream;
  uint8_t class_at(int u, int v) const { return truth[static_cast<size_t>(v) * width + u]; }
  // The 12-bit colour code vision_fw looks up for pixel (u, v) of the stream:
  // its Y nibble and its pair's Cr and Cb nibbles.
  uint16_t code_at(int u, int v) const;
};

// The ray of pixel position (u, v) (continuous image coordinates) in camera
// axes, unit length; false outside the fish-eye's image circle.
bool pixel_ray(const CameraIntrinsics& k, double u, double v, double ray[3]);
// Where a world point lands, continuous image coordinates; false if it is
// behind the camera (pinhole) or outside the image circle (fish-eye).
bool project(const CameraIntrinsics& k, const CameraPose& pose, const double point[3], double& u, double& v);

// The true classes and nominal colours only (no stream).
CameraFrame render_truth(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene);
// The whole frame: truth, colours and the noisy 4:2:2 nibble stream.
CameraFrame render(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                   const CameraNoise& noise = {});
// The noisy 4:2:2 nibble stream of a frame's y, cr and cb (render's last
// step; camera_blur.hpp's after it averages the exposure's sub-renders).
void encode_stream(CameraFrame& frame, const CameraNoise& noise);

// The nominal RGB of each class as rendered (index: object code 0..8).
struct Rgb {
  uint8_t r, g, b;
};
Rgb nominal_rgb(uint8_t object);

}  // namespace world
}  // namespace host
