// The panel thread: the CM5's five buttons and seven LEDs (boards/cm5) as
// comm/panel's masks, sampled every kPanelPeriodMs; the panel logic
// debounces (20 ms) and acts once a press.
#include "board.hpp"
#include "cm5_os/os/event.hpp"
#include "cm5_os/os/scheduler.hpp"
#include "robot.hpp"

namespace image {

namespace {

// Bit n: panel button n (comm::PanelButton) is pressed (its pin low).
uint8_t buttons_pressed() {
  uint8_t pressed = 0;
  if (!board::ButtonStart::read()) pressed |= 1u << comm::kButtonStart;
  if (!board::ButtonDown::read()) pressed |= 1u << comm::kButtonStop;
  if (!board::ButtonUp::read()) pressed |= 1u << comm::kButtonRole;
  if (!board::ButtonLeft::read()) pressed |= 1u << comm::kButtonTeam;
  if (!board::ButtonRight::read()) pressed |= 1u << comm::kButtonStrategy;
  return pressed;
}

// LED n (comm::PanelLed) is PCn, lit low.
template <class Led>
void show(uint8_t lit, comm::PanelLed led) {
  if (lit & (1u << led)) Led::clear();
  else Led::set();
}

void show_leds(uint8_t lit) {
  show<board::LedPower>(lit, comm::kLedAlive);
  show<board::LedTxd>(lit, comm::kLedPlaying);
  show<board::LedRxd>(lit, comm::kLedTeam);
  show<board::LedAux>(lit, comm::kLedRole0);
  show<board::LedManage>(lit, comm::kLedRole1);
  show<board::LedProgram>(lit, comm::kLedBall);
  show<board::LedPlay>(lit, comm::kLedFallen);
}

}  // namespace

void panel_thread(void*) {
  Robot& r = robot();
  os::wait(r.ready, os::kForever);
  board::ButtonStart::pull_up();
  board::ButtonUp::pull_up();
  board::ButtonDown::pull_up();
  board::ButtonLeft::pull_up();
  board::ButtonRight::pull_up();
  show_leds(0);
  board::LedPower::output();
  board::LedTxd::output();
  board::LedRxd::output();
  board::LedAux::output();
  board::LedManage::output();
  board::LedProgram::output();
  board::LedPlay::output();
  for (;;) {
    const uint8_t pressed = buttons_pressed();
    os::lock(r.mutex);
    // ROLE steps on from the running role (the terminal may have set it),
    // unless a press is being held: presses between planner steps count.
    if (r.panel.stable == 0) r.panel.role = csbp::role_status(r.planner.role).scenario;
    comm::panel_sample(r.panel, pressed, kPanelPeriodMs, r.world, r.planner);
    const uint8_t lit = comm::panel_leds(r.panel, r.world, r.planner);
    os::unlock(r.mutex);
    show_leds(lit);
    os::sleep(kPanelPeriodMs);
  }
}

}  // namespace image
