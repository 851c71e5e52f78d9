#include "percept.hpp"

#include <math.h>

#include "vision_fw/colour_lut.hpp"

namespace world {

using vision_fw::RegionResult;

CameraGeometry default_camera_geometry() { return CameraGeometry{128.0f, 80.0f, 60.0f, 0.5f, 0.35f, 0.0f}; }

PerceptSettings default_percept_settings() { return PerceptSettings{4, 12, 20}; }

float pixel_bearing(const CameraGeometry& camera, float u, float v) {
  const float forward = camera.focal_px * cosf(camera.pitch_down) + (camera.cy - v) * sinf(camera.pitch_down);
  return wrap_angle(camera.pan + atan2f(camera.cx - u, forward));  // find_objects: View::bearing, the same
}

float row_ground_distance(const CameraGeometry& camera, float v, float point_height_m) {
  const float depression = camera.pitch_down + atan2f(v - camera.cy, camera.focal_px);
  if (depression < 0.01f) return -1.0f;
  return (camera.height_m - point_height_m) / tanf(depression);
}

namespace {

constexpr float kBallRadius = 0.0325f;

// The camera with its pitch's cosine and sine worked out once a frame
// (soft float: each is some 1,500 cycles on the ATmega128).
struct View {
  const CameraGeometry& camera;
  float cos_pitch, sin_pitch;
  float bearing(float u, float v) const {
    return wrap_angle(camera.pan + atan2f(camera.cx - u, camera.focal_px * cos_pitch + (camera.cy - v) * sin_pitch));
  }
};

struct Box {
  uint8_t x_min, x_max, y_min, y_max;
};

Box box_of(const RegionResult& r) { return Box{r.x_min, r.x_max, r.y_min, r.y_max}; }

void grow(Box& box, const RegionResult& r) {
  if (r.x_min < box.x_min) box.x_min = r.x_min;
  if (r.x_max > box.x_max) box.x_max = r.x_max;
  if (r.y_min < box.y_min) box.y_min = r.y_min;
  if (r.y_max > box.y_max) box.y_max = r.y_max;
}

int overlap(uint8_t lo_a, uint8_t hi_a, uint8_t lo_b, uint8_t hi_b) {
  const int lo = lo_a > lo_b ? lo_a : lo_b, hi = hi_a < hi_b ? hi_a : hi_b;
  return hi - lo + 1;  // <= 0: apart
}

bool is_goal_colour(uint8_t object) { return object == vision_fw::kYellow || object == vision_fw::kBlue; }

// A yellow or blue region stacked on the group's box: most of its width
// over or under the box, with at most a few rows between them.
bool stacks_on(const Box& group, const RegionResult& r) {
  const int width = r.x_max - r.x_min + 1;
  if (2 * overlap(group.x_min, group.x_max, r.x_min, r.x_max) < width) return false;
  const int height = r.y_max - r.y_min + 1;
  const int tolerance = 2 + height / 4;
  const int gap = r.y_min > group.y_max ? r.y_min - group.y_max - 1
                : group.y_min > r.y_max ? group.y_min - r.y_max - 1 : 0;
  return gap <= tolerance;
}

// Poles: groups of yellow and blue regions stacked on each other that hold
// both colours. Marks their regions used.
void find_poles(const RegionResult* regions, uint8_t count, const View& view, uint16_t min_pixels,
                uint16_t& used, Percept& out) {
  for (uint8_t seed = 0; seed < count; ++seed) {
    if ((used >> seed & 1) || !is_goal_colour(regions[seed].object) || regions[seed].pixels < min_pixels) continue;
    uint16_t members = static_cast<uint16_t>(1u << seed);
    uint8_t colours = static_cast<uint8_t>(1u << regions[seed].object);
    Box box = box_of(regions[seed]);
    for (bool grew = true; grew;) {
      grew = false;
      for (uint8_t k = 0; k < count; ++k) {
        if ((used >> k & 1) || (members >> k & 1) || !is_goal_colour(regions[k].object) ||
            regions[k].pixels < min_pixels || !stacks_on(box, regions[k]))
          continue;
        members = static_cast<uint16_t>(members | 1u << k);
        colours = static_cast<uint8_t>(colours | 1u << regions[k].object);
        grow(box, regions[k]);
        grew = true;
      }
    }
    const uint8_t both = static_cast<uint8_t>(1u << vision_fw::kYellow | 1u << vision_fw::kBlue);
    if (colours != both) continue;
    uint8_t bottom = seed;
    for (uint8_t k = 0; k < count; ++k)
      if ((members >> k & 1) && regions[k].y_max > regions[bottom].y_max) bottom = k;
    PoleSighting& pole = out.pole[regions[bottom].object == vision_fw::kYellow ? kPoleYellowBottom : kPoleBlueBottom];
    pole.seen = true;
    pole.bearing = view.bearing((box.x_min + box.x_max + 1) * 0.5f, (box.y_min + box.y_max + 1) * 0.5f);
    used = static_cast<uint16_t>(used | members);
  }
}

// The goal of one colour: its largest region and the others of its colour
// beside it (rows overlapping by half the smaller height) merged; the widest
// gap between the parts is where the keeper stands.
void find_goal(const RegionResult* regions, uint8_t count, const View& view,
               const PerceptSettings& settings, uint8_t colour, uint16_t& used, GoalSighting& goal) {
  int8_t largest = -1;
  for (uint8_t k = 0; k < count; ++k)
    if (!(used >> k & 1) && regions[k].object == colour && regions[k].pixels >= settings.min_goal_pixels &&
        (largest < 0 || regions[k].pixels > regions[largest].pixels))
      largest = static_cast<int8_t>(k);
  if (largest < 0) return;
  const RegionResult& main = regions[largest];
  uint16_t parts = static_cast<uint16_t>(1u << largest);
  Box box = box_of(main);
  for (uint8_t k = 0; k < count; ++k) {
    const RegionResult& r = regions[k];
    if ((used >> k & 1) || k == largest || r.object != colour || r.pixels < settings.min_goal_pixels) continue;
    const int smaller = (r.y_max - r.y_min) < (main.y_max - main.y_min) ? r.y_max - r.y_min + 1 : main.y_max - main.y_min + 1;
    if (2 * overlap(main.y_min, main.y_max, r.y_min, r.y_max) < smaller) continue;
    parts = static_cast<uint16_t>(parts | 1u << k);
    grow(box, r);
  }
  used = static_cast<uint16_t>(used | parts);
  goal.seen = true;
  // A pitched pinhole spreads a vertical post the most at its top (the
  // crossbar's row), where the box's side columns come from.
  const float top = box.y_min + 0.5f;
  goal.centre_bearing = view.bearing((box.x_min + box.x_max + 1) * 0.5f, top);
  goal.left_post_seen = box.x_min > 0;
  goal.right_post_seen = box.x_max < vision_fw::kImageWidth - 1;
  // A box under a third as wide as it is tall is one post seen alone
  // (close to the goal, or from its side): its edges are not the two
  // posts, and which post it is cannot be told (found in robot_sim's
  // attacker runs, where taking it for both threw the EKF off).
  if (3 * (box.x_max - box.x_min + 1) < box.y_max - box.y_min + 1) goal.left_post_seen = goal.right_post_seen = false;
  goal.left_post_bearing = view.bearing(box.x_min, top);
  goal.right_post_bearing = view.bearing(box.x_max + 1.0f, top);
  // The widest gap: for each part, the columns from its right edge to the
  // nearest part's left edge beyond it.
  int gap_from = -1, gap_to = -1;
  for (uint8_t a = 0; a < count; ++a) {
    if (!(parts >> a & 1)) continue;
    int next = 256;
    for (uint8_t b = 0; b < count; ++b)
      if ((parts >> b & 1) && regions[b].x_min > regions[a].x_max && regions[b].x_min < next) next = regions[b].x_min;
    if (next < 256 && next - regions[a].x_max - 1 > gap_to - gap_from) {
      gap_from = regions[a].x_max + 1;
      gap_to = next;
    }
  }
  if (gap_from < 0 || gap_to <= gap_from) return;
  goal.keeper_seen = true;
  float keeper_u = (gap_from + gap_to) * 0.5f, keeper_v = (box.y_min + box.y_max + 1) * 0.5f;
  for (uint8_t k = 0; k < count; ++k) {
    const RegionResult& r = regions[k];
    if (r.object == vision_fw::kBlack && r.pixels >= settings.min_keeper_pixels && r.centroid_x >= gap_from &&
        r.centroid_x < gap_to) {
      keeper_u = r.centroid_x + 0.5f;
      keeper_v = r.centroid_y + 0.5f;
      break;
    }
  }
  goal.keeper_bearing = view.bearing(keeper_u, keeper_v);
}

// Thesis 4.2.1's post-processing, "using existing logical relations": a
// ball's region is round: its box no more than twice as long as it is
// wide (plus a pixel), a third of the box filled. Where a pair of pixels
// straddles yellow and green, the mixed chroma reads orange (docs/camera.md):
// a post's or a pole's edge leaves a one- or two-pixel-wide orange streak,
// which is no ball. A box cut by the image's edge may be flatter.
bool round_region(const RegionResult& r) {
  const uint16_t w = static_cast<uint16_t>(r.x_max - r.x_min + 1), h = static_cast<uint16_t>(r.y_max - r.y_min + 1);
  const bool cut = r.x_min == 0 || r.y_min == 0 || r.x_max >= 159 || r.y_max >= 119;
  const uint16_t long_side = w > h ? w : h, short_side = w > h ? h : w;
  if (!cut && long_side > 2 * short_side + 1) return false;
  return 3u * r.pixels >= static_cast<uint32_t>(w) * h;
}

// The same mixing leaves small orange specks of a few pixels on the corners
// of yellow blobs (a pole's segments, a goal's posts): a small orange region
// touching a yellow region's box is taken for one. The price: a ball of
// fewer than kFringeMaxPixels (beyond about 1.6 m) right in front of a
// yellow goal is not seen until the robot is nearer.
constexpr uint16_t kFringeMaxPixels = 20;
bool yellow_fringe(const RegionResult* regions, uint8_t count, const RegionResult& r) {
  if (r.pixels >= kFringeMaxPixels) return false;
  for (uint8_t k = 0; k < count; ++k) {
    const RegionResult& y = regions[k];
    if (y.object != vision_fw::kYellow) continue;
    if (r.x_max + 1 >= y.x_min && r.x_min <= y.x_max + 1 && r.y_max + 1 >= y.y_min && r.y_min <= y.y_max + 1)
      return true;
  }
  return false;
}

void find_ball(const RegionResult* regions, uint8_t count, const View& view, uint16_t min_pixels,
               BallSighting& ball) {
  int8_t largest = -1;
  for (uint8_t k = 0; k < count; ++k)
    if (regions[k].object == vision_fw::kOrange && regions[k].pixels >= min_pixels && round_region(regions[k]) &&
        !yellow_fringe(regions, count, regions[k]) &&
        (largest < 0 || regions[k].pixels > regions[largest].pixels))
      largest = static_cast<int8_t>(k);
  if (largest < 0) return;
  const RegionResult& r = regions[largest];
  ball.seen = true;
  ball.bearing = view.bearing(r.centroid_x + 0.5f, r.centroid_y + 0.5f);
  // The centroid is the ball's centre: its ground distance at the centre's height.
  ball.distance = row_ground_distance(view.camera, r.centroid_y + 0.5f, kBallRadius);
}

}  // namespace

void find_objects(const RegionResult* regions, uint8_t count, const CameraGeometry& camera,
                  const PerceptSettings& settings, Percept& out) {
  out = Percept{};
  if (count > vision_fw::kMaxResults) count = vision_fw::kMaxResults;
  uint16_t used = 0;
  const View view{camera, cosf(camera.pitch_down), sinf(camera.pitch_down)};
  find_ball(regions, count, view, settings.min_ball_pixels, out.ball);
  find_poles(regions, count, view, settings.min_goal_pixels / 4 + 1, used, out);
  find_goal(regions, count, view, settings, vision_fw::kYellow, used, out.goal[kYellowGoalIndex]);
  find_goal(regions, count, view, settings, vision_fw::kBlue, used, out.goal[kBlueGoalIndex]);
}

}  // namespace world
