// Vision blobs post-processed into field objects (thesis 4.2.1): the
// vision module reports up to 16 coloured regions a frame (vision_fw's
// RegionResult: class, pixels, centroid, bounding box); here they become
// the ball, the two goals (with their posts where an edge is in view), the
// two landmark poles and a goal keeper. The thesis's two rules:
//   - "a pole was distinguished from a goal by checking whether the color
//     blobs of yellow and blue were vertically overlapping each other";
//   - "a goal separated into two parts with a goal keeper in the middle was
//     merged and the goal keeper was identified".
// Bearings are in the robot's frame (0 ahead, positive to the left), rad.
#pragma once
#include <stdint.h>
#include "field_map.hpp"
#include "vision_fw/regions.hpp"

namespace world {

// Where the camera looks, enough to turn pixels into angles (pinhole; the
// CM5's robots had one, docs/world_model.md).
struct CameraGeometry {
  float focal_px;    // 128: a 64 degree horizontal field of view over 160 px
  float cx, cy;      // principal point, 80, 60
  float height_m;    // above the carpet
  float pitch_down;  // rad, the optical axis below the horizontal
  float pan;         // rad, the head's yaw against the trunk (left positive)
};
CameraGeometry default_camera_geometry();

// The bearing (robot frame) of image point (u, v), continuous coordinates
// (pixel x covers [x, x+1)). The camera is pitched, so the row matters: the
// ray f x + (cx - u) y + (cy - v) z of the camera, turned down by the
// pitch, points at atan2(cx - u, f cos(pitch) + (cy - v) sin(pitch)).
float pixel_bearing(const CameraGeometry& camera, float u, float v);
// The distance along the ground to a point seen at image row v whose
// height is point_height_m; a negative value when the row is at or above
// the horizon (no ground point).
float row_ground_distance(const CameraGeometry& camera, float v, float point_height_m);

struct BallSighting {
  bool seen;
  float bearing, distance;  // distance < 0: seen, but above the horizon
};

struct GoalSighting {
  bool seen;
  float centre_bearing;
  bool left_post_seen, right_post_seen;  // the blob's edge is not the image's
  float left_post_bearing, right_post_bearing;
  bool keeper_seen;  // the goal came in two parts: the gap between them
  float keeper_bearing;
};

struct PoleSighting {
  bool seen;
  float bearing;
};

enum GoalColour : uint8_t { kYellowGoalIndex, kBlueGoalIndex };
enum PoleKind : uint8_t { kPoleYellowBottom, kPoleBlueBottom };  // YBY at +y, BYB at -y

struct Percept {
  BallSighting ball;
  GoalSighting goal[2];  // GoalColour
  PoleSighting pole[2];  // PoleKind
};

struct PerceptSettings {
  uint16_t min_ball_pixels;  // smaller orange regions are noise
  uint16_t min_goal_pixels;  // yellow and blue
  uint16_t min_keeper_pixels;
};
PerceptSettings default_percept_settings();

// The field objects of one frame's regions. Regions of other classes are
// ignored, except black ones for the keeper.
void find_objects(const vision_fw::RegionResult* regions, uint8_t count, const CameraGeometry& camera,
                  const PerceptSettings& settings, Percept& out);

}  // namespace world
