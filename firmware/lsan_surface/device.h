// The device half of the protocol: what the board does with each frame. The same logic
// as lsan_mj/hw/device.py (the emulator), so both answer the host alike.
#pragma once
#include <stdint.h>

#include "hal.h"
#include "layout.h"
#include "protocol.h"

namespace lsan {

const uint8_t LOOP_MS = 10;  // ms between actuator loop updates (100 Hz)
// Proportional gain of each actuator's position loop: full duty (255) at 2 mm error.
const int32_t FULL_DUTY_ERROR_UM = 2000;

class Device {
 public:
  explicit Device(Hal* hal) : hal_(hal) {}
  void feed(uint8_t byte);  // a byte from the host line
  void tick();              // call often: actuator loop and watchdog

  // For tests of the host build.
  bool tripped() const { return tripped_; }
  int32_t setpoint_um(uint8_t i) const;

 private:
  void handle(const Frame& f);
  void send(uint8_t type, const uint8_t* payload, uint8_t len);
  void error(uint8_t code, uint8_t seq, uint8_t detail);
  void set_target(const int32_t* target);
  void send_heights();
  ErrorCode check(const uint8_t* payload, uint8_t* detail) const;

  Hal* hal_;
  StreamDecoder decoder_;
  uint8_t seq_ = 0;
  bool session_ = false;
  bool tripped_ = false;
  uint32_t last_rx_ms_ = 0;
  uint32_t last_loop_ms_ = 0;
  // Straight line in height space from start_ to target_, over span_ms_ from t0_ms_.
  int32_t start_[N_ACTUATORS] = {0};
  int32_t target_[N_ACTUATORS] = {0};
  uint32_t t0_ms_ = 0;
  uint32_t span_ms_ = 0;
};

}  // namespace lsan
