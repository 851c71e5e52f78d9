#include "scenario.hpp"

namespace csbp {

const char* reason_name(Reason reason) {
  switch (reason) {
    case Reason::kNone: return "none";
    case Reason::kSwitched: return "switched";
    case Reason::kTimeout: return "timeout";
    case Reason::kBallNotFound: return "ball not found";
    case Reason::kBallLost: return "ball lost";
    case Reason::kFell: return "fell";
    case Reason::kStillDown: return "still down";
    case Reason::kLowerFailed: return "lower layer failed";
    case Reason::kNotPlaying: return "not playing";
    default: return "?";
  }
}

void engine_init(Engine& engine, uint8_t idle_scenario) {
  engine = Engine{};
  engine.requested = kNoRequest;
  engine.status.scenario = idle_scenario;
  engine.status.outcome = Outcome::kSucceeded;
}

uint8_t engine_request(Engine& engine, uint8_t scenario) {
  engine.requested = scenario;
  const bool continues = scenario == engine.status.scenario && engine.status.outcome == Outcome::kRunning;
  // A request that only passes parameters keeps the run's ticket.
  return continues ? engine.status.ticket : static_cast<uint8_t>(engine.next_ticket + 1);
}

bool engine_take_request(Engine& engine, uint32_t now_ms) {
  engine.now_ms = now_ms;
  const uint8_t scenario = engine.requested;
  if (scenario == kNoRequest) return false;
  engine.requested = kNoRequest;
  if (scenario == engine.status.scenario && engine.status.outcome == Outcome::kRunning) return false;
  ++engine.next_ticket;
  engine.resume = 0;
  engine.started_ms = now_ms;
  engine.status = Status{scenario, engine.next_ticket, Outcome::kRunning, 0, Reason::kNone};
  return true;
}

uint32_t engine_elapsed_ms(const Engine& engine) { return engine.now_ms - engine.started_ms; }

bool finished(const Status& status, uint8_t ticket) {
  return status.ticket == ticket && status.outcome != Outcome::kRunning;
}

}  // namespace csbp
