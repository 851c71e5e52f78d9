// Motion blur of the simulated camera (issue 4 item 5; thesis ch. 9: "there
// is a considerable amount of vibration which causes blurring and
// deformation of the objects"). The sensor integrates light over its
// exposure while the head and the ball move: the frame is the mean of N
// sub-renders (camera.hpp's render_truth) at the camera poses and ball
// positions of N instants spread over the exposure, averaged in the
// sensor's 8-bit YCrCb samples, and only then the noise and the 4-bit cut
// of the 4:2:2 stream (encode_stream). docs/camera.md, "Motion blur".
//
// Time: the frame is read out at the end of its exposure, so the pose and
// the scene given are those at the end, and sub-render i of N sits at
// t_i = -T + T (i + 0.5) / N (the midpoints of N equal slices: the mean is
// the exposure's integral by the midpoint rule; the mid-exposure instant
// is -T / 2). Poses and the ball move on from the end with constant
// velocities (ODE's at the end: host/world/robot_camera.hpp's exposure_of).
#pragma once
#include "host/world/camera.hpp"

namespace host {
namespace world {

// An OV6620-class sensor indoors: its automatic exposure in a lit hall at
// 19 frames a second (thesis 10.1). Ours, not from the thesis or a
// datasheet: docs/camera.md.
constexpr double kDefaultExposureS = 0.015;

// How the camera moves: its point's velocity (m/s) and its frame's angular
// velocity (rad/s), both in world axes.
struct CameraVelocity {
  double linear[3] = {0, 0, 0};
  double angular[3] = {0, 0, 0};
};

struct CameraExposure {
  double time_s = 0.0;  // T; 0: no blur, render() exactly
  CameraVelocity camera;
  double ball_velocity[3] = {0, 0, 0};  // m/s, world (the other robots' boxes stand still)
  // Sub-renders: `samples` if above 0, else adaptive: enough that nothing
  // moves more than `step_px` from one to the next, 1 to `max_samples`.
  // 2 px and 4: a walking robot's median 3.7 px of motion in 15 ms takes
  // 2 sub-renders, the cost (docs/camera.md, "Motion blur").
  int samples = 0;
  double step_px = 2.0;
  int max_samples = 4;
};

// The pose `dt` seconds after `pose` (dt < 0: before) at constant velocity:
// the position along `linear`, the rotation turned about `angular` by
// |angular| dt (Rodrigues). A zero velocity gives `pose` bit for bit.
CameraPose pose_at(const CameraPose& pose, const CameraVelocity& velocity, double dt);

// How far anything moves in the image over the exposure, px: the camera's
// rotation (f |w across the axis| + r_corner |w along it|) and translation
// (f |v| / the camera's height: the nearest carpet it can see) times T, or
// the ball's own track in the image if that is longer. An upper estimate,
// for the number of sub-renders.
double exposure_motion_px(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                          const CameraExposure& exposure);
// The sub-renders render_exposed makes: 1 when nothing moves.
int exposure_samples(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                     const CameraExposure& exposure);

// The frame exposed over `exposure` ending at `pose` and `scene`. T = 0 is
// render(k, pose, scene, noise) itself; one sub-render (nothing moves) is
// render at the mid-exposure pose (a still camera: the same frame).
CameraFrame render_exposed(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                           const CameraExposure& exposure, const CameraNoise& noise = {});

}  // namespace world
}  // namespace host
