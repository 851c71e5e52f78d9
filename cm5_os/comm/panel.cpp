#include "panel.hpp"

#include "cm5_os/csbp/ids.hpp"
#include "cm5_os/csbp/role_layer.hpp"

namespace comm {

void panel_init(Panel& panel) {
  panel.stable = 0;
  for (uint8_t& h : panel.held_ms) h = 0;
  panel.role = 0;
  panel.now_ms = 0;
}

namespace {

void act(Panel& panel, uint8_t button, world::WorldModel& world, csbp::Planner& planner) {
  world::GameState& game = world.game;
  const bool playing = game.phase == world::GamePhase::kPlaying;
  switch (button) {
    case kButtonStart:
      game.phase = world::GamePhase::kPlaying;
      break;
    case kButtonStop:
      game.phase = world::GamePhase::kStopped;
      break;
    case kButtonRole:  // from the one the button chose last: presses between planner steps count
      panel.role = static_cast<uint8_t>((panel.role + 1) % csbp::kRoleCount);
      csbp::switch_role(planner.role, panel.role);
      break;
    case kButtonTeam:
      if (!playing) game.team = static_cast<uint8_t>(game.team ^ 1);
      break;
    case kButtonStrategy:
      if (!playing) game.strategy = static_cast<uint8_t>((game.strategy + 1) % csbp::kStrategyCount);
      break;
    default:
      break;
  }
}

}  // namespace

uint8_t panel_sample(Panel& panel, uint8_t pressed, uint8_t dt_ms, world::WorldModel& world, csbp::Planner& planner) {
  panel.now_ms += dt_ms;
  uint8_t acted = 0;
  for (uint8_t b = 0; b < kButtonCount; ++b) {
    const uint8_t bit = static_cast<uint8_t>(1u << b);
    if (!(pressed & bit)) {
      panel.held_ms[b] = 0;
      panel.stable &= static_cast<uint8_t>(~bit);
      continue;
    }
    const uint16_t held = static_cast<uint16_t>(panel.held_ms[b] + dt_ms);
    panel.held_ms[b] = held > 255 ? 255 : static_cast<uint8_t>(held);
    if (!(panel.stable & bit) && panel.held_ms[b] >= kDebounceMs) {
      panel.stable |= bit;
      act(panel, b, world, planner);
      acted |= bit;
    }
  }
  return acted;
}

uint8_t panel_leds(const Panel& panel, const world::WorldModel& world, const csbp::Planner& planner) {
  const uint8_t role = csbp::role_status(planner.role).scenario;
  uint8_t leds = 0;
  if ((panel.now_ms / 500) % 2 == 0) leds |= 1u << kLedAlive;
  if (world.game.phase == world::GamePhase::kPlaying) leds |= 1u << kLedPlaying;
  if (world.game.team == 1) leds |= 1u << kLedTeam;
  if (role & 1) leds |= 1u << kLedRole0;
  if (role & 2) leds |= 1u << kLedRole1;
  if (world.ball.known) leds |= 1u << kLedBall;
  if (world.posture != world::Posture::kUpright) leds |= 1u << kLedFallen;
  return leds;
}

}  // namespace comm
