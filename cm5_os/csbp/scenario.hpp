// CSBP's scenarios and engines (thesis 4.2.3-4.2.4). "A scenario is
// defined as a function which is assigned to perform a behavior control
// task at a given abstraction level which starts with the task, continues
// with its progress and finishes as soon as the task has either
// successfully finished or failed." Each layer has one engine: it takes the
// switch requests of the layer above (switchBehavior() and its siblings),
// runs the active scenario, and reports its status (progress, the reason
// of a failure) upward.
//
// A scenario here is straight-line code that runs across engine steps: it
// is resumable (a stackless coroutine, as protothreads are). The engine's
// thread calls it each cycle; SCENARIO_YIELD and SCENARIO_AWAIT return to
// the engine and the next call continues right after them. So the code
// reads as the task does, from start to success or failure, while a layer
// needs one thread (its engine's) and not one stack per scenario, and a
// switch never kills code in the middle of a bus transfer. What lives
// across a yield must be in the layer's `locals` (the compiler refuses a
// resume that would skip an initialised local). docs/csbp.md says why.
// Not labels as values: g++ 12 takes a stored label for a dangling pointer.
#pragma once
#include <stdint.h>

namespace csbp {

enum class Outcome : uint8_t { kRunning, kSucceeded, kFailed };

// Why a scenario failed (or was left). One list for every layer, so a
// reason passes upward unchanged.
enum class Reason : uint8_t {
  kNone,
  kSwitched,       // the layer above switched to another scenario
  kTimeout,
  kBallNotFound,
  kBallLost,
  kFell,           // the robot fell (the motion layer noticed it)
  kStillDown,      // standing up did not get the robot upright
  kLowerFailed,    // the layer below failed for a reason of its own
  kNotPlaying,     // the game is not running
  kCount,
};
const char* reason_name(Reason reason);

// What a layer reports upward about its active scenario.
struct Status {
  uint8_t scenario;  // the layer's id
  uint8_t ticket;    // of the request that started this run
  Outcome outcome;
  uint8_t progress;  // 0..100
  Reason reason;     // why it failed; kNone otherwise
};

constexpr uint8_t kNoRequest = 0xFF;

// One layer's engine: the pending request from the layer above, the active
// scenario's resume point and start time, its status. The parameters of a
// request live in the layer (each layer has its own).
struct Engine {
  uint8_t requested;       // scenario id, kNoRequest when none
  uint8_t next_ticket;
  uint16_t resume;         // the line the active scenario continues at; 0: its start
  uint32_t now_ms;         // the time of this step
  uint32_t started_ms;     // when the active scenario started
  Status status;
};

void engine_init(Engine& engine, uint8_t idle_scenario);
// From the layer above (any thread): ask for `scenario`; returns the
// ticket its status will carry. Call inside the layer's critical section,
// with the parameters written (the layers' switch functions do both).
uint8_t engine_request(Engine& engine, uint8_t scenario);
// At the start of a step, from the engine's thread: takes a pending
// request. A request for the scenario that is running only passes new
// parameters (a walk's velocity each cycle); otherwise the old run ends as
// kSwitched and the new one starts from its beginning. True if a new run
// started.
bool engine_take_request(Engine& engine, uint32_t now_ms);
uint32_t engine_elapsed_ms(const Engine& engine);
// True if the status describes the run of `ticket`, finished.
bool finished(const Status& status, uint8_t ticket);

}  // namespace csbp

// The scenario macros. A scenario is `Outcome name(Layer& layer)`; its
// body sits between SCENARIO_BEGIN(layer.engine) and SCENARIO_END(...), and
// running off its end is success. The resume point is the source line of
// the yield (a switch over __LINE__, as protothreads do): two yields on one
// line are not allowed, and a scenario's own switch must not yield.
#define CSBP_JOIN2(a, b) a##b
#define CSBP_JOIN(a, b) CSBP_JOIN2(a, b)
#define SCENARIO_BEGIN(engine) \
  switch ((engine).resume) {   \
    case 0:
#define SCENARIO_END(engine)            \
  default:;                             \
  }                                     \
  (engine).status.progress = 100;       \
  return ::csbp::Outcome::kSucceeded
// Returns to the engine; the next step continues here.
#define SCENARIO_YIELD(engine)              \
  do {                                      \
    (engine).resume = __LINE__;             \
    return ::csbp::Outcome::kRunning;       \
    case __LINE__:;                         \
  } while (0)
// Yields until the condition holds (tested now and at each step).
#define SCENARIO_AWAIT(engine, condition)                \
  do {                                                   \
    (engine).resume = __LINE__;                          \
    goto CSBP_JOIN(csbp_await_, __LINE__);               \
    case __LINE__:                                       \
    CSBP_JOIN(csbp_await_, __LINE__) :                   \
      if (!(condition)) return ::csbp::Outcome::kRunning; \
  } while (0)
#define SCENARIO_SUCCEED(engine)                   \
  do {                                             \
    (engine).status.progress = 100;                \
    return ::csbp::Outcome::kSucceeded;            \
  } while (0)
#define SCENARIO_FAIL(engine, why)                 \
  do {                                             \
    (engine).status.reason = (why);                \
    return ::csbp::Outcome::kFailed;               \
  } while (0)
